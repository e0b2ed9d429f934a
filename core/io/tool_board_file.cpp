#include "core/io/tool_board_file.h"

#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/yaml_util.h"

namespace stria {

Pose paperToolBoard(const Eigen::Vector3d& t_mm) {
  Pose T = Pose::Identity();
  T.linear() << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  T.translation() = t_mm;
  return T;
}

Pose readToolBoard(const std::filesystem::path& path) {
  cv::FileStorage fs = openYamlForRead(path);
  const YamlMap top(fs.root(), path);
  if (top.has("form")) {
    const std::string form = top.getString("form");
    if (form != "paper") top.fail("form", "must be 'paper' (Eq. 10), got '" + form + "'");
    const auto t = top.getReals("t_mm", 3);
    return paperToolBoard({t[0], t[1], t[2]});
  }
  if (!top.has("T_tool_board"))
    throw std::runtime_error("'" + path.string() +
                             "': expected 'T_tool_board' (a transform) or 'form: paper' with "
                             "'t_mm' (the board on the tool, from the mount drawing)");
  return getPose(top, "T_tool_board");
}

void writeToolBoard(const std::filesystem::path& path, const Pose& T_tool_board) {
  writeYamlAtomic(path, [&](cv::FileStorage& fs) {
    fs.writeComment("Board on the tool (mount drawing): T_tool_board, row-major 4x4, mm.");
    fs << "format_version" << 1;
    writeRowMajorPose(fs, "T_tool_board", T_tool_board);
  });
}

}  // namespace stria
