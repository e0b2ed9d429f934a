#include "core/scan/cloud_io.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "core/io/atomic_write.h"

namespace stria {
namespace fs = std::filesystem;

namespace {

static_assert(sizeof(float) == 4, "binary clouds need 32-bit floats");

bool littleEndianHost() {
  const uint16_t one = 1;
  uint8_t first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

void appendFloat(std::string& out, float v) {
  char b[4];
  std::memcpy(b, &v, 4);
  if (!littleEndianHost()) std::reverse(b, b + 4);
  out.append(b, 4);
}

float readFloat(const char* p) {
  char b[4];
  std::memcpy(b, p, 4);
  if (!littleEndianHost()) std::reverse(b, b + 4);
  float v;
  std::memcpy(&v, b, 4);
  return v;
}

std::string binaryBody(const OrganizedCloud& c) {
  std::string body;
  body.reserve(c.size() * 20);
  for (size_t i = 0; i < c.size(); ++i) {
    appendFloat(body, c.xyz[i].x());
    appendFloat(body, c.xyz[i].y());
    appendFloat(body, c.xyz[i].z());
    appendFloat(body, c.intensity[i]);
    appendFloat(body, c.quality[i]);
  }
  return body;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("'" + file.string() + "': cannot open cloud file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void checkCloud(const OrganizedCloud& c) {
  if (c.width < 0 || c.height < 0 || c.xyz.size() != static_cast<size_t>(c.width) * c.height ||
      c.intensity.size() != c.xyz.size() || c.quality.size() != c.xyz.size())
    throw std::invalid_argument("cloud: width x height does not match the point count");
}

// Reads header lines up to and including `end_marker`; returns the offset of the body.
size_t headerLines(const std::string& data, const std::string& end_marker, const fs::path& file,
                   std::vector<std::string>* lines) {
  size_t pos = 0;
  while (pos < data.size()) {
    const size_t nl = data.find('\n', pos);
    if (nl == std::string::npos) break;
    std::string line = data.substr(pos, nl - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines->push_back(line);
    pos = nl + 1;
    if (line.rfind(end_marker, 0) == 0) return pos;
    if (lines->size() > 200) break;
  }
  throw std::runtime_error("'" + file.string() + "': no '" + end_marker + "' header line");
}

// Fills `cloud` from the binary body of float records with the given field order.
void readBody(const std::string& data, size_t offset, size_t count,
              const std::vector<std::string>& fields, OrganizedCloud* cloud, const fs::path& file) {
  const size_t stride = fields.size() * 4;
  if (stride == 0 || offset > data.size() || count > (data.size() - offset) / stride)
    throw std::runtime_error("'" + file.string() + "': truncated: " + std::to_string(count) +
                             " points announced, data for " +
                             std::to_string((data.size() - offset) / stride));
  auto at = [&](const char* name) -> int {
    const auto it = std::find(fields.begin(), fields.end(), name);
    return it == fields.end() ? -1 : static_cast<int>(it - fields.begin());
  };
  const int ix = at("x"), iy = at("y"), iz = at("z"), ii = at("intensity"), iq = at("quality");
  if (ix < 0 || iy < 0 || iz < 0)
    throw std::runtime_error("'" + file.string() + "': cloud has no x y z fields");
  for (size_t k = 0; k < count; ++k) {
    const char* rec = data.data() + offset + k * stride;
    cloud->xyz[k] = {readFloat(rec + 4 * ix), readFloat(rec + 4 * iy), readFloat(rec + 4 * iz)};
    cloud->intensity[k] = ii >= 0 ? readFloat(rec + 4 * ii) : 0.f;
    cloud->quality[k] = iq >= 0 ? readFloat(rec + 4 * iq) : 0.f;
  }
}

}  // namespace

void writePly(const fs::path& file, const OrganizedCloud& c) {
  checkCloud(c);
  std::ostringstream h;
  h.imbue(std::locale::classic());
  h << "ply\nformat binary_little_endian 1.0\n"
    << "comment Stria organized point cloud\n"
    << "comment units mm\n"
    << "comment frame " << c.frame << "\n"
    << "comment organized width " << c.width << " height " << c.height << "\n"
    << "comment invalid points are NaN\n"
    << "element vertex " << c.size() << "\n"
    << "property float x\nproperty float y\nproperty float z\n"
    << "property float intensity\nproperty float quality\nend_header\n";
  writeFileAtomic(file, h.str() + binaryBody(c));
}

OrganizedCloud readPly(const fs::path& file) {
  const std::string data = readFile(file);
  if (data.rfind("ply", 0) != 0)
    throw std::runtime_error("'" + file.string() + "': not a PLY file");
  std::vector<std::string> lines;
  const size_t body = headerLines(data, "end_header", file, &lines);
  size_t count = 0;
  int width = -1, height = -1;
  std::string frame = "cam";
  std::vector<std::string> fields;
  bool in_vertex = false;
  for (const auto& line : lines) {
    std::istringstream ss(line);
    ss.imbue(std::locale::classic());
    std::string w;
    ss >> w;
    if (w == "format") {
      std::string f;
      ss >> f;
      if (f != "binary_little_endian")
        throw std::runtime_error("'" + file.string() + "': PLY format '" + f +
                                 "' is not supported (binary_little_endian only)");
    } else if (w == "element") {
      std::string name;
      ss >> name;
      in_vertex = name == "vertex";
      if (in_vertex) ss >> count;
    } else if (w == "property" && in_vertex) {
      std::string type, name;
      ss >> type >> name;
      if (type != "float" && type != "float32")
        throw std::runtime_error("'" + file.string() + "': property '" + name + "' is " + type +
                                 " (float expected)");
      fields.push_back(name);
    } else if (w == "comment") {
      std::string key;
      ss >> key;
      if (key == "organized") {
        std::string wk, hk;
        ss >> wk >> width >> hk >> height;
      } else if (key == "frame") {
        ss >> frame;
      }
    }
  }
  if (width < 0 || height < 0 || static_cast<size_t>(width) * height != count) {
    width = static_cast<int>(count);
    height = count > 0 ? 1 : 0;
  }
  OrganizedCloud cloud(width, height, frame);
  readBody(data, body, count, fields, &cloud, file);
  return cloud;
}

void writePcd(const fs::path& file, const OrganizedCloud& c) {
  checkCloud(c);
  std::ostringstream h;
  h.imbue(std::locale::classic());
  h << "# .PCD v0.7 - Point Cloud Data file format (Stria, units mm, frame " << c.frame << ")\n"
    << "VERSION 0.7\nFIELDS x y z intensity quality\nSIZE 4 4 4 4 4\nTYPE F F F F F\n"
    << "COUNT 1 1 1 1 1\nWIDTH " << c.width << "\nHEIGHT " << c.height << "\n"
    << "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << c.size() << "\nDATA binary\n";
  writeFileAtomic(file, h.str() + binaryBody(c));
}

OrganizedCloud readPcd(const fs::path& file) {
  const std::string data = readFile(file);
  std::vector<std::string> lines;
  const size_t body = headerLines(data, "DATA", file, &lines);
  int width = -1, height = -1;
  size_t points = 0;
  std::vector<std::string> fields;
  std::string frame = "cam";
  for (const auto& line : lines) {
    std::istringstream ss(line);
    ss.imbue(std::locale::classic());
    std::string key;
    ss >> key;
    if (key == "FIELDS") {
      for (std::string f; ss >> f;) fields.push_back(f);
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      const std::string expect = key == "SIZE" ? "4" : key == "TYPE" ? "F" : "1";
      for (std::string v; ss >> v;)
        if (v != expect)
          throw std::runtime_error("'" + file.string() + "': PCD " + key + " " + v +
                                   " is not supported (float fields only)");
    } else if (key == "WIDTH") {
      ss >> width;
    } else if (key == "HEIGHT") {
      ss >> height;
    } else if (key == "POINTS") {
      ss >> points;
    } else if (key == "DATA") {
      std::string kind;
      ss >> kind;
      if (kind != "binary")
        throw std::runtime_error("'" + file.string() + "': PCD DATA " + kind +
                                 " is not supported (binary only)");
    } else if (key == "#") {
      const auto at = line.find("frame ");
      if (at != std::string::npos) {
        frame = line.substr(at + 6);
        frame = frame.substr(0, frame.find_first_of(") "));
      }
    }
  }
  if (width < 0 || height < 0 || static_cast<size_t>(width) * height != points)
    throw std::runtime_error("'" + file.string() + "': WIDTH x HEIGHT does not match POINTS");
  OrganizedCloud cloud(width, height, frame);
  readBody(data, body, points, fields, &cloud, file);
  return cloud;
}

void writeXyz(const fs::path& file, const OrganizedCloud& c) {
  checkCloud(c);
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::setprecision(9);
  for (size_t i = 0; i < c.size(); ++i)
    if (c.valid(i))
      out << c.xyz[i].x() << ' ' << c.xyz[i].y() << ' ' << c.xyz[i].z() << ' ' << c.intensity[i]
          << '\n';
  writeFileAtomic(file, out.str());
}

namespace {
std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}
}  // namespace

void writeCloud(const fs::path& file, const OrganizedCloud& cloud) {
  const std::string ext = lowerExtension(file);
  if (ext == ".ply") return writePly(file, cloud);
  if (ext == ".pcd") return writePcd(file, cloud);
  if (ext == ".xyz") return writeXyz(file, cloud);
  throw std::invalid_argument("'" + file.string() +
                              "': unknown cloud format (use .ply, .pcd or .xyz)");
}

OrganizedCloud readCloud(const fs::path& file) {
  const std::string ext = lowerExtension(file);
  if (ext == ".ply") return readPly(file);
  if (ext == ".pcd") return readPcd(file);
  throw std::invalid_argument("'" + file.string() + "': unknown cloud format (read .ply or .pcd)");
}

}  // namespace stria
