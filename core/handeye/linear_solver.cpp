#include "core/handeye/linear_solver.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

namespace stria::handeye {

namespace {

// Kronecker product of two 3x3 matrices.
Eigen::Matrix<double, 9, 9> kron(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  Eigen::Matrix<double, 9, 9> k;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) k.block<3, 3>(3 * r, 3 * c) = a(r, c) * b;
  return k;
}

}  // namespace

Solution solveLinear(const Problem& p) {
  checkProblem(p);
  const int n = static_cast<int>(p.A.size());
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();

  // Rotation: the stacked 9N x 18 system, its null vector by SVD.
  Eigen::MatrixXd M(9 * n, 18);
  for (int i = 0; i < n; ++i) {
    M.block<9, 9>(9 * i, 0) = kron(p.A[i].linear().transpose(), I);
    M.block<9, 9>(9 * i, 9) = -kron(I, p.B[i].linear());
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinV);
  const Eigen::Matrix<double, 18, 1> v = svd.matrixV().col(17);
  Eigen::Matrix3d Vx = Eigen::Map<const Eigen::Matrix3d>(v.data());  // vec is column-major
  Eigen::Matrix3d Vy = Eigen::Map<const Eigen::Matrix3d>(v.data() + 9);
  const double det = Vx.determinant();
  const double scale = (det < 0 ? -1.0 : 1.0) / std::cbrt(std::max(std::abs(det), 1e-300));
  Solution s;
  s.method = Method::Linear;
  s.X.linear() = orthonormalize(scale * Vx);
  s.Y.linear() = orthonormalize(scale * Vy);

  // Translation: [I  -R_B_i] [t_X; t_Y] = t_B_i - R_X t_A_i.
  Eigen::MatrixXd L(3 * n, 6);
  Eigen::VectorXd rhs(3 * n);
  for (int i = 0; i < n; ++i) {
    L.block<3, 3>(3 * i, 0) = I;
    L.block<3, 3>(3 * i, 3) = -p.B[i].linear();
    rhs.segment<3>(3 * i) = p.B[i].translation() - s.X.linear() * p.A[i].translation();
  }
  const Eigen::VectorXd t = L.colPivHouseholderQr().solve(rhs);
  s.X.translation() = t.head<3>();
  s.Y.translation() = t.tail<3>();
  return s;
}

}  // namespace stria::handeye
