#pragma once
// `stria bench detect`: board detection speed on rendered large chessboards (28x17 inner
// corners at 1928x1208), Stria's default detector against OpenCV's classic detector
// (cv::findChessboardCorners + cv::cornerSubPix) on the same images.
#include <string>

namespace stria::ops {

struct DetectBenchOptions {
  int images = 8;
  std::string board = "chessboard:28x17:20";
  int width = 1928, height = 1208;
  void check() const;  // throws std::invalid_argument
};

struct DetectBenchResult {
  int images = 0;
  int found = 0, reference_found = 0;       // images where each detector found the board
  double seconds_per_image = 0;             // Stria (detectBoard, default detector)
  double reference_seconds_per_image = 0;   // OpenCV classic + cornerSubPix
  double ratio = 0;                         // seconds_per_image / reference_seconds_per_image
  double rms_px = 0, reference_rms_px = 0;  // against the projected true corners, found images
  std::string method;                       // Stria's detection method on the last found image
};

DetectBenchResult measureDetectSpeed(const DetectBenchOptions& options);

}  // namespace stria::ops
