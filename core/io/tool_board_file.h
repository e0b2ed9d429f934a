#pragma once
// The board-on-tool mount drawing: where the calibration board sits in the tool frame
// (T_tool_board, the paper's M_Obj^Tool, Eq. 10). Two forms:
//
//   format_version: 1
//   form: paper              # the paper's axis permutation R = [0 1 0; 0 0 1; 1 0 0]
//   t_mm: [t0, t1, t2]       # and the offsets T = (t0, t1, t2)
//
//   format_version: 1
//   T_tool_board: [16 numbers, row-major]      # any transform, or
//   T_tool_board: {xyz_mm: [x, y, z], abc_deg: [a, b, c]}   # KUKA A B C, degrees
#include <filesystem>

#include "core/geometry/transform.h"

namespace stria {

// The paper's rotation of Eq. 10 with translation t.
Pose paperToolBoard(const Eigen::Vector3d& t_mm);

// Throws std::runtime_error naming the file and key when neither form is present or a value is
// unusable.
Pose readToolBoard(const std::filesystem::path& path);
// Writes the general form (16 numbers), atomically.
void writeToolBoard(const std::filesystem::path& path, const Pose& T_tool_board);

}  // namespace stria
