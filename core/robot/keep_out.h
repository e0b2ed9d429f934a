#pragma once
// Keep-out volumes: what around the robot the flange and whatever it carries (a board, a camera)
// must never enter (the table, fixtures, the camera stand), as boxes in the base frame, mm.
//
// Reach and joint limits say nothing about the table: a view plan that tilts a board about its
// centre can push the board's lower edge through the table while the flange stays high. So every
// planned pose and the path to it are checked with the carried points against these boxes.
//
// `declared` records whether anybody said what is around the robot. A real cell's table is not
// known to Stria until the user declares it; the pose planners refuse to plan for a robot whose
// keep-out is not declared (an empty declared list is an explicit "nothing to avoid").
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/transform.h"
#include "core/robot/dh_robot.h"

namespace stria {

struct KeepOutBox {
  std::string name;
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  // How far `p` is inside the box grown by `clearance_mm` (> 0: inside), mm.
  double penetration(const Eigen::Vector3d& p, double clearance_mm) const;
  // "NAME:x0,y0,z0,x1,y1,z1" (mm, base); throws std::invalid_argument quoting the text.
  static KeepOutBox parse(const std::string& text);
  std::string toString() const;
};

struct KeepOut {
  bool declared = false;
  std::vector<KeepOutBox> boxes;
  double clearance_mm = 10;  // a point closer than this to a box counts as inside it
};

// The first keep-out entered by the flange origin or any carried point (flange frame) at
// `T_base_flange`: "the board would be 23.4 mm inside keep-out 'table' at (700.0, 10.0, -8.0) mm";
// nothing when clear.
std::optional<std::string> keepOutHit(const KeepOut& keep_out, const Pose& T_base_flange,
                                      const std::vector<Eigen::Vector3d>& carried_flange,
                                      const std::string& carried_name = "the carried part");

// The same along a joint move from q0 to q1 (the joints move along a line, as movej does),
// sampled at least every `step_deg` of the largest joint change. The message says how far along.
// A move that starts inside a keep-out may leave it (an arm jogged too close must be able to
// back out): the samples are checked from the first clear one on, and the end always.
std::optional<std::string> jointPathKeepOutHit(const KeepOut& keep_out, const DhRobot& robot,
                                               const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                               const std::vector<Eigen::Vector3d>& carried_flange,
                                               const std::string& carried_name = "the carried part",
                                               double step_deg = 1.0);

// The same along a straight flange move (position along a line, orientation by slerp, as movel
// does), sampled at least every `step_mm` and `step_deg`.
std::optional<std::string> linearPathKeepOutHit(
    const KeepOut& keep_out, const Pose& T0, const Pose& T1,
    const std::vector<Eigen::Vector3d>& carried_flange,
    const std::string& carried_name = "the carried part", double step_mm = 5.0,
    double step_deg = 1.0);

// Points spread over a flat rectangle [x0,x1] x [y0,y1] (z = 0) of a part in the part's frame,
// placed on the flange by T_flange_part: its corners, edge midpoints and an interior grid, so a
// fixture poking through the middle of a board is caught as well as a corner in the table.
std::vector<Eigen::Vector3d> rectanglePoints(const Pose& T_flange_part, double x0, double y0,
                                             double x1, double y1, int grid = 5);

// The planners' precondition: throws std::runtime_error (prefixed by `who`) telling the user how
// to declare the keep-out when `keep_out.declared` is false.
void requireKeepOutDeclared(const KeepOut& keep_out, const std::string& who);

}  // namespace stria
