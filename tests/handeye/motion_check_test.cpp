// Degenerate robot motion is refused with a message that says what is wrong and what to do.
#include "core/handeye/motion_check.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/handeye/handeye_synth.h"

namespace stria::handeye {
namespace {

using test::expectThrowWith;
using test::kDeg;

// Stations B_i = T_base_flange_i built from the given flange poses, A_i = X^-1 B_i Y.
Problem stationsFrom(const std::vector<Pose>& flange) {
  const Pose X = test::makePose({2.0, -0.4, 0.3}, {1200, -300, 900});
  const Pose Y = test::makePose({0.1, 2.8, -0.2}, {15, -40, 120});
  std::vector<Pose> A, B;
  for (const auto& F : flange) {
    B.push_back(F);
    A.push_back(X.inverse() * F * Y);
  }
  return test::problemOf(A, B);
}

TEST(MotionCheck, RichMotionPasses) {
  std::mt19937 rng(1);
  const test::Rig rig = test::randomRig(rng, 8);
  const Problem p = test::problemOf(rig.A, rig.B);
  EXPECT_NO_THROW(checkMotion(p));
  const MotionStats s = motionStats(p);
  EXPECT_GT(s.max_rotation_deg, 20);
  EXPECT_GT(s.axis_spread_deg, 20);
}

TEST(MotionCheck, TwoPosesAreTooFew) {
  std::mt19937 rng(2);
  const test::Rig rig = test::randomRig(rng, 2);
  Problem p = test::problemOf(rig.A, rig.B);
  expectThrowWith<HandEyeMotionError>([&] { checkMotion(p); },
                                      "2 pose pairs are too few: capture at least 3");
  // And it is an invalid_argument for callers that catch those.
  EXPECT_THROW(checkMotion(p), std::invalid_argument);
}

TEST(MotionCheck, PureTranslationsAreRefused) {
  std::vector<Pose> flange;
  for (int i = 0; i < 6; ++i)
    flange.push_back(
        test::makePose({0.3, 0.2, 0.1}, {400.0 + 30 * i, 50.0 * (i % 3), 600.0 - 20 * i}));
  expectThrowWith<HandEyeMotionError>(
      [&] { checkMotion(stationsFrom(flange)); },
      "the largest rotation between any two robot (flange poses) poses is 0.00 deg (need at "
      "least 5.00 deg");
  expectThrowWith<HandEyeMotionError>([&] { checkMotion(stationsFrom(flange)); },
                                      "tilt the flange between poses");
}

TEST(MotionCheck, SmallRotationsAreRefused) {
  std::vector<Pose> flange;
  for (int i = 0; i < 6; ++i)
    flange.push_back(
        test::makePose({0.3 + 0.01 * i, 0.2, 0.1 - 0.01 * (i % 2)}, {400.0 + 30 * i, 0, 600}));
  expectThrowWith<HandEyeMotionError>([&] { checkMotion(stationsFrom(flange)); },
                                      "need at least 5.00 deg");
  MotionCheckOptions lenient;
  lenient.min_rotation_deg = 1;
  lenient.min_axis_spread_deg = 0;
  EXPECT_NO_THROW(checkMotion(stationsFrom(flange), lenient));
}

TEST(MotionCheck, RotationsAboutOneAxisAreRefused) {
  // Turning the wrist only: every relative rotation is about the base z axis.
  const Pose F0 = test::makePose({0.4, -0.3, 0.2}, {500, 100, 700});
  std::vector<Pose> flange;
  for (int i = 0; i < 8; ++i)
    flange.push_back(test::makePose({0, 0, 0.2 * i}, {10.0 * i, -5.0 * i, 3.0 * i}) * F0);
  expectThrowWith<HandEyeMotionError>(
      [&] { checkMotion(stationsFrom(flange)); },
      "all rotations between robot (flange poses) poses are about nearly the same axis");
  expectThrowWith<HandEyeMotionError>([&] { checkMotion(stationsFrom(flange)); },
                                      "rotate the flange about a different axis");
  // One more pose tilted about another axis makes it solvable.
  flange.push_back(test::makePose({0.3, 0, 0}, Eigen::Vector3d::Zero()) * F0);
  EXPECT_NO_THROW(checkMotion(stationsFrom(flange)));
}

TEST(MotionCheck, BadOptionsAreNamed) {
  MotionCheckOptions o;
  o.min_rotation_deg = -1;
  expectThrowWith<std::invalid_argument>([&] { o.check(); }, "min_rotation_deg");
}

}  // namespace
}  // namespace stria::handeye
