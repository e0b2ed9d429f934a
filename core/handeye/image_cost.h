#pragma once
// Cost function of the image refinement (refine_images.h), exposed for the Jacobian tests: one
// board corner's reprojection error (pixels) in one view, with the board pose in the camera
// given by the canonical chain T_cam_board_i = X^-1 * B_i * Y and the camera model fixed.
#include "core/camera/camera_model.h"
#include "core/handeye/pair_costs.h"
#include "core/handeye/pose_math.h"

namespace stria::handeye {

// CameraModel::project as a template (pinhole + Brown k1 k2 p1 p2 k3), for autodiff.
template <typename T>
void projectBrown(const CameraModel& cam, const Vec3<T>& p, T* uv) {
  const T x = p[0] / p[2], y = p[1] / p[2];
  const T r2 = x * x + y * y;
  const Distortion& d = cam.dist;
  const T radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  const T xd = x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x);
  const T yd = y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y;
  uv[0] = cam.fx * xd + cam.cx;
  uv[1] = cam.fy * yd + cam.cy;
}

// Parameters: X delta, Y delta (pose_math.h, around X0 and Y0). Residual: projected - observed.
struct ReprojectionCost {
  const CameraModel* cam = nullptr;
  Pose X0, Y0, B;
  Eigen::Vector3d object_mm = Eigen::Vector3d::Zero();  // corner in the board frame
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();

  template <typename T>
  bool operator()(const T* x, const T* y, T* res) const {
    Mat3<T> Rx, Ry;
    Vec3<T> tx, ty;
    perturbedT(X0, x, &Rx, &tx);
    perturbedT(Y0, y, &Ry, &ty);
    // p_cam = Rx^T (B (Y p) - tx)
    const Vec3<T> p_base =
        B.linear().cast<T>() * (Ry * object_mm.cast<T>() + ty) + B.translation().cast<T>();
    const Vec3<T> p_cam = Rx.transpose() * (p_base - tx);
    if (!(p_cam[2] > 0.0)) return false;  // behind the camera
    T uv[2];
    projectBrown(*cam, p_cam, uv);
    res[0] = uv[0] - pixel.x();
    res[1] = uv[1] - pixel.y();
    return true;
  }
};

// The same with errors in the robot pose too (refine_images.h, robot noise): the true B_i is
// nuisancePose(B_model, b_model, b_i) (pair_costs.h) and the residual is whitened by the image
// sigma. Parameters: X delta, Y delta, b_i. Pair it with BPriorCost on b_i.
struct ReprojectionNoisyRobotCost {
  const CameraModel* cam = nullptr;
  Pose X0, Y0;
  Pose B_model;  // modelFrame(B^_i, b_model)
  NoiseOn b_model = NoiseOn::Pose;
  Eigen::Vector3d object_mm = Eigen::Vector3d::Zero();
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double w_px = 1;  // 1 / image sigma

  template <typename T>
  bool operator()(const T* x, const T* y, const T* b, T* res) const {
    Mat3<T> Rx, Ry, Rb;
    Vec3<T> tx, ty, tb;
    perturbedT(X0, x, &Rx, &tx);
    perturbedT(Y0, y, &Ry, &ty);
    nuisancePose(B_model, b_model, b, &Rb, &tb);
    const Vec3<T> p_base = Rb * (Ry * object_mm.cast<T>() + ty) + tb;
    const Vec3<T> p_cam = Rx.transpose() * (p_base - tx);
    if (!(p_cam[2] > 0.0)) return false;
    T uv[2];
    projectBrown(*cam, p_cam, uv);
    res[0] = w_px * (uv[0] - pixel.x());
    res[1] = w_px * (uv[1] - pixel.y());
    return true;
  }
};

}  // namespace stria::handeye
