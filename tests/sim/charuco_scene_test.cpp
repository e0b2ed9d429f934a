// A ChArUco board on the virtual rig: the rig file's board key takes the spec, and the pattern's
// regions are what the renderer's edge supersampling relies on (a new region id wherever the
// albedo changes), laid out as OpenCV draws the board.
#include <gtest/gtest.h>

#include <opencv2/aruco/charuco.hpp>
#include <string>

#include "core/camera/charuco.h"
#include "core/sim/rig.h"
#include "core/sim/scene.h"

namespace stria::sim {
namespace {

TEST(CharucoScene, RigFileTakesTheSpec) {
  std::string yaml = builtinPaperRigYaml();
  const std::string from = "spec: \"chessboard:11x8:25\"";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "spec: \"charuco:12x9:25:18.75:DICT_5X5_100\"");
  const Rig rig = parseRig(yaml, "charuco-rig.yaml");
  EXPECT_EQ(rig.board.spec, BoardSpec::parse("charuco:12x9:25:18.75:DICT_5X5_100"));
  std::string bad = yaml;
  bad.replace(bad.find("DICT_5X5_100"), 12, "DICT_5X5_999");
  try {
    parseRig(bad, "charuco-rig.yaml");
    ADD_FAILURE() << "accepted an unknown dictionary";
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("charuco-rig.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("DICT_5X5_999"), std::string::npos) << msg;
  }
}

TEST(CharucoScene, RegionsChangeWhereverTheAlbedoDoesAndMatchOpenCVsDrawing) {
  SimBoard board;
  board.spec = BoardSpec::parse("charuco:5x4:40:30:DICT_4X4_50");
  const Surface s = boardSurface(board, Pose::Identity());
  EXPECT_EQ(s.pattern, Pattern::Charuco);
  // The plate: squares from (-40, -40) to (160, 120) plus the margin.
  EXPECT_DOUBLE_EQ(s.polygon[0].x(), -40 - board.margin_mm);
  EXPECT_DOUBLE_EQ(s.polygon[2].y(), 120 + board.margin_mm);
  // OpenCV's drawing at 10 px per mm (pixel centres at (i + 0.5) / 10 mm from the top left).
  const auto cv_board = openCVCharucoBoard(board.spec);
  cv::Mat drawn;
  cv_board->draw(cv::Size(2000, 1600), drawn, 0, 1);
  const double step = 0.1;
  int mismatches = 0, samples = 0;
  for (int r = 0; r < drawn.rows; r += 3) {
    Region left;
    for (int c = 0; c < drawn.cols; c += 3) {
      const double x = (c + 0.5) * step - 40, y = (r + 0.5) * step - 40;
      const Region here = patternRegion(s, x, y);
      const bool white = here.albedo == s.albedo;
      // Away from edges (sub-pixel rounding of the drawing), the colours agree.
      const bool near_edge = patternRegion(s, x - 0.15, y).id != here.id ||
                             patternRegion(s, x + 0.15, y).id != here.id ||
                             patternRegion(s, x, y - 0.15).id != here.id ||
                             patternRegion(s, x, y + 0.15).id != here.id;
      if (!near_edge) {
        ++samples;
        if (white != (drawn.at<uint8_t>(r, c) > 127)) ++mismatches;
      }
      if (c > 0 && left.albedo != here.albedo) {
        EXPECT_NE(left.id, here.id) << x << ", " << y;
      }
      left = here;
    }
  }
  EXPECT_GT(samples, 100000);
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace stria::sim
