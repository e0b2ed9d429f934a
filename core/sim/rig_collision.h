#pragma once
// The virtual cell's collisions: the true board on the flange against the rig's objects (the
// table, the prism), so a plan that would push the board through the table is refused by the
// virtual robot as a real cell's arm would stop on contact; and the keep-out volumes a user of
// this cell would declare (each object's bounding box).
#include <optional>
#include <string>

#include "core/geometry/transform.h"
#include "core/robot/keep_out.h"
#include "core/sim/rig.h"

namespace stria::sim {

// The first object the board (its printed area and white margin) or the flange origin would be
// inside with the flange at `T_base_flange` (true kinematics): "the board would be 12.3 mm into
// 'table' at (700.0, 10.0, -12.3) mm"; nothing when clear.
std::optional<std::string> rigCollision(const Rig& rig, const Pose& T_base_flange);

// Each object's axis-aligned bounding box in base (the table as a slab 100 mm deep under its
// top), declared, with the default clearance.
KeepOut rigKeepOut(const Rig& rig);

}  // namespace stria::sim
