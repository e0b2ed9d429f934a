#include "core/io/atomic_write.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <opencv2/imgcodecs.hpp>
#include <thread>
#include <vector>

#include "io/io_test_util.h"
#include "support/test_support.h"

namespace stria {
namespace {

using test::contains;
using test::countEntries;
using test::errorOf;
using test::readText;
using test::TempDir;
using test::writeText;

TEST(AtomicWrite, WritesCreatesFoldersAndLeavesNoTempFile) {
  TempDir dir("io");
  const auto path = dir / "a/b/c.txt";
  writeFileAtomic(path, "hello");
  EXPECT_EQ(readText(path), "hello");
  EXPECT_EQ(countEntries(path.parent_path()), 1);
}

TEST(AtomicWrite, ReplacesExistingFileKeepingPermissions) {
  TempDir dir("io");
  const auto path = dir / "f.txt";
  writeText(path, "old content that is longer");
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  writeFileAtomic(path, "new");
  EXPECT_EQ(readText(path), "new");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(countEntries(dir.path()), 1);
}

TEST(AtomicWrite, WritesBinaryAndEmptyContent) {
  TempDir dir("io");
  const std::string bytes("a\0b\xff", 4);
  writeFileAtomic(dir / "bin", bytes);
  EXPECT_EQ(readText(dir / "bin"), bytes);
  writeFileAtomic(dir / "empty", "");
  EXPECT_EQ(readText(dir / "empty"), "");
  EXPECT_EQ(countEntries(dir.path()), 2);
}

TEST(AtomicWrite, FollowsSymlink) {
  TempDir dir("io");
  writeText(dir / "real.txt", "x");
  std::filesystem::create_symlink("real.txt", dir / "link.txt");
  writeFileAtomic(dir / "link.txt", "y");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
  EXPECT_EQ(readText(dir / "real.txt"), "y");
  EXPECT_EQ(countEntries(dir.path()), 2);
}

TEST(AtomicWrite, FailureNamesPathAndLeavesNoTempFile) {
  TempDir dir("io");
  std::filesystem::create_directory(dir / "folder");
  std::string msg = errorOf([&] { writeFileAtomic(dir / "folder", "x"); });
  EXPECT_TRUE(contains(msg, "folder")) << msg;
  writeText(dir / "plain", "x");
  msg = errorOf([&] { writeFileAtomic(dir / "plain/sub/f.txt", "x"); });
  EXPECT_TRUE(contains(msg, "f.txt")) << msg;
  EXPECT_EQ(countEntries(dir.path()), 2);
  EXPECT_THROW(writeFileAtomic("", "x"), std::invalid_argument);
}

TEST(AtomicWrite, ConcurrentWritersNeverProduceMixedContent) {
  TempDir dir("io");
  const auto path = dir / "shared.txt";
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const std::string content(100000, static_cast<char>('a' + t));
      for (int i = 0; i < 10; ++i) writeFileAtomic(path, content);
    });
  for (auto& th : threads) th.join();
  const std::string text = readText(path);
  ASSERT_EQ(text.size(), 100000u);
  EXPECT_EQ(text, std::string(100000, text[0]));
  EXPECT_EQ(countEntries(dir.path()), 1);
}

