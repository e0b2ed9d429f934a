// The hand-eye issue's accuracy target: the paper's two experiments on the shipped rig with its
// default noise, from rendered images only (camera -> galvo -> hand-eye + tool -> scan -> locate
// -> move), max error <= 0.5 mm and mean <= 0.25 mm over the 12 cases (the paper: 4.27 and
// 2.8 mm). `stria demo` prints the same tables.
#include <gtest/gtest.h>

#include <cmath>

#include "core/ops/demo.h"
#include "support/test_support.h"

namespace stria::ops {
namespace {

TEST(PositioningAccuracy, PaperExperimentsOnPaperRigWithDefaultNoise) {
  test::TempDir tmp;
  DemoOptions o;
  o.rig = sim::builtinPaperRig();
  o.seed = 1;
  o.cross_validate = false;  // does not change the result
  o.work_dir = tmp / "demo";
  const DemoResult r = runDemo(o);
  ASSERT_TRUE(r.handeye && r.positioning);
  const PositioningReport& p = *r.positioning;
  for (const auto* list : {&p.multi_position, &p.multi_angle})
    for (const auto& c : *list) {
      std::printf("%s %d: error %.3f mm, touch %.3f mm, vertex %.3f mm %s\n", c.experiment.c_str(),
                  c.index, c.error_mm, c.touch_error_mm, c.vertex_error_mm, c.failure.c_str());
      EXPECT_TRUE(c.failure.empty()) << c.experiment << " " << c.index << ": " << c.failure;
    }
  ASSERT_EQ(p.multi_position.size(), 6u);
  ASSERT_EQ(p.multi_angle.size(), 6u);
  EXPECT_EQ(p.summary.cases, 12);
  std::printf("max %.3f mean %.3f mm; touch max %.3f mean %.3f mm\n", p.summary.max_error_mm,
              p.summary.mean_error_mm, p.summary.max_touch_error_mm, p.summary.mean_touch_error_mm);
  EXPECT_LE(p.summary.max_error_mm, 0.5);
  EXPECT_LE(p.summary.mean_error_mm, 0.25);
  // The touch test: where the tool really ends up.
  EXPECT_LE(p.summary.max_touch_error_mm, 0.5);
  // The refined hand-eye is the saved one, and the tool frame is close to the truth (the board
  // mount error of the rig, ~0.1 mm and 0.05 deg, is in it by design).
  EXPECT_EQ(r.handeye->chosen, "refined");
  EXPECT_LT(r.handeye->tool_trans_mm, 0.4);
  for (const auto& m : r.handeye->methods)
    if (m.method == "refined") {
      EXPECT_LT(m.X_rot_deg, 0.05);
      EXPECT_LT(m.X_trans_mm, 1.0);
    }
}

}  // namespace
}  // namespace stria::ops
