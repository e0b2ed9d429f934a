#include "core/io/target_file.h"

#include "core/io/atomic_write.h"
#include "core/io/yaml_util.h"

namespace stria {

namespace {
void writePoint(cv::FileStorage& fs, const char* key, const Eigen::Vector3d& p) {
  fs << key << std::vector<double>{p.x(), p.y(), p.z()};
}
}  // namespace

void writeTarget(const std::filesystem::path& path, const TargetRecord& t) {
  writeYamlAtomic(path, [&](cv::FileStorage& fs) {
    fs.writeComment("Stria target: frame z = outward surface normal; mm.");
    fs << "format_version" << 1;
    writeYamlString(fs, "kind", t.kind);
    writeRowMajorPose(fs, "T_cam_target", t.T_cam_target);
    writePoint(fs, "vertex_cam_mm", t.T_cam_target.translation());
    if (t.T_base_target) {
      writeRowMajorPose(fs, "T_base_target", *t.T_base_target);
      writePoint(fs, "vertex_base_mm", t.T_base_target->translation());
    }
  });
}

TargetRecord readTarget(const std::filesystem::path& path) {
  cv::FileStorage fs = openYamlForRead(path);
  const YamlMap m(fs.root(), path);
  if (!m.has("format_version"))
    throw std::runtime_error("'" + path.string() +
                             "': not a Stria target file (no 'format_version' key)");
  if (m.getInt("format_version") > 1)
    m.fail("format_version", "is newer than this Stria reads (1)");
  TargetRecord t;
  t.kind = m.getString("kind", "prism");
  t.T_cam_target = getRowMajorPose(m, "T_cam_target");
  if (m.has("T_base_target")) t.T_base_target = getRowMajorPose(m, "T_base_target");
  return t;
}

}  // namespace stria
