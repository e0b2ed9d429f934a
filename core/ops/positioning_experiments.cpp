#include "core/ops/positioning_experiments.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/io/calibration_file.h"
#include "core/io/session.h"
#include "core/ops/locate.h"
#include "core/ops/move.h"
#include "core/ops/predicted_error.h"
#include "core/ops/scan.h"
#include "core/robot/positioning.h"
#include "core/sim/capture.h"
#include "core/sim/galvo_sim.h"
#include "core/sim/ground_truth.h"
#include "core/sim/renderer.h"
#include "core/sim/robot_sim.h"

namespace stria::ops {
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Placement {
  double x, y, yaw_deg;
};
// Three placements near the field centre (750, 0) and three near its edge, as in the paper's
// Fig. 4. Each yaw is chosen so that the laser (from the galvo on the camera's +x side) and the
// camera both see the two slanted faces and the camera's end face at least ~70 deg off grazing,
// as an engineer would set the part down for a test.
const Placement kPositions[] = {{750, 0, 15},   {715, 35, 25},  {790, -30, 5},
                                {590, 115, 35}, {905, -105, 0}, {885, 125, 10}};
// Flange orientations (KUKA A B C, degrees): the tool points down (C = 180) turned about the
// vertical for the positions, tilted up to ~20 deg about varied axes for the angles.
const double kPositionAbc[][3] = {{0, 0, 180},   {15, 3, 178},  {-20, -4, 177},
                                  {30, 5, -178}, {-10, 2, 176}, {5, -3, -177}};
const double kAngleAbc[][3] = {{0, 0, 180},     {40, 15, 172},    {-60, -12, 170},
                               {120, 10, -168}, {-150, -15, 167}, {90, -18, 180}};

const sim::SimObject& findPrism(const sim::Rig& rig, int* index) {
  for (size_t i = 0; i < rig.objects.size(); ++i)
    if (rig.objects[i].type == sim::ObjectType::Prism) {
      *index = static_cast<int>(i);
      return rig.objects[i];
    }
  throw std::runtime_error("demo: rig '" + rig.name +
                           "' has no prism object, which the positioning experiments need");
}

// The ridge end whose end face the camera sees.
Eigen::Vector3d trueVertex(const sim::Rig& rig, const sim::SimObject& prism) {
  const Eigen::Vector3d cam = rig.camera.T_base_cam.translation();
  const double hl = prism.length_mm / 2;
  for (double sign : {-1.0, 1.0}) {
    const Eigen::Vector3d v = prism.T_base_object * Eigen::Vector3d(0, sign * hl, prism.height_mm);
    const Eigen::Vector3d n = prism.T_base_object.linear() * Eigen::Vector3d(0, sign, 0);
    if (n.dot(cam - v) > 0) return v;
  }
  throw std::runtime_error("demo: neither end face of the prism faces the camera");
}

// The voltage window whose sheets cover the prism with `margin_mm` of table around it.
std::pair<double, double> voltageWindow(const sim::Rig& rig, const sim::SimObject& prism,
                                        double margin_mm) {
  const double hw = prism.width_mm / 2 + margin_mm, hl = prism.length_mm / 2 + margin_mm;
  std::vector<Eigen::Vector3d> corners;
  for (double x : {-hw, hw})
    for (double y : {-hl, hl})
      for (double z : {0.0, prism.height_mm})
        corners.push_back(rig.camera.T_base_cam.inverse() *
                          (prism.T_base_object * Eigen::Vector3d(x, y, z)));
  const int steps = 2000;
  double lo = rig.galvo.voltage_max, hi = rig.galvo.voltage_min;
  std::vector<double> prev(corners.size(), 0);
  for (int i = 0; i <= steps; ++i) {
    const double u =
        rig.galvo.voltage_min + (rig.galvo.voltage_max - rig.galvo.voltage_min) * i / steps;
    const sim::LaserSheet sheet = sim::laserSheetAtAngle(rig, sim::mirrorAngle(rig.galvo, u));
    for (size_t k = 0; k < corners.size(); ++k) {
      const double d = sheet.normal.dot(corners[k]) + sheet.d;
      if (i > 0 && (d < 0) != (prev[k] < 0)) {
        lo = std::min(lo, u);
        hi = std::max(hi, u);
      }
      prev[k] = d;
    }
  }
  if (!(hi > lo)) throw std::runtime_error("demo: the laser does not sweep over the prism");
  return {lo, hi};
}

PositioningSummary summarise(const std::vector<PositioningCase>& a,
                             const std::vector<PositioningCase>& b) {
  PositioningSummary s;
  for (const auto* list : {&a, &b})
    for (const auto& c : *list) {
      if (!c.failure.empty()) {
        ++s.failed;
        continue;
      }
      s.max_error_mm = std::max(s.max_error_mm, c.error_mm);
      s.mean_error_mm += c.error_mm;
      s.max_touch_error_mm = std::max(s.max_touch_error_mm, c.touch_error_mm);
      s.mean_touch_error_mm += c.touch_error_mm;
      ++s.cases;
      if (c.predicted_error_mm && *c.predicted_error_mm > 0) {
        s.prediction_ratio += std::pow(c.error_mm / *c.predicted_error_mm, 2);
        ++s.predicted;
      }
    }
  s.prediction_ratio = s.predicted > 0 ? std::sqrt(s.prediction_ratio / s.predicted) : 0.0;
  if (s.cases > 0) {
    s.mean_error_mm /= s.cases;
    s.mean_touch_error_mm /= s.cases;
  }
  return s;
}

}  // namespace

