#include "core/sim/rig.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/core/persistence.hpp>
#include <sstream>
#include <stdexcept>

#include "core/geometry/rotation.h"
#include "core/io/robot_model_file.h"
#include "core/io/yaml_util.h"

namespace stria::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The rig file's view of one YAML map: io's checked YamlMap (which names the file and the key
// path in every error) plus the defaults and pose form of this format.
class Reader {
 public:
  Reader(const cv::FileNode& node, const std::string& source, const std::string& path)
      : map_(node, source, path) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    map_.fail(key, what);
  }
  bool has(const std::string& key) const { return map_.has(key); }
  Reader child(const std::string& key) const {
    const cv::FileNode n = map_.raw(key);
    if (n.empty() || !n.isMap()) fail(key, "missing or not a map");
    return Reader(n, source(), join(key));
  }
  double number(const std::string& key) const { return map_.getReal(key); }
  double number(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }
  int integer(const std::string& key) const { return map_.getInt(key); }
  int integer(const std::string& key, int fallback) const {
    return has(key) ? integer(key) : fallback;
  }
  std::string text(const std::string& key) const { return map_.getString(key); }
  std::string text(const std::string& key, const std::string& fallback) const {
    return map_.getString(key, fallback);
  }
  std::vector<double> numbers(const std::string& key, size_t count) const {
    return map_.getReals(key, count);
  }
  Eigen::Vector3d vec3(const std::string& key) const {
    const auto v = numbers(key, 3);
    return {v[0], v[1], v[2]};
  }
  // A pose map: xyz_mm [x, y, z] and abc_deg [A, B, C] (KUKA ZYX intrinsic).
  Pose pose(const std::string& key) const { return getPose(map_, key); }
  const cv::FileNode& node() const { return map_.node(); }
  const YamlMap& map() const { return map_; }
  std::string source() const { return map_.file().string(); }
  std::string join(const std::string& key) const { return map_.keyPath(key); }

 private:
  YamlMap map_;
};

