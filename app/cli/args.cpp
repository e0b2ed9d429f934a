#include "app/cli/args.h"

#include <glob.h>

#include <cstdlib>

namespace stria::cli {

Args::Args(std::string command, std::vector<std::string> words)
    : command_(std::move(command)), used_(words.size(), false) {
  // Split --name=value into two words so every lookup sees one form.
  for (auto& w : words) {
    const auto eq = w.find('=');
    if (w.rfind("--", 0) == 0 && eq != std::string::npos) {
      words_.push_back(w.substr(0, eq));
      words_.push_back(w.substr(eq + 1));
    } else {
      words_.push_back(w);
    }
  }
  used_.assign(words_.size(), false);
}

bool Args::helpRequested() const {
  for (const auto& w : words_)
    if (w == "--help" || w == "-h") return true;
  return false;
}

std::optional<size_t> Args::find(const std::string& name) const {
  std::optional<size_t> at;
  for (size_t i = 0; i < words_.size(); ++i)
    if (words_[i] == name) {
      if (at) throw UsageError(command_ + ": " + name + " given more than once");
      at = i;
    }
  return at;
}

bool Args::flag(const std::string& name) {
  const auto i = find(name);
  if (!i) return false;
  used_[*i] = true;
  return true;
}

std::optional<std::string> Args::value(const std::string& name) {
  const auto i = find(name);
  if (!i) return std::nullopt;
  used_[*i] = true;
  if (*i + 1 >= words_.size() || (words_[*i + 1].rfind("--", 0) == 0 && words_[*i + 1].size() > 2))
    throw UsageError(command_ + ": " + name + " needs a value");
  used_[*i + 1] = true;
  return words_[*i + 1];
}

std::string Args::required(const std::string& name) {
  auto v = value(name);
  if (!v) throw UsageError(command_ + ": " + name + " is required");
  return *v;
}

std::vector<std::string> Args::list(const std::string& name) {
  const auto i = find(name);
  if (!i) return {};
  used_[*i] = true;
  std::vector<std::string> out;
  for (size_t k = *i + 1; k < words_.size() && words_[k].rfind("--", 0) != 0; ++k) {
    used_[k] = true;
    out.push_back(words_[k]);
  }
  if (out.empty()) throw UsageError(command_ + ": " + name + " needs at least one value");
  return out;
}

double Args::number(const std::string& name, double fallback) {
  const auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  const double d = std::strtod(v->c_str(), &end);
  if (end == v->c_str() || *end != '\0')
    throw UsageError(command_ + ": " + name + " expects a number, got '" + *v + "'");
  return d;
}

long long Args::integer(const std::string& name, long long fallback) {
  const auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  const long long n = std::strtoll(v->c_str(), &end, 10);
  if (end == v->c_str() || *end != '\0')
    throw UsageError(command_ + ": " + name + " expects an integer, got '" + *v + "'");
  return n;
}

void Args::finish() const {
  for (size_t i = 0; i < words_.size(); ++i)
    if (!used_[i]) throw UsageError(command_ + ": unexpected argument '" + words_[i] + "'");
}

std::vector<std::string> expandGlobs(const std::vector<std::string>& words) {
  std::vector<std::string> out;
  for (const auto& w : words) {
    if (w.find_first_of("*?[") == std::string::npos) {
      out.push_back(w);
      continue;
    }
    glob_t g{};
    if (glob(w.c_str(), 0, nullptr, &g) == 0) {
      for (size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
    } else {
      out.push_back(w);  // no match: keep the word so the error names it
    }
    globfree(&g);
  }
  return out;
}

}  // namespace stria::cli
