#pragma once
// Test-only: ChArUco views on the virtual rig (renders with known board poses) and their
// projected truth. Header-only so camera_tests and ops_tests can both use it.
#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/board.h"
#include "core/camera/detect.h"
#include "core/sim/rig.h"

namespace stria::test {

// The board moved in the camera's x-y plane (same depth and attitude) so that the board's
// centre images at (u, v): a view where the board leaves the image when (u, v) is near a border.
inline Pose shiftBoardCentreTo(const sim::Rig& rig, const Pose& T_cam_board, double u, double v) {
  const auto& pts = rig.board.spec.objectPoints();
  Eigen::Vector3d centre(0, 0, 0);
  for (const auto& p : pts) centre += Eigen::Vector3d(p.x, p.y, 0);
  centre /= static_cast<double>(pts.size());
  const Eigen::Vector3d c = T_cam_board * centre;
  const CameraModel& cam = rig.camera.model;
  // Undistorted target direction at the centre's depth.
  const Eigen::Vector2d n = cam.undistortToNormalized({u, v});
  Pose out = T_cam_board;
  out.translation() += Eigen::Vector3d(n.x() * c.z() - c.x(), n.y() * c.z() - c.y(), 0);
  return out;
}

struct TruthErrors {
  double rms_px = 0, max_px = 0;
  size_t points = 0;
};

// Detected points against the true camera's projection of their board points.
inline TruthErrors errorsAgainstTruth(const sim::Rig& rig, const Pose& T_cam_board,
                                      const Detection& d) {
  TruthErrors e;
  const auto object = detectedObjectPoints(rig.board.spec, d);
  double sum = 0;
  for (size_t k = 0; k < object.size(); ++k) {
    const Eigen::Vector2d uv =
        rig.camera.model.project(T_cam_board * Eigen::Vector3d(object[k].x, object[k].y, 0));
    const double err = std::hypot(d.points[k].x - uv.x(), d.points[k].y - uv.y());
    sum += err * err;
    e.max_px = std::max(e.max_px, err);
  }
  e.points = object.size();
  e.rms_px = object.empty() ? 0 : std::sqrt(sum / static_cast<double>(object.size()));
  return e;
}

// How many of the board's points the true camera sees inside the image (with `margin_px`).
inline size_t pointsInImage(const sim::Rig& rig, const Pose& T_cam_board, double margin_px) {
  size_t n = 0;
  for (const auto& p : rig.board.spec.objectPoints()) {
    const Eigen::Vector2d uv = rig.camera.model.project(T_cam_board * Eigen::Vector3d(p.x, p.y, 0));
    if (uv.x() >= margin_px && uv.y() >= margin_px &&
        uv.x() <= rig.camera.model.width - 1 - margin_px &&
        uv.y() <= rig.camera.model.height - 1 - margin_px)
      ++n;
  }
  return n;
}

}  // namespace stria::test
