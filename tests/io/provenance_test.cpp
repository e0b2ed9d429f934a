// Provenance (issue 19): what each calibration section was computed from, its content hash, the
// stale flags that follow when an input section changes, and the chain `stria status` shows.
#include "core/io/provenance.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "core/io/calibration_file.h"
#include "core/ops/provenance.h"
#include "core/ops/status.h"
#include "io/io_test_util.h"
#include "stria/version.h"
#include "support/test_support.h"

namespace stria {
namespace {

using test::contains;
using test::errorOf;
using test::readText;
using test::TempDir;
using test::writeText;

CameraSection camera(double fx = 1234.5) {
  CameraSection c;
  c.model.width = 1280;
  c.model.height = 1024;
  c.model.fx = fx;
  c.model.fy = fx + 0.25;
  c.model.cx = 640.1;
  c.model.cy = 511.9;
  c.model.dist = {-0.11, 0.07, 1e-4, -2e-4, 0};
  c.rms_px = 0.123;
  c.views_used = 13;
  c.board = "chessboard:11x8:25";
  c.solved_at = "2026-12-21T10:00:00Z";
  c.provenance = ops::newProvenance("zhang", "board=chessboard:11x8:25 flags=");
  return c;
}

GalvoSection galvo() {
  GalvoSection g;
  g.model.phi_coeffs = {0.01, 0.05};
  g.voltages = {-1, 0, 1};
  g.plane_rms_mm = {0.02, 0.03, 0.02};
  g.phi_residuals_rad = {1e-5, -2e-5, 1e-5};
  g.rms_mm = 0.025;
  g.holdout_rms_mm = 0.03;
  g.solved_at = "2026-12-21T10:10:00Z";
  return g;
}

// A chain computed in order: camera, then galvo and hand-eye from it, then the tool from the
// hand-eye, each with its provenance as the steps record it.
RigCalibration calibratedChain() {
  RigCalibration rig;
  rig.camera = camera();
  rig.galvo = galvo();
  rig.galvo->provenance = ops::newProvenance("paper", "inlier_threshold_mm=0.5");
  ops::recordInputSection(rig.galvo->provenance, rig, "camera");
  rig.handeye = HandEyeSection{};
  rig.handeye->method = "refined";
  // Rotations as a solver makes them (not exactly representable in decimal).
  rig.handeye->X.linear() =
      Eigen::AngleAxisd(2.7, Eigen::Vector3d(0.3, -0.4, 0.866).normalized()).toRotationMatrix();
  rig.handeye->X.translation() = Eigen::Vector3d(800, 10, 900);
  rig.handeye->Y.linear() =
      Eigen::AngleAxisd(0.01, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  rig.handeye->rms_trans_mm = 0.31;
  rig.handeye->solved_at = "2026-12-21T10:20:00Z";
  rig.tool = ToolSection{};
  rig.tool->T_flange_tool.translation() = Eigen::Vector3d(0, 0, 150);
  rig.tool->source = "tool_board.yaml";
  rig.tool->solved_at = rig.handeye->solved_at;
  ops::stampHandEyeProvenance(rig, &*rig.camera, {}, {}, "robust=0", true);
  return rig;
}

const ops::SectionStatus& section(const std::vector<ops::SectionStatus>& all,
                                  const std::string& name) {
  for (const auto& s : all)
    if (s.name == name) return s;
  throw std::runtime_error("no section " + name);
}

TEST(Provenance, Fnv1aKnownValues) {
  // The published FNV-1a 64-bit test vectors.
  EXPECT_EQ(contentHash(""), "cbf29ce484222325");
  EXPECT_EQ(contentHash("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(contentHash("foobar"), "85944171f73967e8");
  TempDir tmp;
  writeText(tmp / "f.bin", "foobar");
  EXPECT_EQ(fileHash(tmp / "f.bin"), "85944171f73967e8");
  EXPECT_TRUE(contains(errorOf([&] { fileHash(tmp / "missing.png"); }), "missing.png"));
}

TEST(Provenance, RoundTripsAndKeepsTheContentHash) {
  TempDir tmp;
  const RigCalibration rig = calibratedChain();
  writeCalibration(tmp / "c.yaml", rig);
  const std::string text = readText(tmp / "c.yaml");
  EXPECT_TRUE(contains(text, "provenance:")) << text;
  const RigCalibration back = readCalibration(tmp / "c.yaml");
  for (const char* name : kCalibrationSections) {
    SCOPED_TRACE(name);
    // A write and a read keep every section's content hash (the stale check relies on it).
    EXPECT_EQ(sectionHash(back, name), sectionHash(rig, name));
    const Provenance* a = sectionProvenance(rig, name);
    const Provenance* b = sectionProvenance(back, name);
    ASSERT_EQ(a == nullptr, b == nullptr);
    if (!a) continue;
    EXPECT_EQ(b->computed_at, a->computed_at);
    EXPECT_EQ(b->software_version, kVersion);
    EXPECT_EQ(b->method, a->method);
    EXPECT_EQ(b->options, a->options);
    ASSERT_EQ(b->inputs.size(), a->inputs.size());
    for (std::size_t i = 0; i < a->inputs.size(); ++i) {
      EXPECT_EQ(b->inputs[i].section, a->inputs[i].section);
      EXPECT_EQ(b->inputs[i].hash, a->inputs[i].hash);
    }
  }
  // ... and so do further rewrites (a later step rewrites the file with the sections it keeps).
  writeCalibration(tmp / "c2.yaml", back);
  const RigCalibration again = readCalibration(tmp / "c2.yaml");
  for (const char* name : kCalibrationSections)
    EXPECT_EQ(sectionHash(again, name), sectionHash(rig, name)) << name;
  EXPECT_EQ(back.galvo->provenance.inputHash("camera"), sectionHash(*rig.camera));
  EXPECT_EQ(back.handeye->provenance.inputHash("camera"), sectionHash(*rig.camera));
  EXPECT_EQ(back.tool->provenance.inputHash("handeye"), sectionHash(*rig.handeye));
  // The provenance is not part of the hash; every value is.
  RigCalibration other = rig;
  other.camera->provenance.computed_at = "2030-01-01T00:00:00Z";
  EXPECT_EQ(sectionHash(other, "camera"), sectionHash(rig, "camera"));
  other.camera->model.cx = std::nextafter(other.camera->model.cx, 1e9);
  EXPECT_NE(sectionHash(other, "camera"), sectionHash(rig, "camera"));
  EXPECT_EQ(sectionHash(RigCalibration{}, "galvo"), "");
  EXPECT_TRUE(contains(errorOf<std::invalid_argument>([&] { sectionHash(rig, "lens"); }), "lens"));
}

TEST(Provenance, SessionCapturesAreHashedRelativeToTheSession) {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "s/galvo/pose_000");
  writeText(tmp / "s/galvo/pose_000/laser_off.png", "off");
  writeText(tmp / "s/galvo/pose_000/U_1.0000.png", "on");
  Provenance p = ops::newProvenance("paper", "");
  ops::recordSessionCaptures(p, tmp / "s", "galvo");
  ASSERT_EQ(p.captures.size(), 2u);
  EXPECT_EQ(p.captures[0].file, "galvo/pose_000/U_1.0000.png");
  EXPECT_EQ(p.captures[0].hash, contentHash("on"));
  EXPECT_EQ(p.captures[1].file, "galvo/pose_000/laser_off.png");
  EXPECT_TRUE(contains(p.session, "/s")) << p.session;
  EXPECT_TRUE(std::filesystem::path(p.session).is_absolute());
}

TEST(Provenance, OldFilesWithoutProvenanceLoadAsUnknown) {
  TempDir tmp;
  // A calibration file as Stria wrote it before provenance (format_version 1, no provenance).
  writeText(tmp / "old.yaml",
            "%YAML:1.0\n---\nformat_version: 1\nsoftware_version: \"0.1.0\"\n"
            "camera:\n   image_width: 640\n   image_height: 480\n   fx: 500.\n   fy: 500.\n"
            "   cx: 319.5\n   cy: 239.5\n   dist: [ 0., 0., 0., 0., 0. ]\n   std_fx: 0.1\n"
            "   std_fy: 0.1\n   std_cx: 0.1\n   std_cy: 0.1\n   std_dist: [ 0., 0., 0., 0., 0. ]\n"
            "   rms_px: 0.2\n   views_used: 12\n   solved_at: \"2024-05-01T12:00:00Z\"\n"
            "handeye:\n   setup: eye-to-hand\n   method: refined\n"
            "   X: [ 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n"
            "   Y: [ 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n"
            "   solved_at: \"2024-05-02T12:00:00Z\"\n");
  const RigCalibration rig = readCalibration(tmp / "old.yaml");
  ASSERT_TRUE(rig.camera && rig.handeye);
  EXPECT_FALSE(rig.camera->provenance.known());
  EXPECT_FALSE(rig.handeye->provenance.known());
  const auto sections = ops::sectionStatuses(rig);
  EXPECT_EQ(section(sections, "camera").state, ops::StepState::Unknown);
  EXPECT_TRUE(contains(section(sections, "camera").reason, "unknown provenance"));
  EXPECT_EQ(section(sections, "camera").computed_at, "2024-05-01T12:00:00Z");
  EXPECT_EQ(section(sections, "galvo").state, ops::StepState::NotDone);
  const ops::ChainStatus chain = ops::chainStatusFromFiles(tmp / "old.yaml");
  EXPECT_EQ(ops::stepStateName(chain.step("camera")->state), "unknown");
  EXPECT_EQ(chain.next, "laser_planes");  // unknown counts as usable, the planes are missing
  EXPECT_NO_THROW(ops::refuseStaleForMove(rig, tmp / "old.yaml", false));
  // Rewritten as it was read, it stays without provenance.
  writeCalibration(tmp / "again.yaml", rig);
  EXPECT_FALSE(contains(readText(tmp / "again.yaml"), "provenance"));
}

TEST(Provenance, MalformedProvenanceNamesTheKey) {
  TempDir tmp;
  RigCalibration rig;
  rig.camera = camera();
  writeCalibration(tmp / "c.yaml", rig);
  std::string text = readText(tmp / "c.yaml");
  const auto at = text.find("computed_at:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("computed_at:").size(), "computed_on:");
  writeText(tmp / "bad.yaml", text);
  const std::string e = errorOf([&] { readCalibration(tmp / "bad.yaml"); });
  EXPECT_TRUE(contains(e, "camera.provenance.computed_at")) << e;
  EXPECT_TRUE(contains(e, "bad.yaml")) << e;
}

TEST(Stale, ChangedCameraMakesGalvoAndHandEyeStale) {
  TempDir tmp;
  const auto file = tmp / "c.yaml";
  writeCalibration(file, calibratedChain());
  ops::ChainStatus chain = ops::chainStatusFromFiles(file);
  for (const char* s : {"camera", "laser_planes", "handeye_tool"})
    EXPECT_EQ(chain.step(s)->state, ops::StepState::Done) << s << ": " << chain.step(s)->reason;
  EXPECT_EQ(chain.next, "scan");
  EXPECT_NO_THROW(ops::refuseStaleForMove(readCalibration(file), file, false));

  // The camera is calibrated again (a new section: other numbers, another time).
  RigCalibration rig = readCalibration(file);
  const std::string old_hash = sectionHash(*rig.camera);
  rig.camera = camera(1240.0);
  const std::string new_hash = sectionHash(*rig.camera);
  ASSERT_NE(old_hash, new_hash);
  writeCalibration(file, rig);

  const RigCalibration now = readCalibration(file);
  const auto sections = ops::sectionStatuses(now);
  EXPECT_EQ(section(sections, "camera").state, ops::StepState::Done);
  for (const char* s : {"galvo", "handeye"}) {
    SCOPED_TRACE(s);
    EXPECT_EQ(section(sections, s).state, ops::StepState::Stale);
    EXPECT_EQ(section(sections, s).reason, "camera section changed since this was computed (hash " +
                                               old_hash + ", now " + new_hash + ")");
  }
  // The tool's own input (the hand-eye) did not change, but it is stale through it.
  EXPECT_EQ(section(sections, "tool").state, ops::StepState::Stale);
  EXPECT_TRUE(contains(section(sections, "tool").reason, "handeye"))
      << section(sections, "tool").reason;

  chain = ops::chainStatusFromFiles(file);
  EXPECT_EQ(chain.step("camera")->state, ops::StepState::Done);
  EXPECT_EQ(chain.step("laser_planes")->state, ops::StepState::Stale);
  EXPECT_EQ(chain.step("handeye_tool")->state, ops::StepState::Stale);
  EXPECT_TRUE(contains(chain.step("handeye_tool")->reason, "camera section changed"));
  EXPECT_EQ(chain.next, "laser_planes");
  EXPECT_FALSE(chain.step("move")->ready);

  const std::string e = errorOf([&] { ops::refuseStaleForMove(now, file, false); });
  EXPECT_TRUE(contains(e, "galvo section")) << e;
  EXPECT_TRUE(contains(e, "c.yaml")) << e;
  EXPECT_TRUE(contains(e, "camera section changed")) << e;
  EXPECT_TRUE(contains(e, "handeye")) << e;
  EXPECT_TRUE(contains(e, "--allow-stale")) << e;
  EXPECT_NO_THROW(ops::refuseStaleForMove(now, file, true));

  // Solving the hand-eye again with the new camera clears its flag (the galvo stays stale).
  RigCalibration redone = now;
  redone.handeye->solved_at = "2026-12-21T11:00:00Z";
  ops::stampHandEyeProvenance(redone, &*redone.camera, {}, {}, "", true);
  const auto after = ops::sectionStatuses(redone);
  EXPECT_EQ(section(after, "handeye").state, ops::StepState::Done);
  EXPECT_EQ(section(after, "tool").state, ops::StepState::Done);
  EXPECT_EQ(section(after, "galvo").state, ops::StepState::Stale);
  // Removing the camera section leaves its dependants stale, not done.
  redone.camera.reset();
  EXPECT_TRUE(contains(section(ops::sectionStatuses(redone), "handeye").reason, "removed"));
}

TEST(Stale, SessionStepsFollowTheirFiles) {
  TempDir tmp;
  const auto s = tmp / "s";
  std::filesystem::create_directories(s / "clouds");
  RigCalibration rig = calibratedChain();
  rig.camera->provenance.computed_at = rig.galvo->provenance.computed_at =
      rig.handeye->provenance.computed_at = rig.tool->provenance.computed_at =
          "2026-12-21T10:00:00Z";
  ops::ChainStatus chain = ops::chainStatus(rig, s);
  EXPECT_EQ(chain.step("scan")->state, ops::StepState::NotDone);
  EXPECT_TRUE(chain.step("scan")->ready);
  EXPECT_FALSE(chain.step("locate")->ready);
  EXPECT_EQ(chain.next, "scan");

  writeText(s / "clouds/scan_000.ply", "ply\n");
  writeText(s / "target.yaml", "format_version: 1\n");
  chain = ops::chainStatus(rig, s);
  EXPECT_EQ(chain.step("scan")->state, ops::StepState::Done);
  EXPECT_EQ(chain.step("scan")->detail, "scan_000.ply");
  EXPECT_EQ(chain.step("locate")->state, ops::StepState::Done);
  EXPECT_EQ(chain.step("move")->state, ops::StepState::NotDone);  // a move is never recorded
  EXPECT_TRUE(chain.step("move")->ready);
  EXPECT_EQ(chain.next, "move");

  // A cloud older than the calibration was triangulated with the planes before them.
  const auto old = std::filesystem::file_time_type::clock::now() - std::chrono::hours(24 * 365 * 3);
  std::filesystem::last_write_time(s / "clouds/scan_000.ply", old);
  chain = ops::chainStatus(rig, s);
  EXPECT_EQ(chain.step("scan")->state, ops::StepState::Stale);
  EXPECT_TRUE(contains(chain.step("scan")->reason, "older than")) << chain.step("scan")->reason;
  // ... and a target older than the newest cloud was located in an earlier scan.
  std::filesystem::last_write_time(s / "clouds/scan_000.ply",
                                   std::filesystem::file_time_type::clock::now());
  std::filesystem::last_write_time(s / "target.yaml", old);
  chain = ops::chainStatus(rig, s);
  EXPECT_EQ(chain.step("scan")->state, ops::StepState::Done);
  EXPECT_EQ(chain.step("locate")->state, ops::StepState::Stale);
  // What the workbench holds counts.
  ops::HeldResults held;
  held.target_at = "2099-01-01T00:00:00Z";
  EXPECT_EQ(ops::chainStatus(rig, s, held).step("locate")->state, ops::StepState::Done);
  // A cloud the workbench holds is judged like a file: older than the calibration, it is stale.
  ops::HeldResults old_cloud;
  old_cloud.cloud_at = "2026-12-21T09:00:00Z";
  chain = ops::chainStatus(rig, tmp / "empty", old_cloud);
  EXPECT_EQ(chain.step("scan")->state, ops::StepState::Stale);
  old_cloud.cloud_at = "2026-12-21T11:00:00Z";
  EXPECT_EQ(ops::chainStatus(rig, tmp / "empty", old_cloud).step("scan")->state,
            ops::StepState::Done);
}

TEST(Stale, UnreadableCalibrationFailsTheCalibrationSteps) {
  TempDir tmp;
  writeText(tmp / "c.yaml", "%YAML:1.0\n---\nformat_version: 1\ncamera: 3\n");
  const ops::ChainStatus chain = ops::chainStatusFromFiles(tmp / "c.yaml");
  EXPECT_EQ(chain.step("camera")->state, ops::StepState::Failed);
  EXPECT_TRUE(contains(chain.step("camera")->reason, "c.yaml")) << chain.step("camera")->reason;
  EXPECT_EQ(chain.next, "camera");
  // A file that does not exist yet is a chain with nothing done.
  const ops::ChainStatus none = ops::chainStatusFromFiles(tmp / "none.yaml");
  EXPECT_EQ(none.step("camera")->state, ops::StepState::NotDone);
  EXPECT_TRUE(none.step("camera")->ready);
  EXPECT_FALSE(none.step("laser_planes")->ready);
}

}  // namespace
}  // namespace stria
