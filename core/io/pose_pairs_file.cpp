#include "core/io/pose_pairs_file.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/session.h"
#include "core/io/yaml_util.h"

namespace stria {

namespace {

bool endsWithJson(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".json";
}

void fillPairs(cv::FileStorage& fs, const PosePairsFile& file) {
  fs << "format_version" << 1;
  writeYamlString(fs, "units", "mm");
  writeYamlString(fs, "setup", file.setup);
  fs.startWriteStruct("pairs", cv::FileNode::SEQ);
  for (const auto& p : file.pairs) {
    fs.startWriteStruct("", cv::FileNode::MAP);
    writeYamlString(fs, "name", p.name);
    writeRowMajorPose(fs, "T_base_flange", p.T_base_flange);
    writeRowMajorPose(fs, "T_cam_board", p.T_cam_board);
    fs.endWriteStruct();
  }
  fs.endWriteStruct();
}

}  // namespace

void writePosePairs(const std::filesystem::path& path, const PosePairsFile& file) {
  if (file.setup != "eye-to-hand" && file.setup != "eye-in-hand")
    throw std::invalid_argument("pose pairs: setup must be eye-to-hand or eye-in-hand, got '" +
                                file.setup + "'");
  if (!endsWithJson(path)) {
    writeYamlAtomic(path, [&](cv::FileStorage& fs) { fillPairs(fs, file); });
    return;
  }
  std::string text;
  try {
    cv::FileStorage fs(
        ".json", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
    fillPairs(fs, file);
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    throw std::runtime_error("'" + path.string() + "': JSON output failed: " + e.what());
  }
  writeFileAtomic(path, text);
}

PosePairsFile readPosePairs(const std::filesystem::path& path) {
  cv::FileStorage fs = openYamlForRead(path);
  const YamlMap top(fs.root(), path);
  PosePairsFile out;
  const std::string units = top.getString("units");
  if (units != "mm") top.fail("units", "must be mm, got '" + units + "'");
  out.setup = top.getString("setup", "eye-to-hand");
  if (out.setup != "eye-to-hand" && out.setup != "eye-in-hand")
    top.fail("setup", "must be eye-to-hand or eye-in-hand, got '" + out.setup + "'");
  const cv::FileNode pairs = top.raw("pairs");
  if (!pairs.isSeq()) top.fail("pairs", "must be a list of {T_base_flange, T_cam_board} maps");
  int k = 0;
  for (const auto& node : pairs) {
    const std::string where = "pairs[" + std::to_string(k) + "]";
    const YamlMap m(node, path, where);
    PosePairRecord r;
    r.name = m.getString("name", viewName("pair", k));
    r.T_base_flange = getRowMajorPose(m, "T_base_flange");
    r.T_cam_board = getRowMajorPose(m, "T_cam_board");
    out.pairs.push_back(std::move(r));
    ++k;
  }
  if (out.pairs.empty()) top.fail("pairs", "is empty");
  return out;
}

}  // namespace stria