PositioningReport runPositioningExperiments(const PositioningOptions& o, const Progress& progress) {
  const RigCalibration calib = readCalibration(o.calib);
  if (!calib.handeye || !calib.handeye->eyeToHand() || !calib.tool)
    throw std::runtime_error("demo: '" + o.calib.string() +
                             "' has no eye-to-hand hand-eye and tool sections");
  int prism_index = -1;
  const sim::SimObject prism = findPrism(o.rig, &prism_index);
  PrismSpec spec;
  spec.width_mm = prism.width_mm;  // the prism's drawing, as the engineer knows it
  spec.height_mm = prism.height_mm;
  spec.length_mm = prism.length_mm;

  sim::GroundTruth truth = sim::readGroundTruth(o.session / session_files::kGroundTruth);
  const sim::Renderer renderer(o.rig.camera);
  sim::RobotSim robot(o.rig.robot, o.seed * 104729 + 3);
  robot.setRepeatabilityEnabled(o.noise);
  const RotationConvention convention = parseRotationConvention(o.rig.robot.convention);
  PositioningReport report;
  report.convention = o.rig.robot.convention;

  const int placements = static_cast<int>(std::size(kPositions));
  for (int k = 0; k <= placements; ++k) {
    // k < placements: multi-position case k; k == placements: the multi-angle placement
    // (near the field centre, turned differently from case 1).
    const bool angles = k == placements;
    const Placement p = angles ? Placement{735, 15, 20} : kPositions[k];
    const std::string name = angles ? "case_angles" : viewName("case", k + 1);
    const double f0 = static_cast<double>(k) / (placements + 1);
    const double f1 = static_cast<double>(k + 1) / (placements + 1);
    sim::Rig rig = o.rig;
    sim::SimObject& placed = rig.objects[static_cast<size_t>(prism_index)];
    placed.T_base_object = Pose::Identity();
    placed.T_base_object.linear() =
        Eigen::AngleAxisd(p.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).matrix();
    placed.T_base_object.translation() << p.x, p.y, prism.T_base_object.translation().z();

    // Scan the prism, as the engineer would: a sweep over its voltage window.
    const auto [from, to] = voltageWindow(rig, placed, 25.0);
    sim::ScanPlan plan;
    plan.name = name;
    plan.from_volts = from;
    plan.to_volts = to;
    plan.steps = std::max(20, static_cast<int>(std::ceil((to - from) / o.scan_step_volts)) + 1);
    // Exposed so the faces the laser grazes still show a clear stripe (the direct faces stay
    // well below saturation).
    plan.exposure = o.scan_exposure;
    plan.auto_exposure = false;  // the fixed exposure above, tuned for the grazing faces
    plan.laser_off = true;
    sim::CaptureContext ctx{rig, renderer, robot, truth, o.session, o.seed + 1000 + k, o.noise};
    sim::captureScan(ctx, plan, scaledProgress(progress, f0, f0 + 0.8 * (f1 - f0)));

    ScanOptions sc;
    sc.calib = o.calib;
    sc.session = o.session;
    sc.scan_name = name;
    sc.frame = "base";
    sc.out = o.work_dir / (name + ".ply");
    scanSession(sc, scaledProgress(progress, f0 + 0.8 * (f1 - f0), f0 + 0.9 * (f1 - f0)));
    LocateOptions lo;
    lo.calib = o.calib;
    lo.cloud = sc.out;
    lo.prism.prism = spec;
    lo.out = o.work_dir / (name + "_target.yaml");
    const Eigen::Vector3d vertex_true = trueVertex(rig, placed);
    std::string failure;
    Pose T_base_target = Pose::Identity();
    try {
      T_base_target = *locateTarget(lo).T_base_target;
    } catch (const std::runtime_error& e) {
      failure = e.what();  // reported with the case; the others still run
    }

    const int count = angles ? static_cast<int>(std::size(kAngleAbc)) : 1;
    for (int j = 0; j < count; ++j) {
      const double* abc = angles ? kAngleAbc[j] : kPositionAbc[k];
      ApproachOrientation orientation;
      orientation.convention = RotationConvention::KukaABC;
      orientation.values = {abc[0] * kDeg, abc[1] * kDeg, abc[2] * kDeg};
      PositioningCase c;
      c.experiment = angles ? "multi-angle" : "multi-position";
      c.index = angles ? j + 1 : k + 1;
      c.orientation = orientation.toString();
      c.target_true_base = vertex_true;
      if (!failure.empty()) {
        c.failure = failure;
        c.target_base = Eigen::Vector3d::Constant(std::nan(""));
        c.vertex_error_mm = std::nan("");
        (angles ? report.multi_angle : report.multi_position).push_back(c);
        continue;
      }
      c.target_base = T_base_target.translation();
      c.vertex_error_mm = (c.target_base - vertex_true).norm();
      // Theoretical: the true tool tip on the true vertex, taught by hand (Eq. 12 with the true
      // tool); the controller's report.
      Pose T_base_vertex_true = Pose::Identity();
      T_base_vertex_true.translation() = vertex_true;
      const auto taught = robot.placeTrueFlange(
          flangePoseForTarget(T_base_vertex_true, orientation, o.rig.robot.T_flange_tool));
      if (!taught)
        throw std::runtime_error("demo: the robot cannot reach the prism vertex of " + name +
                                 " with orientation " + c.orientation);
      c.theoretical_flange = taught->T_base_flange_reported.translation();
      const auto values = poseValues(taught->T_base_flange_reported, convention);
      c.robot_orientation_deg.assign(values.begin() + 3, values.end());
      // Vision-guided: Stria's flange pose from the scan and the calibration file only.
      const MovePlan move = planMoveTo(T_base_target, orientation, calib.tool->T_flange_tool,
                                       o.rig.robot.nominal, taught->joints);
      c.vision_flange = move.T_base_flange.translation();
      c.error_mm = (c.vision_flange - c.theoretical_flange).norm();
      // The error the calibration predicts there (from the calibration file only).
      const PredictedError predicted = predictFlangeError(
          calib, calib.handeye->X.inverse() * T_base_target.translation(), move.T_base_tool);
      c.predicted_error_mm = predicted.mm;
      c.predicted_error_largest = predicted.largest;
      c.predicted_error_reason = predicted.reason;
      // Touch test: the robot really goes there.
      const auto moved = robot.moveTo(move.T_base_flange);
      if (!moved) throw std::runtime_error("demo: the virtual robot refused the move of " + name);
      c.touch_error_mm =
          ((moved->T_base_flange_true * o.rig.robot.T_flange_tool).translation() - vertex_true)
              .norm();
      (angles ? report.multi_angle : report.multi_position).push_back(c);
    }
  }
  report.summary = summarise(report.multi_position, report.multi_angle);
  reportProgress(progress, 1.0, "positioning experiments done");
  return report;
}

}  // namespace stria::ops
