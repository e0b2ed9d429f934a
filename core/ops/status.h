#pragma once
// The state of the calibration chain, what `stria status` prints and the workbench's chain panel
// shows:
//
//   camera -> laser_planes (galvo or a fixed laser) -> handeye_tool -> scan -> locate -> move
//
// Calibration steps come from the calibration file's sections and their provenance
// (core/io/provenance.h):
//   not_done  the section is absent
//   done      present, and every section it was computed from still has the recorded hash
//   stale     an input section changed (or went, or is itself stale) since it was computed:
//             "camera section changed since this was computed (hash X, now Y)"
//   unknown   present but written without provenance (older files): usable, not checkable
//   failed    the calibration file exists but cannot be read (the reason is the error)
// The other steps come from the session folder, when one is given (else not_done):
//   scan      done when clouds/ holds a cloud (.ply, .pcd, .xyz; the workbench's scans and
//             `stria scan --out` into it); stale when the newest cloud is older than the camera
//             or laser-plane section (or those are stale). A captured sweep without a cloud is
//             not_done with a note.
//   locate    done when the session holds a target: target*.yaml (`stria locate --out`) or
//             targets.json (the workbench's Teach > Save), at its top or in targets/; stale when
//             older than the newest cloud.
//   move      nothing records a move, so it is never done: not_done, `ready` once the hand-eye +
//             tool and a located target are done (or of unknown provenance).
// A step is `ready` when every step it depends on is done or unknown. `next` is the first step
// that is not done (not_done, stale or failed), "" when the chain is complete.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/calibration_file.h"

namespace stria::ops {

enum class StepState { NotDone, Done, Stale, Failed, Unknown };

// not_done, done, stale, failed, unknown
std::string_view stepStateName(StepState state);

struct SectionStatus {
  std::string name;  // camera, galvo, laser, handeye, tool
  StepState state = StepState::NotDone;
  std::string hash;         // current content hash ("" when absent)
  std::string computed_at;  // provenance (or solved_at when there is none)
  std::string reason;       // why stale / unknown / failed
  std::vector<ProvenanceInput> recorded_inputs;
};

struct StepStatus {
  std::string name;  // camera, laser_planes, handeye_tool, scan, locate, move
  StepState state = StepState::NotDone;
  std::string computed_at;          // ISO 8601 UTC, "" when not done
  std::vector<std::string> inputs;  // the steps it depends on
  std::string reason;               // stale / failed / unknown: why
  std::string note;                 // extra information ("sweep captured, no cloud yet")
  bool ready = false;               // every input step done (or unknown)
  // The key figure when present: camera rms_px, laser planes rms_mm, hand-eye rms_trans_mm;
  // "" for the session steps.
  std::string figure_name;
  double figure = 0;
  std::string detail;  // laser_planes: galvo | laser; scan, locate: the newest file's name
  std::vector<SectionStatus> sections;  // the calibration sections behind the step
};

struct ChainStatus {
  std::vector<StepStatus> steps;  // in chain order
  std::string next;               // the first step to do, "" when all are done

  const StepStatus* step(std::string_view name) const;
};

// The state of each section of `calib` (kCalibrationSections order, absent ones as not_done).
std::vector<SectionStatus> sectionStatuses(const RigCalibration& calib);

// What the workbench holds in memory without a file in the session (a cloud opened from
// elsewhere, a target located but not saved): the step counts as done at that time (ISO 8601
// UTC; "" when nothing is held).
struct HeldResults {
  std::string cloud_at, target_at;
};

// The chain for a calibration in memory (nullopt: none yet) and a session folder (may be empty).
ChainStatus chainStatus(const std::optional<RigCalibration>& calib,
                        const std::filesystem::path& session = {}, const HeldResults& held = {});

// The file adapter: reads `calib_file` (missing: nothing calibrated; unreadable: the
// calibration steps are failed with the error as reason).
ChainStatus chainStatusFromFiles(const std::filesystem::path& calib_file,
                                 const std::filesystem::path& session = {});

// The stale sections among `names` (camera, galvo, laser, handeye, tool) of `calib`.
std::vector<SectionStatus> staleSections(const RigCalibration& calib,
                                         const std::vector<std::string>& names);

// Throws std::runtime_error naming the first stale section of the ones `move` uses (camera,
// galvo, laser, handeye, tool) and its reason, unless `allow_stale`:
//   "move: the handeye section of 'c.yaml' is stale: camera section changed since ...
//    (recalibrate it, or pass --allow-stale to move anyway)"
void refuseStaleForMove(const RigCalibration& calib, const std::filesystem::path& calib_file,
                        bool allow_stale);

}  // namespace stria::ops
