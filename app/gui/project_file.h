#pragma once
// The project file (*.stria, JSON): which rig, session folder, calibration file, cloud and
// taught-targets file a piece of work uses, so it can be reopened as it was. Paths are stored
// relative to the project file when they lie beside or below it.
//
//   {"format": "stria-project", "format_version": 1, "rig": "built-in:paper" | "path.yaml",
//    "session": "...", "calibration": "...", "cloud": "...", "targets": "..."}
#include <QString>

namespace stria::gui {

struct Project {
  QString rig = "built-in:paper";
  QString session, calibration, cloud, targets;  // absolute paths; empty when unset
};

// Atomic write. Throws std::runtime_error naming the file.
void writeProject(const QString& file, const Project& project);
// Throws std::runtime_error naming the file and the key on a missing file, bad JSON, another
// format or a newer version.
Project readProject(const QString& file);

}  // namespace stria::gui
