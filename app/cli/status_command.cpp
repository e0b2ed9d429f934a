#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/status.h"

namespace stria::cli {

namespace {

nlohmann::json stepJson(const ops::StepStatus& s) {
  nlohmann::json j;
  j["name"] = s.name;
  j["state"] = std::string(ops::stepStateName(s.state));
  j["computed_at"] = s.computed_at;
  j["inputs"] = s.inputs;
  if (!s.reason.empty()) j["reason"] = s.reason;
  if (!s.note.empty()) j["note"] = s.note;
  j["ready"] = s.ready;
  if (!s.figure_name.empty()) j["figure"] = {{"name", s.figure_name}, {"value", s.figure}};
  if (!s.detail.empty()) j["detail"] = s.detail;
  nlohmann::json sections = nlohmann::json::array();
  for (const auto& sec : s.sections) {
    nlohmann::json js;
    js["name"] = sec.name;
    js["state"] = std::string(ops::stepStateName(sec.state));
    js["hash"] = sec.hash;
    js["computed_at"] = sec.computed_at;
    if (!sec.reason.empty()) js["reason"] = sec.reason;
    nlohmann::json inputs = nlohmann::json::array();
    for (const auto& in : sec.recorded_inputs)
      inputs.push_back({{"section", in.section}, {"hash", in.hash}});
    js["recorded_inputs"] = inputs;
    sections.push_back(js);
  }
  j["sections"] = sections;
  return j;
}

}  // namespace

int runStatus(Args& args) {
  const std::filesystem::path calib = args.required("--calib");
  const std::filesystem::path session = args.value("--session").value_or("");
  const bool json = args.flag("--json");
  args.finish();
  if (!session.empty() && !std::filesystem::is_directory(session))
    throw UsageError("status: session folder '" + session.string() + "' does not exist");
  const ops::ChainStatus chain = ops::chainStatusFromFiles(calib, session);
  if (json) {
    nlohmann::json j;
    j["calib"] = calib.string();
    j["session"] = session.string();
    j["steps"] = nlohmann::json::array();
    for (const auto& s : chain.steps) j["steps"].push_back(stepJson(s));
    j["next"] = chain.next;
    printJson(j);
    return 0;
  }
  std::printf("calibration %s%s\n", calib.c_str(),
              std::filesystem::exists(calib) ? "" : " (does not exist yet)");
  if (!session.empty()) std::printf("session     %s\n", session.c_str());
  for (const auto& s : chain.steps) {
    std::string figure;
    if (!s.figure_name.empty()) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "  %s %.4g", s.figure_name.c_str(), s.figure);
      figure = buf;
    }
    std::printf("%s %-13s %-9s %-20s%s%s\n", s.name == chain.next ? ">" : " ", s.name.c_str(),
                std::string(ops::stepStateName(s.state)).c_str(), s.computed_at.c_str(),
                s.detail.empty() ? "" : ("  " + s.detail).c_str(), figure.c_str());
    if (!s.inputs.empty()) {
      std::string in;
      for (const auto& i : s.inputs) in += (in.empty() ? "" : ", ") + i;
      std::printf("                needs %s%s\n", in.c_str(), s.ready ? "" : " (not ready)");
    }
    if (!s.reason.empty()) std::printf("                %s\n", s.reason.c_str());
    if (!s.note.empty()) std::printf("                %s\n", s.note.c_str());
  }
  std::printf(chain.next.empty() ? "the chain is complete\n" : "next: %s\n", chain.next.c_str());
  return 0;
}

}  // namespace stria::cli