void requireRange(const Reader& r, const std::string& key, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    r.fail(key, "value " + std::to_string(v) + " outside [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
}

SimCamera readCamera(const Reader& r) {
  SimCamera c;
  c.model.width = r.integer("width");
  c.model.height = r.integer("height");
  c.model.fx = r.number("fx");
  c.model.fy = r.number("fy");
  c.model.cx = r.number("cx");
  c.model.cy = r.number("cy");
  const auto d = r.numbers("dist", 5);
  c.model.dist = {d[0], d[1], d[2], d[3], d[4]};
  try {
    c.model.check();
  } catch (const std::exception& e) {
    r.fail("", e.what());
  }
  c.bit_depth = r.integer("bit_depth", 8);
  if (c.bit_depth != 8 && c.bit_depth != 12 && c.bit_depth != 16)
    r.fail("bit_depth", "must be 8, 12 or 16");
  c.read_noise_dn = r.number("read_noise_dn", c.read_noise_dn);
  c.full_well_electrons = r.number("full_well_electrons", c.full_well_electrons);
  c.blur_sigma_px = r.number("blur_sigma_px", c.blur_sigma_px);
  c.exposure = r.number("exposure", c.exposure);
  c.white_level = r.number("white_level", c.white_level);
  c.black_level_dn = r.number("black_level_dn", c.black_level_dn);
  c.ambient = r.number("ambient", c.ambient);
  c.edge_samples = r.integer("edge_samples", c.edge_samples);
  requireRange(r, "read_noise_dn", c.read_noise_dn, 0, 1e4);
  requireRange(r, "full_well_electrons", c.full_well_electrons, 0, 1e7);
  requireRange(r, "blur_sigma_px", c.blur_sigma_px, 0, 20);
  requireRange(r, "exposure", c.exposure, 0, 1e3);
  requireRange(r, "white_level", c.white_level, 0, 1);
  requireRange(r, "ambient", c.ambient, 0, 1);
  requireRange(r, "edge_samples", c.edge_samples, 1, 64);
  c.T_base_cam = r.pose("T_base_cam");
  return c;
}

SimGalvo readGalvo(const Reader& r) {
  SimGalvo g;
  g.T_cam_galvo = r.pose("T_cam_galvo");
  g.mirror_offset_mm = r.number("mirror_offset_mm", g.mirror_offset_mm);
  g.angle_at_zero_deg = r.number("angle_at_zero_deg", g.angle_at_zero_deg);
  g.deg_per_volt = r.number("deg_per_volt", g.deg_per_volt);
  g.voltage_min = r.number("voltage_min", g.voltage_min);
  g.voltage_max = r.number("voltage_max", g.voltage_max);
  g.angle_jitter_deg = r.number("angle_jitter_deg", g.angle_jitter_deg);
  if (!(g.voltage_min < g.voltage_max)) r.fail("voltage_min", "must be below voltage_max");
  if (g.deg_per_volt == 0) r.fail("deg_per_volt", "must not be zero");
  requireRange(r, "angle_jitter_deg", g.angle_jitter_deg, 0, 10);
  return g;
}

SimLaser readLaser(const Reader& r, bool has_galvo) {
  SimLaser l;
  if (has_galvo) {
    if (r.has("T_cam_laser"))
      r.fail("T_cam_laser",
             "only for a fixed laser (galvo: none); a galvo's laser is placed by "
             "origin_galvo_mm and direction_galvo");
    l.origin_galvo_mm = r.vec3("origin_galvo_mm");
    l.direction_galvo = r.vec3("direction_galvo");
    if (l.direction_galvo.norm() < 1e-9) r.fail("direction_galvo", "must not be zero");
    l.direction_galvo.normalize();
  } else {
    if (r.has("origin_galvo_mm") || r.has("direction_galvo"))
      r.fail("origin_galvo_mm", "a fixed laser (galvo: none) is placed by T_cam_laser only");
    l.T_cam_laser = r.pose("T_cam_laser");
  }
  l.sheet_sigma_mm = r.number("sheet_sigma_mm", l.sheet_sigma_mm);
  l.power = r.number("power", l.power);
  requireRange(r, "sheet_sigma_mm", l.sheet_sigma_mm, 1e-3, 100);
  requireRange(r, "power", l.power, 0, 1e3);
  return l;
}

SimBoard readBoard(const Reader& r) {
  SimBoard b;
  try {
    b.spec = BoardSpec::parse(r.text("spec"));
  } catch (const std::invalid_argument& e) {
    r.fail("spec", e.what());
  }
  b.margin_mm = r.number("margin_mm", b.margin_mm);
  b.white_albedo = r.number("white_albedo", b.white_albedo);
  b.black_albedo = r.number("black_albedo", b.black_albedo);
  requireRange(r, "margin_mm", b.margin_mm, 0, 1e3);
  requireRange(r, "white_albedo", b.white_albedo, 0, 1);
  requireRange(r, "black_albedo", b.black_albedo, 0, 1);
  return b;
}

SimObject readObject(const Reader& r) {
  SimObject o;
  o.name = r.text("name");
  const std::string type = r.text("type");
  o.T_base_object = r.pose("pose");
  o.albedo = r.number("albedo", o.albedo);
  requireRange(r, "albedo", o.albedo, 0, 1);
  if (type == "plane") {
    o.type = ObjectType::Plane;
    const auto s = r.numbers("size_mm", 2);
    o.size_x_mm = s[0];
    o.size_y_mm = s[1];
    if (!(o.size_x_mm > 0 && o.size_y_mm > 0)) r.fail("size_mm", "sizes must be positive");
  } else if (type == "prism") {
    o.type = ObjectType::Prism;
    o.width_mm = r.number("width_mm");
    o.height_mm = r.number("height_mm");
    o.length_mm = r.number("length_mm");
    if (!(o.width_mm > 0 && o.height_mm > 0 && o.length_mm > 0))
      r.fail("width_mm", "prism width, height and length must be positive");
  } else {
    r.fail("type", "unknown object type '" + type + "' (expected plane or prism)");
  }
  return o;
}

// [da_mm, dalpha_deg, dd_mm, dtheta_deg] per joint; zeros when the key is absent.
std::vector<DhError> readDhError(const Reader& r, size_t dof) {
  std::vector<DhError> error(dof, DhError{0, 0, 0, 0});
  if (!r.has("dh_error")) return error;
  const cv::FileNode n = r.node()["dh_error"];
  if (!n.isSeq() || n.size() != dof)
    r.fail("dh_error", "must list one [da_mm, dalpha_deg, dd_mm, dtheta_deg] per joint (" +
                           std::to_string(dof) + ")");
  for (size_t i = 0; i < dof; ++i) {
    std::vector<double> row;
    for (const auto& v : n[static_cast<int>(i)]) row.push_back(static_cast<double>(v));
    if (row.size() != 4) r.fail("dh_error[" + std::to_string(i) + "]", "needs 4 numbers");
    error[i] = {row[0], row[1], row[2], row[3]};
  }
  return error;
}

// The robot description a rig names (`model: NAME|FILE`), or, in older rig files, the inline
// `dh` table with `home_joints_deg` and `orientation_convention` beside it.
RobotModel readModel(const Reader& r) {
  if (r.has("model") && r.has("dh"))
    r.fail("dh", "give either model (a robot description) or an inline dh table, not both");
  if (r.has("model")) {
    const std::string name = r.text("model");
    try {
      const std::filesystem::path dir = std::filesystem::path(r.source()).parent_path();
      return loadRobotModel(name, std::filesystem::exists(dir) ? dir : std::filesystem::path());
    } catch (const std::exception& e) {
      r.fail("model", e.what());
    }
  }
  // Inline form: the robot description's fields inside the rig's robot section.
  RobotModel m;
  m.name = "inline";
  m.description = "inline DH table of rig '" + r.source() + "'";
  m.source = r.source();
  const std::vector<DhJoint> joints = readDhJoints(r.map(), "dh");
  m.kinematics = DhRobot(joints);
  m.convention = "kuka-abc";
  m.home_joints = Eigen::VectorXd::Zero(m.kinematics.dof());
  return m;
}

SimRobot readRobot(const Reader& r) {
  const RobotModel model = readModel(r);
  const size_t dof = static_cast<size_t>(model.kinematics.dof());
  SimRobot s = simRobotFromModel(model, readDhError(r, dof));
  s.repeatability_mm = r.number("repeatability_mm", s.repeatability_mm);
  requireRange(r, "repeatability_mm", s.repeatability_mm, 0, 100);
  s.convention = r.text("orientation_convention", s.convention);
  try {
    parseRotationConvention(s.convention);
  } catch (const std::exception& e) {
    r.fail("orientation_convention", e.what());
  }
  if (r.has("settling")) {
    const Reader st = r.child("settling");
    s.settling.amplitude_deg = st.number("amplitude_deg");
    s.settling.time_constant_s = st.number("time_constant_s");
    s.settling.frequency_hz = st.number("frequency_hz");
    try {
      s.settling.check(r.join("settling"));
    } catch (const std::invalid_argument& e) {
      r.fail("settling", e.what());
    }
  }
  s.T_flange_tool = r.pose("T_flange_tool");
  s.T_tool_board = r.pose("T_tool_board");
  const Pose mount_error =
      r.has("board_mount_error") ? r.pose("board_mount_error") : Pose::Identity();
  s.T_flange_board = s.T_flange_tool * s.T_tool_board * mount_error;
  if (r.has("board_mount_tolerance")) {
    const Reader t = r.child("board_mount_tolerance");
    s.board_mount_tolerance_mm = t.number("xyz_mm");
    s.board_mount_tolerance_deg = t.number("abc_deg");
    requireRange(t, "xyz_mm", s.board_mount_tolerance_mm, 0, 100);
    requireRange(t, "abc_deg", s.board_mount_tolerance_deg, 0, 90);
  }
  if (r.has("home_joints_deg")) {
    const auto home = r.numbers("home_joints_deg", dof);
    s.home_joints =
        Eigen::Map<const Eigen::VectorXd>(home.data(), static_cast<Eigen::Index>(dof)) * kDeg;
  } else if (!r.has("model")) {
    r.fail("home_joints_deg", "missing (required with an inline dh table)");
  }
  if (!s.nominal.withinLimits(s.home_joints)) r.fail("home_joints_deg", "outside the joint limits");
  return s;
}

}  // namespace

