#pragma once
// Calibration targets: chessboards and (a)symmetric circle grids, described by a spec string.
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace stria {

enum class BoardType { Chessboard, Circles, AsymmetricCircles };

// Spec strings (case-insensitive type, "x" or "X" between the counts):
//   chessboard:COLSxROWS:SQUARE_MM   inner corners, e.g. "chessboard:9x6:25"
//   circles:COLSxROWS:SPACING_MM     symmetric circle grid, centre spacing, e.g. "circles:7x7:37.5"
//   acircles:COLSxROWS:SPACING_MM    asymmetric grid as OpenCV defines it (COLS circles per row,
//                                    ROWS rows; object point ((2*j + i%2)*s, i*s, 0) for row i,
//                                    column j), e.g. "acircles:4x11:20"
struct BoardSpec {
  BoardType type = BoardType::Chessboard;
  int cols = 0, rows = 0;
  double spacing_mm = 0;

  // Throws std::invalid_argument quoting `spec` and the expected form.
  static BoardSpec parse(const std::string& spec);
  // Inverse of parse(): parse(s.toString()) == s (spacing printed with full precision).
  std::string toString() const;
  // Throws std::invalid_argument when counts or spacing are unusable.
  void check() const;

  int pointCount() const { return cols * rows; }
  // The pattern size OpenCV's detectors take: (cols, rows).
  cv::Size patternSize() const;
  // Board frame, z = 0, mm, in the order detectBoard() returns points: row by row (i = 0..rows-1),
  // within a row by column (j = 0..cols-1). Chessboard / circles: (j*s, i*s, 0);
  // acircles: ((2*j + i%2)*s, i*s, 0).
  std::vector<cv::Point3f> objectPoints() const;
  // The pattern's printed extent in the board frame (z = 0): one spacing beyond the outermost
  // features (a chessboard's outer squares), corners in order (x0,y0) (x1,y0) (x1,y1) (x0,y1).
  std::array<cv::Point2d, 4> patternCorners() const;

  bool operator==(const BoardSpec& o) const {
    return type == o.type && cols == o.cols && rows == o.rows && spacing_mm == o.spacing_mm;
  }
  bool operator!=(const BoardSpec& o) const { return !(*this == o); }
};

const char* boardTypeName(BoardType type);  // "chessboard", "circles", "acircles"

}  // namespace stria
