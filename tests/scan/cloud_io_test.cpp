#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "core/scan/cloud_io.h"
#include "support/test_support.h"

namespace stria {
namespace {

OrganizedCloud sampleCloud() {
  OrganizedCloud c(7, 5, "cam");
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-500.f, 900.f);
  for (size_t i = 0; i < c.size(); ++i) {
    if (i % 4 == 1) continue;  // invalid points stay NaN
    c.xyz[i] = {u(rng), u(rng), u(rng)};
    c.intensity[i] = static_cast<float>(i);
    c.quality[i] = 0.5f * i;
  }
  return c;
}

void expectSame(const OrganizedCloud& a, const OrganizedCloud& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_EQ(a.frame, b.frame);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.valid(i), b.valid(i)) << i;
    if (a.valid(i)) {
      EXPECT_EQ(a.xyz[i], b.xyz[i]) << i;
    }
    EXPECT_EQ(a.intensity[i], b.intensity[i]);
    EXPECT_EQ(a.quality[i], b.quality[i]);
  }
}

TEST(CloudIo, PlyRoundTripKeepsOrganizationAndNaN) {
  test::TempDir tmp;
  const OrganizedCloud c = sampleCloud();
  writeCloud(tmp / "c.ply", c);
  expectSame(c, readCloud(tmp / "c.ply"));
  EXPECT_EQ(readCloud(tmp / "c.ply").validCount(), c.validCount());
}

TEST(CloudIo, PcdRoundTrip) {
  test::TempDir tmp;
  OrganizedCloud c = sampleCloud();
  c.frame = "base";
  writeCloud(tmp / "c.pcd", c);
  expectSame(c, readCloud(tmp / "c.pcd"));
}

TEST(CloudIo, PlyHeaderIsStandard) {
  test::TempDir tmp;
  writePly(tmp / "c.ply", sampleCloud());
  std::ifstream in(tmp / "c.ply", std::ios::binary);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(first, "ply");
  EXPECT_EQ(second, "format binary_little_endian 1.0");
}

TEST(CloudIo, XyzExportsValidPointsOnly) {
  test::TempDir tmp;
  const OrganizedCloud c = sampleCloud();
  writeCloud(tmp / "c.xyz", c);
  std::ifstream in(tmp / "c.xyz");
  size_t lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, c.validCount());
}

TEST(CloudIo, BadFilesNameTheFile) {
  test::TempDir tmp;
  { std::ofstream(tmp / "junk.ply") << "not a ply"; }
  EXPECT_THROW(readCloud(tmp / "junk.ply"), std::runtime_error);
  writePly(tmp / "t.ply", sampleCloud());
  std::string data;
  {
    std::ifstream in(tmp / "t.ply", std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), {});
  }
  { std::ofstream(tmp / "t.ply", std::ios::binary) << data.substr(0, data.size() - 30); }
  try {
    readCloud(tmp / "t.ply");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t.ply"), std::string::npos);
  }
  EXPECT_THROW(readCloud(tmp / "missing.pcd"), std::runtime_error);
  EXPECT_THROW(writeCloud(tmp / "c.obj", sampleCloud()), std::invalid_argument);
}

}  // namespace
}  // namespace stria