Rig parseRig(const std::string& yaml, const std::string& source) {
  cv::FileStorage fs;
  try {
    fs.open(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(source + ": not a valid YAML rig file (" + e.err + ")");
  }
  if (!fs.isOpened() || fs.root().empty() || !fs.root().isMap())
    throw std::runtime_error(source + ": empty or not a YAML map");
  const Reader root(fs.root(), source, "");
  if (!root.has("format_version")) root.fail("format_version", "missing: not a Stria rig file");
  Rig rig;
  rig.format_version = root.integer("format_version");
  if (rig.format_version > kRigFormatVersion)
    root.fail("format_version", "written by a newer Stria (" + std::to_string(rig.format_version) +
                                    " > " + std::to_string(kRigFormatVersion) + ")");
  if (rig.format_version < 1) root.fail("format_version", "must be >= 1");
  rig.source = source;
  rig.name = root.text("name", "unnamed");
  rig.camera = readCamera(root.child("camera"));
  // `galvo: none`: a fixed line laser, placed in the laser section.
  const cv::FileNode galvo = fs.root()["galvo"];
  rig.has_galvo = !(galvo.isString() && static_cast<std::string>(galvo) == "none");
  if (rig.has_galvo) rig.galvo = readGalvo(root.child("galvo"));
  rig.laser = readLaser(root.child("laser"), rig.has_galvo);
  rig.board = readBoard(root.child("board"));
  rig.robot = readRobot(root.child("robot"));
  const cv::FileNode objects = fs.root()["objects"];
  if (!objects.empty()) {
    if (!objects.isSeq()) root.fail("objects", "must be a sequence");
    int i = 0;
    for (const auto& o : objects) {
      if (!o.isMap()) root.fail("objects[" + std::to_string(i) + "]", "must be a map");
      rig.objects.push_back(readObject(Reader(o, source, "objects[" + std::to_string(i) + "]")));
      ++i;
    }
  }
  return rig;
}

Rig loadRig(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open rig file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (ss.str().empty()) throw std::runtime_error(path.string() + ": rig file is empty");
  return parseRig(ss.str(), path.string());
}

namespace builtin_rigs {
const std::vector<std::pair<std::string, std::string>>& files();  // generated
}

const std::vector<std::string>& builtinRigNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, yaml] : builtin_rigs::files()) out.push_back(name);
    return out;
  }();
  return names;
}

