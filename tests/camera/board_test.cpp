#include "core/camera/board.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace stria {
namespace {

TEST(BoardSpec, ParsesTheThreeTypes) {
  const BoardSpec c = BoardSpec::parse("chessboard:9x6:25");
  EXPECT_EQ(c.type, BoardType::Chessboard);
  EXPECT_EQ(c.cols, 9);
  EXPECT_EQ(c.rows, 6);
  EXPECT_DOUBLE_EQ(c.spacing_mm, 25);
  EXPECT_EQ(c.patternSize(), cv::Size(9, 6));

  const BoardSpec s = BoardSpec::parse("circles:7x7:37.5");
  EXPECT_EQ(s.type, BoardType::Circles);
  EXPECT_EQ(s.cols, 7);
  EXPECT_EQ(s.rows, 7);
  EXPECT_DOUBLE_EQ(s.spacing_mm, 37.5);

  const BoardSpec a = BoardSpec::parse("acircles:4x11:20");
  EXPECT_EQ(a.type, BoardType::AsymmetricCircles);
  EXPECT_EQ(a.patternSize(), cv::Size(4, 11));
  EXPECT_DOUBLE_EQ(a.spacing_mm, 20);

  EXPECT_EQ(BoardSpec::parse("Chessboard:9X6:25"), c);  // case-insensitive type and 'x'
}

TEST(BoardSpec, ToStringRoundTrips) {
  for (const char* s : {"chessboard:9x6:25", "circles:7x7:37.5", "acircles:4x11:20"})
    EXPECT_EQ(BoardSpec::parse(s).toString(), s);
  BoardSpec b;
  b.type = BoardType::Circles;
  b.cols = 5;
  b.rows = 3;
  b.spacing_mm = 0.1 + 0.2;  // needs 17 digits
  EXPECT_EQ(BoardSpec::parse(b.toString()), b);
}

TEST(BoardSpec, BadSpecsNameTheStringAndTheForm) {
  for (const char* bad :
       {"", "chessboard", "chessboard:9x6", "chessboard:9x6:25:1", "squares:9x6:25",
        "chessboard:9*6:25", "chessboard:x6:25", "chessboard:9x:25", "chessboard:0x6:25",
        "chessboard:-9x6:25", "chessboard:9x6:", "chessboard:9x6:abc", "chessboard:9x6:-25",
        "chessboard:9x6:0", "chessboard:9x6:25mm", "chessboard:1x6:25", "circles:7x1:10"}) {
    try {
      BoardSpec::parse(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(std::string("\"") + bad + "\""), std::string::npos) << msg;
      EXPECT_NE(msg.find("TYPE:COLSxROWS:SPACING_MM"), std::string::npos) << msg;
    }
  }
}

TEST(BoardSpec, ChessboardObjectPoints) {
  const auto pts = BoardSpec::parse("chessboard:9x6:25").objectPoints();
  ASSERT_EQ(pts.size(), 54u);
  EXPECT_EQ(pts[0], cv::Point3f(0, 0, 0));
  EXPECT_EQ(pts[1], cv::Point3f(25, 0, 0));
  EXPECT_EQ(pts[8], cv::Point3f(200, 0, 0));
  EXPECT_EQ(pts[9], cv::Point3f(0, 25, 0));
  EXPECT_EQ(pts[53], cv::Point3f(200, 125, 0));
}

TEST(BoardSpec, CirclesObjectPoints) {
  const auto pts = BoardSpec::parse("circles:7x7:37.5").objectPoints();
  ASSERT_EQ(pts.size(), 49u);
  EXPECT_EQ(pts[0], cv::Point3f(0, 0, 0));
  EXPECT_EQ(pts[6], cv::Point3f(225, 0, 0));
  EXPECT_EQ(pts[7], cv::Point3f(0, 37.5f, 0));
  EXPECT_EQ(pts[48], cv::Point3f(225, 225, 0));
}

TEST(BoardSpec, AsymmetricCirclesObjectPointsFollowOpenCV) {
  const BoardSpec b = BoardSpec::parse("acircles:4x11:20");
  const auto pts = b.objectPoints();
  ASSERT_EQ(pts.size(), 44u);
  // OpenCV's calibration sample: (2*j + i%2)*s, i*s.
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 4; ++j) {
      const cv::Point3f& p = pts[static_cast<size_t>(i * 4 + j)];
      EXPECT_FLOAT_EQ(p.x, static_cast<float>((2 * j + i % 2) * 20));
      EXPECT_FLOAT_EQ(p.y, static_cast<float>(i * 20));
      EXPECT_EQ(p.z, 0.f);
    }
  EXPECT_EQ(pts[5], cv::Point3f(60, 20, 0));
}

}  // namespace
}  // namespace stria
