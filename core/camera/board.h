#pragma once
// Calibration targets: chessboards, (a)symmetric circle grids and ChArUco boards, described by a
// spec string.
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace stria {

enum class BoardType { Chessboard, Circles, AsymmetricCircles, Charuco };

// Spec strings (case-insensitive type, "x" or "X" between the counts):
//   chessboard:COLSxROWS:SQUARE_MM   inner corners, e.g. "chessboard:9x6:25"
//   circles:COLSxROWS:SPACING_MM     symmetric circle grid, centre spacing, e.g. "circles:7x7:37.5"
//   acircles:COLSxROWS:SPACING_MM    asymmetric grid as OpenCV defines it (COLS circles per row,
//                                    ROWS rows; object point ((2*j + i%2)*s, i*s, 0) for row i,
//                                    column j), e.g. "acircles:4x11:20"
//   charuco:COLSxROWS:SQUARE_MM:MARKER_MM:DICT
//                                    ChArUco board as OpenCV 4.6 lays it out: COLS x ROWS
//                                    squares (the top-left one dark), ArUco markers of MARKER_MM
//                                    from dictionary DICT (charucoDictionaries()) in the white
//                                    squares, ids 0, 1, ... row by row from the top left; the
//                                    points are the (COLS-1) x (ROWS-1) inner corners, e.g.
//                                    "charuco:12x9:60:45:DICT_5X5_100"
struct BoardSpec {
  BoardType type = BoardType::Chessboard;
  int cols = 0, rows = 0;  // as in the spec: features, or squares for a ChArUco board
  double spacing_mm = 0;   // centre spacing or square size
  double marker_mm = 0;    // ChArUco only: the markers' side (0 for other boards)
  std::string dictionary;  // ChArUco only: canonical name, e.g. "DICT_5X5_100"

  // Throws std::invalid_argument quoting `spec` and the expected form.
  static BoardSpec parse(const std::string& spec);
  // Inverse of parse(): parse(s.toString()) == s (spacing printed with full precision).
  std::string toString() const;
  // Throws std::invalid_argument when counts or spacing are unusable.
  void check() const;

  // The grid of points: (cols, rows), or the inner corners (cols - 1, rows - 1) of a ChArUco board.
  int pointCols() const { return type == BoardType::Charuco ? cols - 1 : cols; }
  int pointRows() const { return type == BoardType::Charuco ? rows - 1 : rows; }
  int pointCount() const { return pointCols() * pointRows(); }
  // The pattern size OpenCV's detectors take: (pointCols(), pointRows()).
  cv::Size patternSize() const;
  // Board frame, z = 0, mm, in the order detectBoard() returns points: row by row
  // (i = 0..pointRows()-1), within a row by column (j = 0..pointCols()-1). Chessboard, circles,
  // ChArUco: (j*s, i*s, 0); acircles: ((2*j + i%2)*s, i*s, 0). For a ChArUco board index k is
  // OpenCV's ChArUco corner id k, and the frame is OpenCV's CharucoBoard frame (x right, y down
  // the printed board, z into it) moved by one square so that corner 0 is the origin, like a
  // chessboard's first inner corner (the square between corners 0, 1, cols-1 and cols is dark).
  std::vector<cv::Point3f> objectPoints() const;
  // The pattern's printed extent in the board frame (z = 0): one spacing beyond the outermost
  // features (a chessboard's outer squares), corners in order (x0,y0) (x1,y0) (x1,y1) (x0,y1).
  std::array<cv::Point2d, 4> patternCorners() const;

  bool operator==(const BoardSpec& o) const {
    return type == o.type && cols == o.cols && rows == o.rows && spacing_mm == o.spacing_mm &&
           marker_mm == o.marker_mm && dictionary == o.dictionary;
  }
  bool operator!=(const BoardSpec& o) const { return !(*this == o); }
};

const char* boardTypeName(BoardType type);  // "chessboard", "circles", "acircles", "charuco"

// The ArUco dictionaries a ChArUco spec may name (OpenCV's predefined ones), one table.
struct CharucoDictionary {
  const char* name;  // e.g. "DICT_5X5_100"
  int opencv_id;     // cv::aruco::PREDEFINED_DICTIONARY_NAME
  int markers;       // how many markers it holds
};
const std::vector<CharucoDictionary>& charucoDictionaries();
// The entry for `name` (case-insensitive), or nullptr.
const CharucoDictionary* findCharucoDictionary(const std::string& name);

}  // namespace stria