namespace {
std::string builtinRigList() {
  std::string list;
  for (const auto& n : builtinRigNames()) list += (list.empty() ? "" : ", ") + n;
  return list;
}
}  // namespace

const std::string& builtinRigYaml(const std::string& name) {
  for (const auto& [n, yaml] : builtin_rigs::files())
    if (n == name) return yaml;
  throw std::invalid_argument("no built-in rig '" + name + "' (built-in: " + builtinRigList() +
                              ")");
}

Rig builtinRig(const std::string& name) {
  return parseRig(builtinRigYaml(name), "built-in " + name + " rig");
}

Rig builtinPaperRig() { return parseRig(builtinPaperRigYaml(), "built-in paper rig"); }

const std::string& builtinPaperRigYaml() { return builtinRigYaml("paper"); }

Rig loadRigByName(const std::string& name_or_file) {
  if (std::filesystem::exists(name_or_file)) return loadRig(name_or_file);
  const auto& names = builtinRigNames();
  if (std::find(names.begin(), names.end(), name_or_file) != names.end())
    return builtinRig(name_or_file);
  throw std::runtime_error(name_or_file + ": no such rig file, and not a built-in rig (" +
                           builtinRigList() + ")");
}

DhRobot applyDhError(const DhRobot& nominal, const std::vector<DhError>& error) {
  if (error.empty()) return nominal;
  if (error.size() != static_cast<size_t>(nominal.dof()))
    throw std::invalid_argument("DH error: " + std::to_string(error.size()) + " rows for " +
                                std::to_string(nominal.dof()) + " joints");
  std::vector<DhJoint> joints = nominal.joints();
  for (size_t i = 0; i < joints.size(); ++i) {
    joints[i].a_mm += error[i][0];
    joints[i].alpha_rad += error[i][1] * kDeg;
    joints[i].d_mm += error[i][2];
    joints[i].theta_offset_rad += error[i][3] * kDeg;
  }
  return DhRobot(joints, nominal.T_base_link0(), nominal.T_lastlink_flange());
}

SimRobot simRobotFromModel(const RobotModel& model, const std::vector<DhError>& dh_error) {
  SimRobot s;
  s.model_name = model.name;
  s.nominal = model.kinematics;
  s.dh_error = dh_error;
  s.truth = applyDhError(model.kinematics, dh_error);
  s.convention = model.convention;
  s.home_joints = model.home_joints;
  s.settling = model.settling;
  return s;
}

void useRobotModel(Rig& rig, const RobotModel& model) {
  SimRobot& r = rig.robot;
  const bool same_dof = r.dh_error.size() == static_cast<size_t>(model.kinematics.dof());
  SimRobot s = simRobotFromModel(model, same_dof ? r.dh_error : std::vector<DhError>{});
  s.repeatability_mm = r.repeatability_mm;
  s.T_flange_board = r.T_flange_board;
  s.T_tool_board = r.T_tool_board;
  s.T_flange_tool = r.T_flange_tool;
  r = s;
}

}  // namespace stria::sim
