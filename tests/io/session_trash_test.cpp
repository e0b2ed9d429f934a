// One trash for every capture kind: delete moves to SESSION/trash/<folder>/ under a free name,
// undo moves back, nothing is ever overwritten or destroyed.
#include "core/io/session_trash.h"

#include <gtest/gtest.h>

#include <fstream>

#include "support/expect_throw.h"
#include "support/test_support.h"

namespace stria {
namespace {
namespace fs = std::filesystem;

void touch(const fs::path& file, const std::string& text = "x") {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SessionTrash, OneTableOfCaptureKinds) {
  EXPECT_EQ(captureKinds().size(), 5u);
  EXPECT_STREQ(captureKind(CaptureKind::Camera).folder, "camera");
  EXPECT_STREQ(captureKind(CaptureKind::HandEye).folder, "handeye");
  EXPECT_TRUE(captureKind(CaptureKind::Galvo).folder_per_capture);
  EXPECT_FALSE(captureKind(CaptureKind::HandEye).folder_per_capture);
}

TEST(SessionTrash, ImageTypesAndListing) {
  for (const char* f : {"a.png", "a.PNG", "b.jpg", "c.jpeg", "d.tif", "e.TIFF", "f.bmp"})
    EXPECT_TRUE(isImageFile(f)) << f;
  for (const char* f : {"a.yaml", "a", "a.png.txt", "a.ply"}) EXPECT_FALSE(isImageFile(f)) << f;
  test::TempDir dir("stria-trash");
  touch(dir / "camera/view_002.png");
  touch(dir / "camera/view_001.JPG");
  touch(dir / "camera/view_001.yaml");
  const auto images = imagesIn(dir / "camera");
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0].filename(), "view_001.JPG");
  EXPECT_EQ(images[1].filename(), "view_002.png");
  EXPECT_TRUE(imagesIn(dir / "nothing").empty());
}

TEST(SessionTrash, StemCapturesMoveAsAPairAndComeBack) {
  test::TempDir dir("stria-trash");
  const fs::path s = dir.path();
  touch(s / "handeye/pose_003.png", "image 1");
  touch(s / "handeye/pose_003.yaml", "pose 1");
  const TrashedCapture first = moveCaptureToTrash(s, CaptureKind::HandEye, "pose_003");
  EXPECT_FALSE(fs::exists(s / "handeye/pose_003.png"));
  EXPECT_EQ(first.trashed(), s / "trash/handeye/pose_003.png");
  EXPECT_TRUE(fs::exists(s / "trash/handeye/pose_003.yaml"));
  // A second capture of the same name takes the next free name, as a pair.
  touch(s / "handeye/pose_003.png", "image 2");
  touch(s / "handeye/pose_003.yaml", "pose 2");
  const TrashedCapture second = moveCaptureToTrash(s, CaptureKind::HandEye, "pose_003");
  EXPECT_EQ(second.trashed(), s / "trash/handeye/pose_003_1.png");
  EXPECT_EQ(contents(s / "trash/handeye/pose_003_1.yaml"), "pose 2");
  EXPECT_EQ(contents(s / "trash/handeye/pose_003.yaml"), "pose 1");
  // Undo the newest: back in place; the older one cannot come back over it.
  restoreFromTrash(second);
  EXPECT_EQ(contents(s / "handeye/pose_003.png"), "image 2");
  EXPECT_THROW(restoreFromTrash(first), std::runtime_error);
  EXPECT_TRUE(fs::exists(s / "trash/handeye/pose_003.png"));  // nothing moved by the refusal
}

TEST(SessionTrash, FolderCapturesAndSingleFiles) {
  test::TempDir dir("stria-trash");
  const fs::path s = dir.path();
  touch(s / "galvo/pose_001/capture.yaml");
  touch(s / "galvo/pose_001/laser_off.png");
  const TrashedCapture t = moveCaptureToTrash(s, CaptureKind::Galvo, "pose_001");
  EXPECT_EQ(t.trashed(), s / "trash/galvo/pose_001");
  EXPECT_TRUE(fs::exists(s / "trash/galvo/pose_001/laser_off.png"));
  restoreFromTrash(t);
  EXPECT_TRUE(fs::exists(s / "galvo/pose_001/capture.yaml"));

  touch(s / "handeye/tool_board.yaml", "drawing");
  const TrashedCapture d = moveFileToTrash(s, s / "handeye/tool_board.yaml");
  EXPECT_EQ(d.trashed(), s / "trash/handeye/tool_board.yaml");
  touch(s / "handeye/tool_board.yaml", "drawing 2");
  EXPECT_EQ(moveFileToTrash(s, s / "handeye/tool_board.yaml").trashed(),
            s / "trash/handeye/tool_board_1.yaml");
}

TEST(SessionTrash, ErrorsNameTheCaptureOrFile) {
  test::TempDir dir("stria-trash");
  const fs::path s = dir.path();
  EXPECT_NE(test::errorOf([&] {
              moveCaptureToTrash(s, CaptureKind::Camera, "view_009");
            }).find("view_009"),
            std::string::npos);
  EXPECT_NE(test::errorOf([&] {
              moveCaptureToTrash(s, CaptureKind::Galvo, "pose_004");
            }).find("pose_004"),
            std::string::npos);
  test::TempDir other("stria-trash-other");
  touch(other / "x.yaml");
  EXPECT_NE(test::errorOf([&] { moveFileToTrash(s, other / "x.yaml"); }).find("not in the session"),
            std::string::npos);
}

}  // namespace
}  // namespace stria
