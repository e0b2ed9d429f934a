#include "core/io/camera_export.h"

#include "core/io/atomic_write.h"
#include "core/io/yaml_util.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace stria {
namespace {

// K must be [fx 0 cx; 0 fy cy; 0 0 1]: Stria's model has no skew.
void checkPinholeMatrix(const YamlMap& map, const char* key, const double* k) {
  if (k[1] != 0)
    map.fail(key, "has a non-zero skew (" + formatReal(k[1]) + "); the camera model has no skew");
  if (k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1)
    map.fail(key, "must have the form [fx 0 cx; 0 fy cy; 0 0 1]");
}

CameraModel fromMatrices(const YamlMap& map, const char* dist_key, const cv::Mat& K,
                         const cv::Mat& D, int width, int height) {
  CameraModel m;
  try {
    m = CameraModel::fromOpenCV(K, D, cv::Size(width, height));
  } catch (const std::invalid_argument& e) {
    map.fail(dist_key, e.what());
  }
  try {
    m.check();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("'" + map.file().string() + "': " + e.what());
  }
  return m;
}

void checkModelForWrite(const std::filesystem::path& path, const CameraModel& model) {
  try {
    model.check();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("cannot write '" + path.string() + "': " + e.what());
  }
}

// ---- ROS text writer ---------------------------------------------------------------------------

bool isPlainYamlWord(const std::string& s) {
  if (s.empty()) return false;
  const unsigned char first = static_cast<unsigned char>(s[0]);
  if (!(std::isalpha(first) || first == '_' || first == '/')) return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_' || c == '/' || c == '.' || c == '-')) return false;
  return true;
}

std::string yamlQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void writeRosMatrix(std::ostringstream& out, const char* key, int rows, int cols,
                    const std::vector<double>& data) {
  out << key << ":\n  rows: " << rows << "\n  cols: " << cols << "\n  data: [";
  for (std::size_t i = 0; i < data.size(); ++i) out << (i ? ", " : "") << formatReal(data[i]);
  out << "]\n";
}

}  // namespace

void writeOpenCvCameraYaml(const std::filesystem::path& path, const CameraModel& model,
                           double avg_reprojection_error) {
  checkModelForWrite(path, model);
  if (!std::isfinite(avg_reprojection_error) || avg_reprojection_error < 0)
    throw std::invalid_argument("cannot write '" + path.string() +
                                "': avg_reprojection_error must be finite and >= 0");
  writeYamlAtomic(path, [&](cv::FileStorage& fs) {
    fs << "image_width" << model.width << "image_height" << model.height;
    fs << "camera_matrix" << model.cameraMatrix();
    fs << "distortion_coefficients" << model.distCoeffs();
    fs << "avg_reprojection_error" << avg_reprojection_error;
  });
}

CameraModel readOpenCvCameraYaml(const std::filesystem::path& path,
                                 double* avg_reprojection_error) {
  cv::FileStorage fs = openYamlForRead(path);
  const YamlMap top(fs.root(), path);
  const cv::Mat K = top.getMatrix("camera_matrix", 3, 3);
  checkPinholeMatrix(top, "camera_matrix", K.ptr<double>());
  const cv::Mat D = top.getMatrix("distortion_coefficients", -1, -1);
  if (D.rows != 1 && D.cols != 1)
    top.fail("distortion_coefficients", "must be a 1xN or Nx1 matrix");
  const int width = top.getInt("image_width");
  const int height = top.getInt("image_height");
  const CameraModel m = fromMatrices(top, "distortion_coefficients", K, D, width, height);
  const double avg = top.has("avg_reprojection_error") ? top.getReal("avg_reprojection_error")
                                                       : std::numeric_limits<double>::quiet_NaN();
  if (avg_reprojection_error) *avg_reprojection_error = avg;
  return m;
}

void writeRosCameraInfo(const std::filesystem::path& path, const CameraModel& m,
                        const std::string& camera_name) {
  checkModelForWrite(path, m);
  for (unsigned char c : camera_name)
    if (c < 0x20 || c == 0x7f)
      throw std::invalid_argument("cannot write '" + path.string() +
                                  "': camera_name contains a control character");
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << "image_width: " << m.width << "\n";
  out << "image_height: " << m.height << "\n";
  out << "camera_name: " << (isPlainYamlWord(camera_name) ? camera_name : yamlQuoted(camera_name))
      << "\n";
  writeRosMatrix(out, "camera_matrix", 3, 3, {m.fx, 0, m.cx, 0, m.fy, m.cy, 0, 0, 1});
  out << "distortion_model: plumb_bob\n";
  writeRosMatrix(out, "distortion_coefficients", 1, 5,
                 {m.dist.k1, m.dist.k2, m.dist.p1, m.dist.p2, m.dist.k3});
  writeRosMatrix(out, "rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  writeRosMatrix(out, "projection_matrix", 3, 4, {m.fx, 0, m.cx, 0, 0, m.fy, m.cy, 0, 0, 0, 1, 0});
  writeFileAtomic(path, out.str());
}

CameraModel readRosCameraInfo(const std::filesystem::path& path, std::string* camera_name) {
  cv::FileStorage fs = openYamlForRead(path);
  const YamlMap top(fs.root(), path);
  const int width = top.getInt("image_width");
  const int height = top.getInt("image_height");
  const std::string model_name = top.getString("distortion_model");
  if (model_name != "plumb_bob")
    top.fail("distortion_model",
             "is \"" + model_name + "\": only plumb_bob (k1 k2 p1 p2 k3) is supported");

  const YamlMap k_map = top.getMap("camera_matrix");
  if (k_map.getInt("rows") != 3 || k_map.getInt("cols") != 3)
    k_map.fail("rows", "and cols must be 3 for camera_matrix");
  const std::vector<double> k = k_map.getReals("data", 9);
  checkPinholeMatrix(top, "camera_matrix", k.data());

  const YamlMap d_map = top.getMap("distortion_coefficients");
  const int rows = d_map.getInt("rows");
  const int cols = d_map.getInt("cols");
  std::vector<double> d = d_map.getReals("data");
  if (rows < 0 || cols < 0 || static_cast<std::size_t>(rows) * cols != d.size())
    d_map.fail("data", "has " + std::to_string(d.size()) + " numbers but rows x cols is " +
                           std::to_string(rows) + "x" + std::to_string(cols));
  const cv::Mat K = cv::Mat(3, 3, CV_64F, const_cast<double*>(k.data())).clone();
  const cv::Mat D = d.empty() ? cv::Mat() : cv::Mat(d, true);
  const CameraModel m = fromMatrices(top, "distortion_coefficients", K, D, width, height);
  if (camera_name) {
    const cv::FileNode n = top.raw("camera_name");
    *camera_name = n.isString() ? static_cast<std::string>(n)
                   : n.isNone() ? std::string()
                                : describeYamlNode(n);
  }
  return m;
}

}  // namespace stria
