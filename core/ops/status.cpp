#include "core/ops/status.h"

#include <sys/stat.h>

#include <algorithm>
#include <ctime>
#include <map>
#include <stdexcept>
#include <system_error>

namespace stria::ops {

namespace {

int severity(StepState s) {
  switch (s) {
    case StepState::Done:
      return 0;
    case StepState::Unknown:
      return 1;
    case StepState::NotDone:
      return 2;
    case StepState::Stale:
      return 3;
    case StepState::Failed:
      return 4;
  }
  return 0;
}

bool usable(StepState s) { return s == StepState::Done || s == StepState::Unknown; }

std::string solvedAt(const RigCalibration& c, std::string_view name) {
  if (name == "camera") return c.camera ? c.camera->solved_at : "";
  if (name == "galvo") return c.galvo ? c.galvo->solved_at : "";
  if (name == "laser") return c.laser ? c.laser->solved_at : "";
  if (name == "handeye") return c.handeye ? c.handeye->solved_at : "";
  if (name == "tool") return c.tool ? c.tool->solved_at : "";
  return {};
}

// The file's modification time as ISO 8601 UTC.
std::string mtimeIso(const std::filesystem::path& f) {
  struct stat st {};
  if (::stat(f.c_str(), &st) != 0) return {};
  std::tm tm{};
  gmtime_r(&st.st_mtime, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// The newest regular file among `dirs` whose name passes `accept`.
struct Newest {
  std::filesystem::path file;
  std::string at;
  int count = 0;
};

template <typename Accept>
Newest newestFile(const std::vector<std::filesystem::path>& dirs, Accept accept) {
  Newest n;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      if (!e.is_regular_file() || !accept(e.path())) continue;
      ++n.count;
      const std::string at = mtimeIso(e.path());
      if (n.file.empty() || at > n.at) {
        n.file = e.path();
        n.at = at;
      }
    }
  }
  return n;
}

StepStatus fromSections(std::string name, std::vector<std::string> inputs,
                        const std::vector<const SectionStatus*>& sections) {
  StepStatus s;
  s.name = std::move(name);
  s.inputs = std::move(inputs);
  s.state = StepState::Done;
  for (const SectionStatus* sec : sections) {
    s.sections.push_back(*sec);
    if (severity(sec->state) > severity(s.state)) {
      s.state = sec->state;
      s.reason = sec->reason.empty() ? "" : sec->name + ": " + sec->reason;
    }
    if (sec->computed_at > s.computed_at) s.computed_at = sec->computed_at;
  }
  if (sections.empty()) s.state = StepState::NotDone;
  if (s.state == StepState::NotDone) s.computed_at.clear();
  return s;
}

void finishChain(ChainStatus& chain) {
  std::map<std::string, StepState> state;
  for (auto& s : chain.steps) {
    s.ready = std::all_of(s.inputs.begin(), s.inputs.end(),
                          [&](const std::string& in) { return usable(state[in]); });
    state[s.name] = s.state;
  }
  chain.next.clear();
  for (const auto& s : chain.steps)
    if (!usable(s.state)) {
      chain.next = s.name;
      break;
    }
}

// The session steps: scan, locate, move.
void addSessionSteps(ChainStatus& chain, const std::filesystem::path& session,
                     const HeldResults& held) {
  const StepStatus* camera = chain.step("camera");
  const StepStatus* laser = chain.step("laser_planes");
  const std::string calibrated_at = std::max(camera->computed_at, laser->computed_at);

  StepStatus scan;
  scan.name = "scan";
  scan.inputs = {"camera", "laser_planes"};
  StepStatus locate;
  locate.name = "locate";
  locate.inputs = {"scan"};
  StepStatus move;
  move.name = "move";
  move.inputs = {"handeye_tool", "locate"};
  move.note = "a move is not recorded; run it when its inputs are done";
  // The newest cloud and target: files in the session, or what the workbench holds when newer.
  Newest cloud, target;
  bool has_sweep = false;
  if (!session.empty()) {
    cloud = newestFile({session / "clouds"}, [](const std::filesystem::path& p) {
      const auto ext = p.extension();
      return ext == ".ply" || ext == ".pcd" || ext == ".xyz";
    });
    target = newestFile({session, session / "targets"}, [](const std::filesystem::path& p) {
      const std::string name = p.filename().string();
      return (name.rfind("target", 0) == 0 && p.extension() == ".yaml") || name == "targets.json";
    });
    std::error_code ec;
    has_sweep = std::filesystem::is_directory(session / "scan", ec) &&
                !std::filesystem::is_empty(session / "scan", ec);
  }
  std::string cloud_name = cloud.count > 0 ? cloud.file.filename().string() : "";
  std::string target_name = target.count > 0 ? target.file.filename().string() : "";
  if (!held.cloud_at.empty() && (cloud.count == 0 || held.cloud_at > cloud.at)) {
    cloud.at = held.cloud_at;
    cloud.count = 1;
    cloud_name.clear();
    scan.note = "the cloud in the workbench";
  }
  if (!held.target_at.empty() && (target.count == 0 || held.target_at > target.at)) {
    target.at = held.target_at;
    target.count = 1;
    target_name.clear();
    locate.note = "the target located in the workbench (not saved)";
  }

  if (cloud.count > 0) {
    scan.state = StepState::Done;
    scan.computed_at = cloud.at;
    scan.detail = cloud_name;
    if (camera->state == StepState::Stale || laser->state == StepState::Stale) {
      scan.state = StepState::Stale;
      scan.reason = "the calibration it was triangulated with is stale";
    } else if (!calibrated_at.empty() && cloud.at < calibrated_at) {
      scan.state = StepState::Stale;
      scan.reason = "the newest cloud (" + (cloud_name.empty() ? "in the workbench" : cloud_name) +
                    ", " + cloud.at + ") is older than the camera / laser-plane calibration (" +
                    calibrated_at + ")";
    }
  } else {
    scan.note = session.empty() ? "no session folder given"
                : has_sweep     ? "a sweep is captured in scan/ but no cloud is in clouds/"
                                : "no cloud in the session's clouds/ folder";
  }
  if (target.count > 0) {
    locate.state = StepState::Done;
    locate.computed_at = target.at;
    locate.detail = target_name;
    if (scan.state == StepState::Stale) {
      locate.state = StepState::Stale;
      locate.reason = "the scan it was located in is stale";
    } else if (scan.state == StepState::Done && target.at < scan.computed_at) {
      locate.state = StepState::Stale;
      locate.reason = "the target (" + (target_name.empty() ? "in the workbench" : target_name) +
                      ", " + target.at + ") is older than the newest cloud (" + scan.computed_at +
                      ")";
    }
  } else {
    locate.note = session.empty() ? "no session folder given"
                                  : "no target*.yaml or targets.json in the session";
  }
  chain.steps.push_back(std::move(scan));
  chain.steps.push_back(std::move(locate));
  chain.steps.push_back(std::move(move));
}

}  // namespace

std::string_view stepStateName(StepState s) {
  switch (s) {
    case StepState::NotDone:
      return "not_done";
    case StepState::Done:
      return "done";
    case StepState::Stale:
      return "stale";
    case StepState::Failed:
      return "failed";
    case StepState::Unknown:
      return "unknown";
  }
  return "unknown";
}

const StepStatus* ChainStatus::step(std::string_view name) const {
  for (const auto& s : steps)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<SectionStatus> sectionStatuses(const RigCalibration& calib) {
  std::vector<SectionStatus> out;
  std::map<std::string, StepState> seen;
  for (const char* name : kCalibrationSections) {
    SectionStatus s;
    s.name = name;
    const Provenance* p = sectionProvenance(calib, name);
    if (!p) {
      out.push_back(s);
      seen[name] = s.state;
      continue;
    }
    s.hash = sectionHash(calib, name);
    s.recorded_inputs = p->inputs;
    s.computed_at = p->known() ? p->computed_at : solvedAt(calib, name);
    if (!p->known()) {
      s.state = StepState::Unknown;
      s.reason =
          "unknown provenance (written before Stria recorded what a section was computed "
          "from)";
    } else {
      s.state = StepState::Done;
      for (const auto& in : p->inputs) {
        const std::string now = sectionHash(calib, in.section);
        if (now.empty()) {
          s.state = StepState::Stale;
          s.reason = in.section + " section removed since this was computed (hash " + in.hash + ")";
        } else if (now != in.hash) {
          s.state = StepState::Stale;
          s.reason = in.section + " section changed since this was computed (hash " + in.hash +
                     ", now " + now + ")";
        } else if (seen.count(in.section) && seen[in.section] == StepState::Stale) {
          s.state = StepState::Stale;
          s.reason = in.section + " section it was computed from is stale";
        } else {
          continue;
        }
        break;
      }
    }
    seen[name] = s.state;
    out.push_back(s);
  }
  return out;
}

ChainStatus chainStatus(const std::optional<RigCalibration>& calib,
                        const std::filesystem::path& session, const HeldResults& held) {
  const std::vector<SectionStatus> sections =
      calib ? sectionStatuses(*calib) : sectionStatuses(RigCalibration{});
  auto sec = [&](std::string_view name) -> const SectionStatus* {
    for (const auto& s : sections)
      if (s.name == name) return &s;
    return nullptr;
  };
  auto present = [&](std::string_view name) { return sec(name)->state != StepState::NotDone; };
  ChainStatus chain;

  std::vector<const SectionStatus*> cam;
  if (present("camera")) cam.push_back(sec("camera"));
  StepStatus camera = fromSections("camera", {}, cam);
  if (calib && calib->camera) {
    camera.figure_name = "rms_px";
    camera.figure = calib->camera->rms_px;
  }
  chain.steps.push_back(std::move(camera));

  std::vector<const SectionStatus*> planes;
  if (present("galvo")) planes.push_back(sec("galvo"));
  if (present("laser")) planes.push_back(sec("laser"));
  StepStatus laser = fromSections("laser_planes", {"camera"}, planes);
  if (calib && calib->galvo) {
    laser.detail = "galvo";
    laser.figure_name = "rms_mm";
    laser.figure = calib->galvo->rms_mm;
  } else if (calib && calib->laser) {
    laser.detail = "laser";
    laser.figure_name = "rms_mm";
    laser.figure = calib->laser->rms_mm;
  }
  chain.steps.push_back(std::move(laser));

  std::vector<const SectionStatus*> he;
  if (present("handeye")) he.push_back(sec("handeye"));
  if (present("tool")) he.push_back(sec("tool"));
  StepStatus handeye = fromSections("handeye_tool", {"camera"}, he);
  if (present("handeye") && !present("tool") && severity(handeye.state) < 2) {
    handeye.state = StepState::NotDone;
    handeye.note = "hand-eye solved without a tool section (give the board mount drawing)";
  }
  if (calib && calib->handeye) {
    handeye.figure_name = "rms_trans_mm";
    handeye.figure = calib->handeye->rms_trans_mm;
  }
  chain.steps.push_back(std::move(handeye));

  addSessionSteps(chain, session, held);
  finishChain(chain);
  return chain;
}

ChainStatus chainStatusFromFiles(const std::filesystem::path& calib_file,
                                 const std::filesystem::path& session) {
  std::error_code ec;
  if (calib_file.empty() || !std::filesystem::exists(calib_file, ec))
    return chainStatus(std::nullopt, session);
  try {
    return chainStatus(readCalibration(calib_file), session);
  } catch (const std::exception& e) {
    ChainStatus chain = chainStatus(std::nullopt, session);
    for (auto& s : chain.steps)
      if (s.name == "camera" || s.name == "laser_planes" || s.name == "handeye_tool") {
        s.state = StepState::Failed;
        s.reason = e.what();
      }
    finishChain(chain);
    return chain;
  }
}

std::vector<SectionStatus> staleSections(const RigCalibration& calib,
                                         const std::vector<std::string>& names) {
  std::vector<SectionStatus> out;
  for (const auto& s : sectionStatuses(calib))
    if (s.state == StepState::Stale && std::find(names.begin(), names.end(), s.name) != names.end())
      out.push_back(s);
  return out;
}

void refuseStaleForMove(const RigCalibration& calib, const std::filesystem::path& calib_file,
                        bool allow_stale) {
  if (allow_stale) return;
  const auto stale = staleSections(calib, {"camera", "galvo", "laser", "handeye", "tool"});
  if (stale.empty()) return;
  const SectionStatus& s = stale.front();
  std::string others;
  for (std::size_t i = 1; i < stale.size(); ++i)
    others += (others.empty() ? "" : ", ") + stale[i].name;
  throw std::runtime_error("move: the " + s.name + " section of '" + calib_file.string() +
                           "' is stale: " + s.reason +
                           (others.empty() ? "" : " (also stale: " + others + ")") +
                           "; recalibrate it, or pass --allow-stale to move anyway");
}

}  // namespace stria::ops
