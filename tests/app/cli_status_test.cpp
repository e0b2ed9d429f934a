// `stria status` and the move refusal (issue 19): the chain's JSON keys, stale sections after a
// camera recalibration, and `stria move` refusing them unless --allow-stale.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/calibration_file.h"
#include "core/ops/provenance.h"
#include "support/test_support.h"

namespace stria {
namespace {

using test::runStria;

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

CameraSection camera(double fx) {
  CameraSection c;
  c.model.width = 1280;
  c.model.height = 1024;
  c.model.fx = fx;
  c.model.fy = fx;
  c.model.cx = 640;
  c.model.cy = 512;
  c.rms_px = 0.15;
  c.views_used = 12;
  c.solved_at = ops::newProvenance("", "").computed_at;
  c.provenance = ops::newProvenance("zhang", "");
  return c;
}

// Camera, galvo and hand-eye + tool as the steps write them (the paper rig's 150 mm tool and
// roughly its camera pose), each section's provenance naming the sections it was made from.
RigCalibration chain() {
  RigCalibration rig;
  rig.camera = camera(2400);
  rig.galvo = GalvoSection{};
  rig.galvo->model.phi_coeffs = {0.0, 0.05};
  rig.galvo->voltages = {-1, 0, 1};
  rig.galvo->plane_rms_mm = {0.02, 0.02, 0.02};
  rig.galvo->phi_residuals_rad = {0, 0, 0};
  rig.galvo->rms_mm = 0.02;
  rig.galvo->provenance = ops::newProvenance("paper", "");
  ops::recordInputSection(rig.galvo->provenance, rig, "camera");
  rig.handeye = HandEyeSection{};
  rig.handeye->method = "refined";
  rig.handeye->X.translation() = Eigen::Vector3d(750, -350, 830);
  rig.handeye->rms_trans_mm = 0.3;
  rig.tool = ToolSection{};
  rig.tool->T_flange_tool.translation() = Eigen::Vector3d(0, 0, 150);
  ops::stampHandEyeProvenance(rig, &*rig.camera, {}, {}, "", true);
  return rig;
}

const nlohmann::json& step(const nlohmann::json& j, const std::string& name) {
  for (const auto& s : j["steps"])
    if (s["name"] == name) return s;
  throw std::runtime_error("no step " + name + " in " + j.dump());
}

TEST(CliStatus, JsonKeysAndStaleAfterACameraRecalibration) {
  test::TempDir tmp;
  const auto c = tmp / "c.yaml";
  // Nothing calibrated yet: every step not_done, the camera next.
  auto r = runStria("status --calib " + q(c) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"steps", "next", "calib", "session"})
    EXPECT_TRUE(j.contains(k)) << k << " missing in " << j.dump();
  ASSERT_EQ(j["steps"].size(), 6u);
  const char* names[] = {"camera", "laser_planes", "handeye_tool", "scan", "locate", "move"};
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& s = j["steps"][i];
    EXPECT_EQ(s["name"], names[i]);
    for (const char* k : {"name", "state", "computed_at", "inputs", "ready", "sections"})
      EXPECT_TRUE(s.contains(k)) << k << " missing in " << s.dump();
    EXPECT_EQ(s["state"], "not_done") << s.dump();
  }
  EXPECT_EQ(j["next"], "camera");
  EXPECT_EQ(step(j, "handeye_tool")["inputs"], nlohmann::json::array({"camera"}));
  EXPECT_EQ(step(j, "move")["inputs"], nlohmann::json::array({"handeye_tool", "locate"}));

