#include "core/ops/calibrate_camera.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/io/calibration_file.h"
#include "core/ops/provenance.h"

namespace stria::ops {
namespace fs = std::filesystem;

void CalibrateCameraOptions::check() const {
  if (board.cols <= 0 || board.rows <= 0 || !(board.spacing_mm > 0))
    throw std::invalid_argument("calibrate camera: --board is required (e.g. chessboard:9x6:25)");
  if (images.empty()) throw std::invalid_argument("calibrate camera: no --images given");
  if (!(outlier_factor > 1))
    throw std::invalid_argument("calibrate camera: outlier factor must be > 1");
  for (const auto& p : images) {
    if (!fs::exists(p))
      throw std::invalid_argument("calibrate camera: image '" + p.string() + "' does not exist");
    if (!fs::is_regular_file(p))
      throw std::invalid_argument("calibrate camera: '" + p.string() + "' is not a file");
  }
}

std::string flagsText(const CalibrationFlags& f) {
  std::string s;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!s.empty()) s += ' ';
    s += name;
  };
  add(f.fix_aspect_ratio, "fix_aspect_ratio");
  add(f.zero_tangent, "zero_tangent");
  add(f.use_k3, "k3");
  add(f.fix_principal_point, "fix_principal_point");
  return s;
}

CalibrateCameraResult calibrateCameraFromImages(const CalibrateCameraOptions& o,
                                                const Progress& progress) {
  o.check();
  // Read an existing calibration file first: its other sections are kept, and if it is
  // unreadable the user hears it before waiting for the solve.
  RigCalibration calib;
  if (o.out && fs::exists(*o.out)) calib = readCalibration(*o.out);
  CalibrateCameraResult r;
  std::vector<ViewObservation> observations;
  const size_t n = o.images.size();
  for (size_t i = 0; i < n; ++i) {
    const fs::path& file = o.images[i];
    reportProgress(progress, 0.8 * i / n, "detecting the board in " + file.filename().string());
    const cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (image.empty()) {
      // One corrupt or truncated file among the views costs that view, not the calibration.
      r.rejected.push_back({file.string(), "not a readable image (PNG, JPEG, TIFF, BMP)"});
      continue;
    }
    const cv::Size size = image.size();
    if (r.image_size.area() == 0) {
      r.image_size = size;
    } else if (size != r.image_size) {
      throw std::runtime_error("calibrate camera: '" + file.string() + "' is " +
                               std::to_string(size.width) + "x" + std::to_string(size.height) +
                               " but the first image is " + std::to_string(r.image_size.width) +
                               "x" + std::to_string(r.image_size.height));
    }
    const Detection det = detectBoard(image, o.board, o.detector);
    if (!det.found) {
      r.rejected.push_back({file.string(), "board " + o.board.toString() + " not found"});
      continue;
    }
    // A ChArUco view may see part of the board: its points come with their ids.
    observations.push_back({file.string(), det.points, det.ids});
    r.used_files.push_back(file.string());
  }
  if (observations.size() < 3) {
    std::string why;
    for (const auto& v : r.rejected) why += "\n  '" + v.file + "': " + v.reason;
    throw std::runtime_error("calibrate camera: only " + std::to_string(observations.size()) +
                             " of " + std::to_string(n) + " images show the board " +
                             o.board.toString() + "; at least 3 are needed" + why);
  }

  reportProgress(progress, 0.8, "solving");
  r.calibration = calibrateCamera(observations, o.board, r.image_size, o.flags);
  auto outliers = findOutlierViews(r.calibration, o.outlier_factor);
  for (size_t k : outliers) r.outliers.push_back(r.calibration.views[k].name);
  if (o.exclude_outliers && !outliers.empty()) {
    std::vector<ViewObservation> kept;
    std::vector<std::string> kept_files;
    for (size_t k = 0; k < observations.size(); ++k) {
      if (std::find(outliers.begin(), outliers.end(), k) != outliers.end()) {
        r.rejected.push_back(
            {observations[k].name, "outlier: RMS " + std::to_string(r.calibration.views[k].rms_px) +
                                       " px is over " + std::to_string(o.outlier_factor) +
                                       "x the median"});
        continue;
      }
      kept.push_back(observations[k]);
      kept_files.push_back(observations[k].name);
    }
    if (kept.size() < 3)
      throw std::runtime_error(
          "calibrate camera: fewer than 3 views left after excluding outliers");
    observations = std::move(kept);
    r.used_files = std::move(kept_files);
    r.calibration = calibrateCamera(observations, o.board, r.image_size, o.flags);
  }
  if (o.cross_validate) {
    reportProgress(progress, 0.9, "leave-one-out cross-validation");
    r.cross_validation = leaveOneOut(observations, o.board, r.image_size, o.flags);
  }
  if (o.out) {
    CameraSection cam;
    cam.model = r.calibration.model;
    cam.rms_px = r.calibration.rms_px;
    cam.std_fx = r.calibration.std_fx;
    cam.std_fy = r.calibration.std_fy;
    cam.std_cx = r.calibration.std_cx;
    cam.std_cy = r.calibration.std_cy;
    cam.std_dist = r.calibration.std_dist;
    cam.views_used = static_cast<int>(observations.size());
    cam.board = o.board.toString();
    cam.flags = flagsText(o.flags);
    cam.solved_at = utcNowIso8601();
    cam.provenance = cameraProvenance(o, r.used_files);
    calib.camera = cam;
    calib.software_version.clear();  // written as this version
    writeCalibration(*o.out, calib);
  }
  reportProgress(progress, 1.0, "done");
  return r;
}

}  // namespace stria::ops
