#pragma once
// The taught-targets file (JSON), what Teach > Save / Load write and read:
//
//   {
//     "format_version": 1,
//     "targets": [
//       { "name": "target_1", "frame": "base", "source": "pick ... on scan",
//         "T_target": [16 numbers, row-major 4x4, mm] }
//     ]
//   }
//
// Writes are atomic (temp file + rename). Readers accept every format_version up to the current.
#include <filesystem>
#include <vector>

#include "app/gui/workbench.h"

namespace stria::gui {

inline constexpr int kTargetsFormatVersion = 1;

// Throws std::runtime_error naming the file when it cannot be written, std::invalid_argument
// naming the target when its frame is neither base nor cam.
void writeTargetsFile(const std::filesystem::path& path, const std::vector<TaughtTarget>& targets);

// Throws std::runtime_error naming the file and the key ("targets[2].T_target") when the file is
// missing, not JSON, written by a newer Stria, or a key is missing / of the wrong type / not a
// rigid transform.
std::vector<TaughtTarget> readTargetsFile(const std::filesystem::path& path);

}  // namespace stria::gui
