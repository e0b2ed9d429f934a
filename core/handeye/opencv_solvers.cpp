#include "core/handeye/opencv_solvers.h"

#include <opencv2/calib3d.hpp>
#include <stdexcept>
#include <vector>

namespace stria::handeye {

namespace {

constexpr double kMetresPerMm = 1e-3;

cv::Mat toCv(const Eigen::Matrix3d& R) {
  cv::Mat m(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.at<double>(r, c) = R(r, c);
  return m;
}

cv::Mat toCv(const Eigen::Vector3d& t) { return (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z()); }

Pose fromCv(const cv::Mat& R, const cv::Mat& t) {
  cv::Mat R64, t64;
  R.convertTo(R64, CV_64F);
  t.convertTo(t64, CV_64F);
  Pose T = Pose::Identity();
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = R64.at<double>(r, c);
  T.linear() = orthonormalize(M);
  T.translation() =
      Eigen::Vector3d(t64.at<double>(0), t64.at<double>(1), t64.at<double>(2)) / kMetresPerMm;
  return T;
}

}  // namespace

std::string openCvMethodName(OpenCvMethod method) {
  return method == OpenCvMethod::Shah ? "opencv-shah" : "opencv-li";
}

Solution solveOpenCv(const Problem& p, OpenCvMethod method) {
  checkProblem(p);
  std::vector<cv::Mat> R_world2cam, t_world2cam, R_base2gripper, t_base2gripper;
  for (size_t i = 0; i < p.A.size(); ++i) {
    const Pose Ai = p.A[i].inverse(), Bi = p.B[i].inverse();
    R_world2cam.push_back(toCv(Eigen::Matrix3d(Ai.linear())));
    t_world2cam.push_back(toCv(Eigen::Vector3d(Ai.translation() * kMetresPerMm)));
    R_base2gripper.push_back(toCv(Eigen::Matrix3d(Bi.linear())));
    t_base2gripper.push_back(toCv(Eigen::Vector3d(Bi.translation() * kMetresPerMm)));
  }
  cv::Mat R_base2world, t_base2world, R_gripper2cam, t_gripper2cam;
  try {
    cv::calibrateRobotWorldHandEye(R_world2cam, t_world2cam, R_base2gripper, t_base2gripper,
                                   R_base2world, t_base2world, R_gripper2cam, t_gripper2cam,
                                   method == OpenCvMethod::Shah
                                       ? cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH
                                       : cv::CALIB_ROBOT_WORLD_HAND_EYE_LI);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("OpenCV hand-eye solver (" + openCvMethodName(method) +
                             ") failed: " + e.what());
  }
  Solution s;
  s.method = method == OpenCvMethod::Shah ? Method::Shah : Method::Li;
  s.X = fromCv(R_base2world, t_base2world).inverse();
  s.Y = fromCv(R_gripper2cam, t_gripper2cam).inverse();
  if (!s.X.matrix().allFinite() || !s.Y.matrix().allFinite())
    throw std::runtime_error("OpenCV hand-eye solver (" + openCvMethodName(method) +
                             ") returned a non-finite pose");
  return s;
}

}  // namespace stria::handeye