TEST(WriteImageAtomic, PngRoundTrip8And16Bit) {
  TempDir dir("io");
  cv::Mat gray8(7, 9, CV_8UC1), color8(5, 4, CV_8UC3), gray16(6, 3, CV_16UC1);
  cv::randu(gray8, 0, 256);
  cv::randu(color8, 0, 256);
  cv::randu(gray16, 0, 65536);
  writeImageAtomic(dir / "g8.png", gray8);
  writeImageAtomic(dir / "c8.PNG", color8);
  writeImageAtomic(dir / "g16.png", gray16);
  EXPECT_EQ(
      cv::norm(cv::imread((dir / "g8.png").string(), cv::IMREAD_UNCHANGED), gray8, cv::NORM_INF),
      0);
  EXPECT_EQ(
      cv::norm(cv::imread((dir / "c8.PNG").string(), cv::IMREAD_UNCHANGED), color8, cv::NORM_INF),
      0);
  const cv::Mat back16 = cv::imread((dir / "g16.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back16.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(back16, gray16, cv::NORM_INF), 0);
  writeImageAtomic(dir / "c8.jpg", color8);
  EXPECT_EQ(cv::imread((dir / "c8.jpg").string()).size(), color8.size());
  EXPECT_EQ(countEntries(dir.path()), 4);
}

TEST(WriteImageAtomic, RejectsBadInput) {
  TempDir dir("io");
  const cv::Mat gray16(6, 3, CV_16UC1, cv::Scalar(1000));
  std::string msg =
      test::errorOf<std::invalid_argument>([&] { writeImageAtomic(dir / "g16.jpg", gray16); });
  EXPECT_TRUE(contains(msg, "g16.jpg")) << msg;
  msg = test::errorOf<std::invalid_argument>(
      [&] { writeImageAtomic(dir / "noext", cv::Mat(2, 2, CV_8UC1)); });
  EXPECT_TRUE(contains(msg, "noext")) << msg;
  EXPECT_THROW(writeImageAtomic(dir / "e.png", cv::Mat()), std::invalid_argument);
  msg = errorOf([&] { writeImageAtomic(dir / "x.unknownformat", cv::Mat(2, 2, CV_8UC1)); });
  EXPECT_TRUE(contains(msg, "x.unknownformat")) << msg;
  EXPECT_EQ(countEntries(dir.path()), 0);
}

TEST(WriteYamlAtomic, WritesFullPrecisionYaml) {
  TempDir dir("io");
  const auto path = dir / "v.yml";
  const double third = 1.0 / 3.0;
  writeYamlAtomic(path, [&](cv::FileStorage& fs) { fs << "third" << third << "n" << 42; });
  cv::FileStorage fs = openYamlForRead(path);
  EXPECT_EQ(static_cast<double>(fs["third"]), third);
  EXPECT_EQ(static_cast<int>(fs["n"]), 42);
  EXPECT_EQ(countEntries(dir.path()), 1);
}

TEST(WriteYamlAtomic, OpenCvErrorNamesFileAndWritesNothing) {
  TempDir dir("io");
  const auto path = dir / "bad.yml";
  const std::string msg = errorOf([&] {
    writeYamlAtomic(path, [](cv::FileStorage& fs) {
      fs << "a" << 1;
      CV_Error(cv::Error::StsBadArg, "boom");
    });
  });
  EXPECT_TRUE(contains(msg, "bad.yml") && contains(msg, "boom")) << msg;
  EXPECT_EQ(countEntries(dir.path()), 0);
}

TEST(OpenYamlForRead, ClearErrors) {
  TempDir dir("io");
  std::string msg = errorOf([&] { openYamlForRead(dir / "missing.yml"); });
  EXPECT_TRUE(contains(msg, "missing.yml") && contains(msg, "not found")) << msg;

  msg = errorOf([&] { openYamlForRead(dir.path()); });
  EXPECT_TRUE(contains(msg, "folder")) << msg;

  writeText(dir / "empty.yml", "");
  msg = errorOf([&] { openYamlForRead(dir / "empty.yml"); });
  EXPECT_TRUE(contains(msg, "empty.yml") && contains(msg, "empty")) << msg;

  writeText(dir / "blank.yml", " \n\n\t\n");
  msg = errorOf([&] { openYamlForRead(dir / "blank.yml"); });
  EXPECT_TRUE(contains(msg, "blank.yml") && contains(msg, "empty")) << msg;

  writeText(dir / "nul.yml", std::string("a: 1\n\0\0\x01", 8));
  msg = errorOf([&] { openYamlForRead(dir / "nul.yml"); });
  EXPECT_TRUE(contains(msg, "nul.yml") && contains(msg, "NUL")) << msg;

  writeText(dir / "text.yml", "hello world\n");
  msg = errorOf([&] { openYamlForRead(dir / "text.yml"); });
  EXPECT_TRUE(contains(msg, "text.yml")) << msg;

  writeText(dir / "syntax.yml", "a: 1\nb: [1, 2\n");
  msg = errorOf([&] { openYamlForRead(dir / "syntax.yml"); });
  EXPECT_TRUE(contains(msg, "syntax.yml") && contains(msg, "line 2")) << msg;

  writeText(dir / "seq.yml", "%YAML:1.0\n- 1\n- 2\n");
  msg = errorOf([&] { openYamlForRead(dir / "seq.yml"); });
  EXPECT_TRUE(contains(msg, "seq.yml") && contains(msg, "map")) << msg;

  writeText(dir / "header_only.yml", "%YAML:1.0\n---\n");
  msg = errorOf([&] { openYamlForRead(dir / "header_only.yml"); });
  EXPECT_TRUE(contains(msg, "header_only.yml")) << msg;
}

TEST(OpenYamlForRead, AcceptsPlainYamlWithoutHeaderAndWithBom) {
  TempDir dir("io");
  writeText(dir / "plain.yaml", "a: 1\nb:\n  rows: 2\n  data: [1.5, 2]\n");
  cv::FileStorage fs = openYamlForRead(dir / "plain.yaml");
  EXPECT_EQ(static_cast<int>(fs["a"]), 1);
  EXPECT_EQ(static_cast<double>(fs["b"]["data"][0]), 1.5);
  writeText(dir / "bom.yaml",
            "\xEF\xBB\xBF"
            "a: 2\n");
  EXPECT_EQ(static_cast<int>(openYamlForRead(dir / "bom.yaml")["a"]), 2);
}

}  // namespace
}  // namespace stria