  writeCalibration(c, chain());
  std::filesystem::create_directories(tmp / "s/clouds");
  r = runStria("status --calib " + q(c) + " --session " + q(tmp / "s") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  for (const char* s : {"camera", "laser_planes", "handeye_tool"}) {
    EXPECT_EQ(step(j, s)["state"], "done") << step(j, s).dump();
    EXPECT_FALSE(step(j, s).contains("reason")) << step(j, s).dump();
    EXPECT_FALSE(step(j, s)["computed_at"].get<std::string>().empty());
  }
  EXPECT_EQ(step(j, "laser_planes")["detail"], "galvo");
  EXPECT_EQ(step(j, "camera")["figure"]["name"], "rms_px");
  EXPECT_DOUBLE_EQ(step(j, "camera")["figure"]["value"].get<double>(), 0.15);
  const auto& he = step(j, "handeye_tool")["sections"];
  ASSERT_EQ(he.size(), 2u);
  EXPECT_EQ(he[0]["name"], "handeye");
  EXPECT_EQ(he[0]["recorded_inputs"][0]["section"], "camera");
  EXPECT_EQ(he[0]["recorded_inputs"][0]["hash"], sectionHash(*readCalibration(c).camera));
  EXPECT_EQ(he[1]["name"], "tool");
  EXPECT_EQ(he[1]["recorded_inputs"][0]["section"], "handeye");
  EXPECT_EQ(j["next"], "scan");

  // The camera calibrated again: galvo and hand-eye were made with the old one.
  RigCalibration rig = readCalibration(c);
  const std::string old_hash = sectionHash(*rig.camera);
  rig.camera = camera(2410);
  writeCalibration(c, rig);
  r = runStria("status --calib " + q(c) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(step(j, "camera")["state"], "done");
  for (const char* s : {"laser_planes", "handeye_tool"}) {
    EXPECT_EQ(step(j, s)["state"], "stale") << step(j, s).dump();
    ASSERT_TRUE(step(j, s).contains("reason"));
    const std::string reason = step(j, s)["reason"];
    EXPECT_TRUE(has(reason, "camera section changed since this was computed (hash " + old_hash))
        << reason;
  }
  EXPECT_EQ(j["next"], "laser_planes");

  // The text form: one line per step, the next one marked.
  r = runStria("status --calib " + q(c));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "> laser_planes")) << r.out;
  EXPECT_TRUE(has(r.out, "stale")) << r.out;
  EXPECT_TRUE(has(r.out, "next: laser_planes")) << r.out;

  r = runStria("status --calib " + q(c) + " --session " + q(tmp / "nowhere"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "nowhere")) << r.err;
  r = runStria("status --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--calib")) << r.err;
  r = runStria("status --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(has(r.out, "--session DIR")) << r.out;
  EXPECT_TRUE(has(runStria("--help").out, "status")) << "not in the command list";
}

TEST(CliStatus, MoveRefusesAStaleSectionUnlessAllowed) {
  test::TempDir tmp;
  const auto c = tmp / "c.yaml";
  writeCalibration(c, chain());
  const std::string move = "move --calib " + q(c) +
                           " --vertex 700,0,40 --frame base --orientation kuka-abc:0,0,180 "
                           "--dry-run --json";
  auto r = runStria(move);
  ASSERT_EQ(r.exit_code, 0) << r.err;  // fresh: planned as before
  auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.contains("stale_sections"));
  const auto planned = j["T_base_flange"];

  RigCalibration rig = readCalibration(c);
  rig.camera = camera(2410);
  writeCalibration(c, rig);
  r = runStria(move);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(has(r.err, "section of '" + c.string() + "' is stale")) << r.err;
  EXPECT_TRUE(has(r.err, "camera section changed")) << r.err;
  EXPECT_TRUE(has(r.err, "handeye")) << r.err;
  EXPECT_TRUE(has(r.err, "--allow-stale")) << r.err;

  r = runStria(move + " --allow-stale");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  for (const char* k : {"T_base_flange", "flange_pose", "T_base_tool", "target_base_mm",
                        "joints_deg", "orientation", "executed", "kinematics_source"})
    EXPECT_TRUE(j.contains(k)) << k << " missing in " << j.dump();
  EXPECT_EQ(j["T_base_flange"], planned);  // the same plan, only allowed
  ASSERT_TRUE(j.contains("stale_sections"));
  std::vector<std::string> stale;
  for (const auto& s : j["stale_sections"]) stale.push_back(s["name"]);
  EXPECT_NE(std::find(stale.begin(), stale.end(), "handeye"), stale.end()) << j.dump();
  EXPECT_NE(std::find(stale.begin(), stale.end(), "galvo"), stale.end()) << j.dump();
  EXPECT_TRUE(has(r.err, "WARNING")) << r.err;
}

}  // namespace
}  // namespace stria
