#pragma once
// `stria calibrate galvo`: laser planes from the galvo capture set of a session (paper 3.1):
// board pose from each laser-off image, stripe centres on the board from each laser-on image,
// camera rays intersected with the board plane, a robust plane per voltage, then the galvo
// model. Both models (paper and mirror) are fitted so the report can say which explains the
// data better; the chosen one is saved in the calibration file's galvo section.
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/board.h"
#include "core/camera/camera_model.h"
#include "core/galvo/calibrate_galvo.h"
#include "core/geometry/progress.h"
#include "core/io/calibration_file.h"
#include "core/stripe/laser_channel.h"
#include "core/stripe/stripe.h"

namespace stria::ops {

// How the planes and the galvo model are solved (the operation on data takes these alone).
struct GalvoSolveParams {
  GalvoModelType model = GalvoModelType::Paper;
  // Keep whichever model explains held-out voltages better (`model` is then only the first
  // one fitted). `stria calibrate galvo --model auto`.
  bool choose_better_model = false;
  bool quadratic_phi = false;
  double inlier_threshold_mm = 0.5;
  // Model each voltage's own random angle (galvo non-repeatability) in the refinement. Off by
  // default: on the shipped rig the per-voltage scatter is mostly board-pose error, which this
  // would mistake for jitter (measured: the mirror fit degrades from 0.018 to 0.05 mm held-out).
  bool model_jitter = false;
  StripeOptions stripe;  // defaults suit the shipped rig; mask is set per board pose
  // Colour images: the channel that carries the laser (auto: per board pose, the channel where
  // the laser-on image exceeds the laser-off image most). Mono images are used as they are.
  LaserChannel channel = LaserChannel::Auto;
  void check() const;  // errors name the parameter
};

// The file adapter's options: the parameters plus the files.
struct CalibrateGalvoOptions : GalvoSolveParams {
  std::filesystem::path calib;    // calibration file with a camera section
  std::filesystem::path session;  // session folder with galvo/pose_NNN/
  std::filesystem::path out;      // calibration file to write (may equal calib)
  void check() const;
};

// One board pose of a galvo set: the laser-off image and one laser image per voltage, loaded
// when the solve reaches them (a set holds hundreds of images). From a session folder
// (readGalvoSession), or from captures in memory.
struct GalvoPoseImages {
  std::string name;       // "pose_003"
  std::string off_name;   // the laser-off image's name, in messages ("laser_off.png")
  std::string off_label;  // how messages refer to it (a file's path)
  std::function<cv::Mat()> laser_off;
  double exposure = 1.0, laser_off_exposure = 1.0;  // relative exposures (laser-off subtraction)
  std::vector<double> voltages;
  std::vector<std::string> labels;  // one per voltage, like off_label
  std::function<cv::Mat(size_t)> laser_image;
  std::string problem;  // set when the pose cannot be used ("no laser-off image listed")
};

// What happened to one laser image.
struct GalvoImageReport {
  std::string pose;  // pose folder name
  std::string file;
  double voltage = 0;
  int points = 0;       // stripe points on the board
  std::string skipped;  // reason, empty when used
};

struct CalibrateGalvoResult {
  GalvoCalibration calibration;  // the chosen model
  GalvoCalibration other;        // the other model on the same points
  std::vector<GalvoImageReport> images;
  std::vector<std::string> skipped_poses;  // "pose_003: board not found in laser_off.png"
  // Voltages not calibrated, with the reason: the stripe crossed < 2 boards, or the galvo step
  // found no plane in their points (GalvoCalibration::skipped_voltages).
  std::vector<std::string> skipped_voltages;
  // The channels the images were read in, once each: "mono", or red / green / blue / gray.
  std::vector<std::string> channels;
  // T_cam_board of each pose used, in the order of the poses (the workbench draws them).
  std::vector<Pose> board_poses;
  int poses_used = 0;
  double seconds = 0;
  GalvoSection section;  // what is saved: the chosen model, its planes and figures
};

// The operation on data: planes and galvo model from the poses' images, with the calibrated
// camera. Throws std::runtime_error naming the image when one is unusable, and when fewer than
// 3 voltages have the stripe on 2 boards.
CalibrateGalvoResult solveGalvo(const std::vector<GalvoPoseImages>& poses,
                                const CameraModel& camera, const BoardSpec& board,
                                const GalvoSolveParams& params, const Progress& progress = {});

// The pose folders of a session's galvo/ set, their images read from disk on demand. Throws
// naming the folder when there are none.
std::vector<GalvoPoseImages> readGalvoSession(const std::filesystem::path& session);

// `calib` with the result's galvo section and the camera it was solved with (the planes belong
// to that camera): what is saved, by the CLI and the workbench alike.
RigCalibration withGalvoResult(RigCalibration calib, const CameraSection& camera,
                               const CalibrateGalvoResult& result);

// The file adapter behind `stria calibrate galvo`.
CalibrateGalvoResult calibrateGalvoFromSession(const CalibrateGalvoOptions& options,
                                               const Progress& progress = {});

}  // namespace stria::ops
