#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/target/prism.h"
#include "tests/target/prism_scene.h"

namespace stria {
namespace {

using test::expectThrowWith;

TEST(PrismSpec, ParsesBothForms) {
  const PrismSpec a = parsePrismSpec("60,40,80");
  EXPECT_EQ(a.width_mm, 60);
  EXPECT_EQ(a.height_mm, 40);
  EXPECT_EQ(a.length_mm, 80);
  const PrismSpec b = parsePrismSpec(" 60.5 x 40 X 1e2 ");
  EXPECT_EQ(b.width_mm, 60.5);
  EXPECT_EQ(b.height_mm, 40);
  EXPECT_EQ(b.length_mm, 100);
  const PrismSpec c = parsePrismSpec("30, 20 ,+45.25");
  EXPECT_EQ(c.length_mm, 45.25);
  // Round trip through the printed form's numbers.
  EXPECT_EQ(toString(b), "60.5 x 40 x 100 mm");
}

TEST(PrismSpec, RejectsBadTextQuotingIt) {
  for (const std::string bad :
       {"", "60x40", "60,40,80,1", "a,b,c", "60;40;80", "60,40x80", "60x40x", "60 40 80", "0x40x80",
        "60,-40,80", "60,40,nan", "60,40,inf"}) {
    SCOPED_TRACE(bad);
    expectThrowWith<std::invalid_argument>([&] { parsePrismSpec(bad); },
                                           {"prism spec \"" + bad + "\""});
  }
  expectThrowWith<std::invalid_argument>([] { parsePrismSpec("60x40"); },
                                         {"expected W,H,L or WxHxL", "found 2 values"});
  expectThrowWith<std::invalid_argument>([] { parsePrismSpec("60,4o,80"); },
                                         {"\"4o\" is not a number"});
  expectThrowWith<std::invalid_argument>([] { parsePrismSpec("60,40,0"); },
                                         {"length_mm must be finite and > 0"});
}

TEST(PrismSpec, DerivedGeometry) {
  const PrismSpec s{60, 40, 80};
  EXPECT_NEAR(prismSlantWidth(s), 50, 1e-12);
  // Slanted outward normals (0, -H, W/2) and (0, H, W/2).
  const Eigen::Vector3d l(0, -40, 30), r(0, 40, 30);
  EXPECT_NEAR(prismSlantNormalAngle(s), std::acos(l.dot(r) / l.norm() / r.norm()), 1e-12);
  EXPECT_NEAR(prismSlantNormalAngle({40, 20, 10}), test::kPi / 2, 1e-12);  // W = 2H: right angle
}

TEST(PrismSpec, ChecksNameTheField) {
  expectThrowWith<std::invalid_argument>(
      [] {
        PrismSpec{0, 40, 80}.check();
      },
      {"PrismSpec.width_mm", "got 0"});
  expectThrowWith<std::invalid_argument>(
      [] {
        PrismSpec{60, NAN, 80}.check();
      },
      {"PrismSpec.height_mm"});
  expectThrowWith<std::invalid_argument>(
      [] {
        PrismSpec{60, 40, -2}.check();
      },
      {"PrismSpec.length_mm", "got -2"});
  EXPECT_NO_THROW(PrismSpec{}.check());
}

TEST(PrismLocateOptions, ChecksNameTheField) {
  EXPECT_NO_THROW(PrismLocateOptions{}.check());
  auto expectField = [](auto mutate, const std::string& field) {
    PrismLocateOptions o;
    mutate(o);
    expectThrowWith<std::invalid_argument>([&] { o.check(); }, {"PrismLocateOptions." + field});
  };
  expectField([](auto& o) { o.prism.width_mm = -1; }, "prism: PrismSpec.width_mm");
  expectField([](auto& o) { o.inlier_mm = 0; }, "inlier_mm");
  expectField([](auto& o) { o.inlier_mm = INFINITY; }, "inlier_mm");
  expectField([](auto& o) { o.angle_tol_deg = 0; }, "angle_tol_deg");
  expectField([](auto& o) { o.angle_tol_deg = 50; }, "angle_tol_deg");
  expectField([](auto& o) { o.size_tol_mm = -1; }, "size_tol_mm");
  expectField([](auto& o) { o.max_planes = 2; }, "max_planes");
  expectField([](auto& o) { o.max_planes = 1000; }, "max_planes");
  expectField([](auto& o) { o.voxel_mm = -0.5; }, "voxel_mm");
  expectField([](auto& o) { o.edge_trim_mm = NAN; }, "edge_trim_mm");
}

}  // namespace
}  // namespace stria
