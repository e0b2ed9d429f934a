#include "core/io/provenance.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace stria {

std::string Provenance::inputHash(std::string_view section) const {
  for (const auto& in : inputs)
    if (in.section == section) return in.hash;
  return {};
}

void Provenance::setInput(const std::string& section, const std::string& hash) {
  for (auto& in : inputs)
    if (in.section == section) {
      in.hash = hash;
      return;
    }
  inputs.push_back({section, hash});
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hashHex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string contentHash(std::string_view bytes) { return hashHex(fnv1a64(bytes)); }

std::string fileHash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("'" + file.string() + "': cannot be read to hash it");
  std::uint64_t h = fnv1a64({});
  std::string buf(1 << 16, '\0');
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a64(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())), h);
  }
  if (in.bad()) throw std::runtime_error("'" + file.string() + "': read error while hashing");
  return hashHex(h);
}

void writeProvenance(cv::FileStorage& fs, const Provenance& p) {
  if (!p.known()) return;
  fs.startWriteStruct("provenance", cv::FileNode::MAP);
  fs.startWriteStruct("inputs", cv::FileNode::SEQ);
  for (const auto& in : p.inputs) {
    fs.startWriteStruct("", cv::FileNode::MAP);
    writeYamlString(fs, "section", in.section);
    writeYamlString(fs, "hash", in.hash);
    fs.endWriteStruct();
  }
  fs.endWriteStruct();
  writeYamlString(fs, "session", p.session);
  fs.startWriteStruct("captures", cv::FileNode::SEQ);
  for (const auto& c : p.captures) {
    fs.startWriteStruct("", cv::FileNode::MAP);
    writeYamlString(fs, "file", c.file);
    writeYamlString(fs, "hash", c.hash);
    fs.endWriteStruct();
  }
  fs.endWriteStruct();
  writeYamlString(fs, "software_version", p.software_version);
  writeYamlString(fs, "method", p.method);
  writeYamlString(fs, "options", p.options);
  writeYamlString(fs, "computed_at", p.computed_at);
  fs.endWriteStruct();
}

namespace {

// A list of flow maps with two text keys, e.g. inputs: [{section, hash}].
template <typename Entry>
std::vector<Entry> readPairs(const YamlMap& prov, const char* list, const char* first,
                             std::string Entry::*a, std::string Entry::*b) {
  std::vector<Entry> out;
  const cv::FileNode n = prov.raw(list);
  if (n.isNone()) return out;
  if (!n.isSeq()) prov.fail(list, "must be a list, got " + describeYamlNode(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string at = std::string(list) + "[" + std::to_string(i) + "]";
    const cv::FileNode e = n[static_cast<int>(i)];
    if (!e.isMap()) prov.fail(at, "must be a map with " + std::string(first) + " and hash");
    const YamlMap m(e, prov.file(), prov.keyPath(at));
    Entry entry;
    entry.*a = m.getString(first);
    entry.*b = m.getString("hash");
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace

Provenance readProvenance(const YamlMap& section) {
  Provenance p;
  if (!section.has("provenance")) return p;
  const YamlMap m = section.getMap("provenance");
  p.inputs = readPairs<ProvenanceInput>(m, "inputs", "section", &ProvenanceInput::section,
                                        &ProvenanceInput::hash);
  p.captures = readPairs<ProvenanceCapture>(m, "captures", "file", &ProvenanceCapture::file,
                                            &ProvenanceCapture::hash);
  p.session = m.getString("session", "");
  p.software_version = m.getString("software_version", "");
  p.method = m.getString("method", "");
  p.options = m.getString("options", "");
  p.computed_at = m.getString("computed_at");
  if (p.computed_at.empty()) m.fail("computed_at", "must not be empty");
  return p;
}

}  // namespace stria
