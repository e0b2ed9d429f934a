#pragma once
// `stria calibrate camera`: board detection in every image, Zhang calibration, diagnostics
// (per-view RMS, outliers, coverage, optional leave-one-out) and the calibration file.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/board.h"
#include "core/camera/calibrate.h"
#include "core/camera/detect.h"
#include "core/geometry/progress.h"

namespace stria::ops {

struct CalibrateCameraOptions {
  BoardSpec board;
  std::vector<std::filesystem::path> images;
  CalibrationFlags flags;
  ChessboardDetector detector = ChessboardDetector::Auto;
  bool cross_validate = false;    // leave-one-out reprojection RMS
  bool exclude_outliers = false;  // re-solve without views over outlier_factor x median RMS
  double outlier_factor = 3.0;
  std::optional<std::filesystem::path> out;  // calibration file to write (camera section)
  void check() const;
};

struct RejectedView {
  std::string file;
  std::string reason;
};

struct CalibrateCameraResult {
  CameraCalibrationResult calibration;
  std::vector<std::string> used_files;  // in calibration.views order
  std::vector<RejectedView> rejected;
  std::vector<std::string> outliers;  // flagged views (still used unless exclude_outliers)
  std::optional<CrossValidation> cross_validation;
  cv::Size image_size;
};

CalibrateCameraResult calibrateCameraFromImages(const CalibrateCameraOptions& options,
                                                const Progress& progress = {});

// Flags as the text stored in the calibration file ("fix_aspect_ratio zero_tangent ...").
std::string flagsText(const CalibrationFlags& flags);

}  // namespace stria::ops
