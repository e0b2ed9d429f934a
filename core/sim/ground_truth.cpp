#include "core/sim/ground_truth.h"

#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/yaml_util.h"

namespace stria::sim {
namespace {

std::vector<double> flat(const Pose& T) {
  const auto m = toRowMajor(T);
  return {m.begin(), m.end()};
}

}  // namespace

void writeGroundTruth(const std::filesystem::path& file, const GroundTruth& t) {
  writeYamlAtomic(file, [&](cv::FileStorage& f) {
    f << "format_version" << t.format_version;
    writeYamlString(f, "note", "virtual rig ground truth: for tests and accuracy reports only");
    writeYamlString(f, "rig", t.rig);
    writeYamlString(f, "seed", std::to_string(t.seed));
    f << "camera"
      << "{";
    f << "width" << t.camera.width << "height" << t.camera.height;
    f << "fx" << t.camera.fx << "fy" << t.camera.fy << "cx" << t.camera.cx << "cy" << t.camera.cy;
    const auto& d = t.camera.dist;
    f << "dist" << std::vector<double>{d.k1, d.k2, d.p1, d.p2, d.k3};
    f << "}";
    f << "T_base_cam" << flat(t.T_base_cam);
    f << "T_flange_board" << flat(t.T_flange_board);
    f << "T_flange_tool" << flat(t.T_flange_tool);
    f << "T_cam_galvo" << flat(t.T_cam_galvo);
    f << "T_tool_board" << flat(t.T_tool_board);
    for (const auto& [key, views] : {std::pair{"camera_views", &t.camera_views},
                                     std::pair{"handeye_views", &t.handeye_views}}) {
      f << key << "[";
      for (const auto& v : *views) {
        f << "{";
        writeYamlString(f, "name", v.name);
        f << "T_cam_board" << flat(v.T_cam_board);
        f << "T_base_flange" << flat(v.T_base_flange);
        f << "}";
      }
      f << "]";
    }
    for (const auto& [key, poses] :
         {std::pair{"galvo_poses", &t.galvo_poses}, std::pair{"laser_poses", &t.laser_poses}}) {
      if (poses->empty() && std::string(key) == "laser_poses") continue;
      f << key << "[";
      for (const auto& g : *poses) {
        f << "{";
        writeYamlString(f, "name", g.name);
        f << "T_cam_board" << flat(g.T_cam_board);
        f << "voltages" << g.voltages;
        f << "mirror_angles_rad" << g.mirror_angles_rad;
        f << "}";
      }
      f << "]";
    }
    if (t.fixed_laser) {
      const Eigen::Vector3d& n = t.laser_plane_normal;
      f << "laser_plane"
        << "{"
        << "normal" << std::vector<double>{n.x(), n.y(), n.z()} << "d_mm" << t.laser_plane_d_mm
        << "}";
    }
    f << "scans"
      << "[";
    for (const auto& sc : t.scans) {
      f << "{";
      writeYamlString(f, "name", sc.name);
      f << "voltages" << sc.voltages;
      f << "mirror_angles_rad" << sc.mirror_angles_rad;
      if (sc.has_plate) f << "T_cam_plate" << flat(sc.T_cam_plate);
      f << "}";
    }
    f << "]";
  });
}

GroundTruth readGroundTruth(const std::filesystem::path& file) {
  cv::FileStorage fs = openYamlForRead(file);
  const YamlMap m(fs.root(), file);
  GroundTruth t;
  t.format_version = m.getInt("format_version");
  if (t.format_version > 1) m.fail("format_version", "is newer than this Stria reads (1)");
  t.rig = m.getString("rig");
  t.seed = std::stoull(m.getString("seed"));
  const YamlMap c = m.getMap("camera");
  t.camera.width = c.getInt("width");
  t.camera.height = c.getInt("height");
  t.camera.fx = c.getReal("fx");
  t.camera.fy = c.getReal("fy");
  t.camera.cx = c.getReal("cx");
  t.camera.cy = c.getReal("cy");
  const auto d = c.getReals("dist", 5);
  t.camera.dist = {d[0], d[1], d[2], d[3], d[4]};
  t.T_base_cam = getRowMajorPose(m, "T_base_cam");
  t.T_flange_board = getRowMajorPose(m, "T_flange_board");
  t.T_flange_tool = getRowMajorPose(m, "T_flange_tool");
  if (m.has("T_cam_galvo")) t.T_cam_galvo = getRowMajorPose(m, "T_cam_galvo");
  if (m.has("T_tool_board")) t.T_tool_board = getRowMajorPose(m, "T_tool_board");
  int i = 0;
  for (const auto& [key, views] :
       {std::pair{"camera_views", &t.camera_views}, std::pair{"handeye_views", &t.handeye_views}}) {
    i = 0;
    for (const auto& node : m.raw(key)) {
      const YamlMap v(node, file, std::string(key) + "[" + std::to_string(i++) + "]");
      views->push_back({v.getString("name"), getRowMajorPose(v, "T_cam_board"),
                        getRowMajorPose(v, "T_base_flange")});
    }
  }
  for (const auto& [key, poses] :
       {std::pair{"galvo_poses", &t.galvo_poses}, std::pair{"laser_poses", &t.laser_poses}}) {
    i = 0;
    for (const auto& node : m.raw(key)) {
      const YamlMap v(node, file, std::string(key) + "[" + std::to_string(i++) + "]");
      GroundTruthGalvoPose g;
      g.name = v.getString("name");
      g.T_cam_board = getRowMajorPose(v, "T_cam_board");
      if (v.has("voltages")) g.voltages = v.getReals("voltages");
      if (v.has("mirror_angles_rad")) g.mirror_angles_rad = v.getReals("mirror_angles_rad");
      poses->push_back(std::move(g));
    }
  }
  if (m.has("laser_plane")) {
    const YamlMap lp = m.getMap("laser_plane");
    const auto n = lp.getReals("normal", 3);
    t.fixed_laser = true;
    t.laser_plane_normal = Eigen::Vector3d(n[0], n[1], n[2]);
    t.laser_plane_d_mm = lp.getReal("d_mm");
  }
  i = 0;
  for (const auto& node : m.raw("scans")) {
    const YamlMap v(node, file, "scans[" + std::to_string(i++) + "]");
    GroundTruthScan sc;
    sc.name = v.getString("name");
    if (v.has("voltages")) sc.voltages = v.getReals("voltages");
    if (v.has("mirror_angles_rad")) sc.mirror_angles_rad = v.getReals("mirror_angles_rad");
    if (v.has("T_cam_plate")) {
      sc.has_plate = true;
      sc.T_cam_plate = getRowMajorPose(v, "T_cam_plate");
    }
    t.scans.push_back(std::move(sc));
  }
  return t;
}

}  // namespace stria::sim
