#pragma once
// Cost functions of the pose-pair refinement (refine_pairs.h), exposed for the Jacobian tests.
// Errors in both variables: the true B_i is a nuisance parameter, B_i = nuisance(B^_i, b_i) with
// b_i = (w, v) a 6-vector, and the true A_i follows as X^-1 * B_i * Y.
// Noise model of a measured pose T^ against the true T (NoiseOn::Pose):
//   R^ = Exp(w) * R,  t^ = t + v  with w, v independent, isotropic, per-axis sigmas;
// NoiseOn::Inverse: the same on T^-1 (translation noise on the inverse's translation).
#include "core/handeye/pose_math.h"

namespace stria::handeye {

enum class NoiseOn { Pose, Inverse };

// The measurement expressed in the frame its noise model acts on (T^ or T^-1).
inline Pose modelFrame(const Pose& T, NoiseOn model) {
  return model == NoiseOn::Pose ? T : Pose(T.inverse());
}

// The true B from M = modelFrame(B^) and the nuisance b = (w, v): M_true = (Exp(-w) R_M, t_M - v),
// B = M_true (NoiseOn::Pose) or M_true^-1 (NoiseOn::Inverse). B's measurement residual is b.
template <typename T>
void nuisancePose(const Pose& M, NoiseOn model, const T* b, Mat3<T>* R, Vec3<T>* t) {
  const T minus_w[3] = {-b[0], -b[1], -b[2]};
  const Mat3<T> Rm = expRotationT(minus_w) * M.linear().cast<T>();
  const Vec3<T> tm = M.translation().cast<T>() - Vec3<T>(b[3], b[4], b[5]);
  if (model == NoiseOn::Pose) {
    *R = Rm;
    *t = tm;
  } else {
    *R = Rm.transpose();
    *t = -(Rm.transpose() * tm);
  }
}

// Residual of the measured A_i against X^-1 * B_i * Y in A's noise model, whitened:
// (log(R^ R^T) / sigma_rot, (t^ - t) / sigma_trans) on A (NoiseOn::Pose) or on A^-1.
// Parameters: X delta, Y delta (pose_math.h, around X0 and Y0), b (nuisance of B_i).
struct ACost {
  Pose X0, Y0;
  Pose A_model;  // modelFrame(A^_i, a_model)
  Pose B_model;  // modelFrame(B^_i, b_model)
  NoiseOn a_model = NoiseOn::Pose, b_model = NoiseOn::Pose;
  double w_rot = 1, w_trans = 1;  // 1 / sigma

  template <typename T>
  bool operator()(const T* x, const T* y, const T* b, T* res) const {
    Mat3<T> Rx, Ry, Rb;
    Vec3<T> tx, ty, tb;
    perturbedT(X0, x, &Rx, &tx);
    perturbedT(Y0, y, &Ry, &ty);
    nuisancePose(B_model, b_model, b, &Rb, &tb);
    Mat3<T> Ra = Rx.transpose() * Rb * Ry;
    Vec3<T> ta = Rx.transpose() * (Rb * ty + tb - tx);
    if (a_model == NoiseOn::Inverse) {
      ta = -(Ra.transpose() * ta);
      Ra.transposeInPlace();
    }
    const Vec3<T> w = logRotationT<T>(A_model.linear().cast<T>() * Ra.transpose());
    const Vec3<T> tm = A_model.translation().cast<T>();
    for (int k = 0; k < 3; ++k) {
      res[k] = w_rot * w[k];
      res[3 + k] = w_trans * (tm[k] - ta[k]);
    }
    return true;
  }
};

// The measurement residual of B_i: its nuisance b, whitened.
struct BPriorCost {
  double w_rot = 1, w_trans = 1;
  template <typename T>
  bool operator()(const T* b, T* res) const {
    for (int k = 0; k < 3; ++k) {
      res[k] = w_rot * b[k];
      res[3 + k] = w_trans * b[3 + k];
    }
    return true;
  }
};

}  // namespace stria::handeye
