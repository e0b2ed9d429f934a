#include "core/camera/board_pose.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace stria {

namespace {

BoardPose poseFromPoints(const CameraModel& camera, const std::vector<cv::Point3f>& object,
                         const std::vector<cv::Point2f>& image_points) {
  if (object.size() < 4)
    throw std::invalid_argument("board pose: " + std::to_string(object.size()) +
                                " points; at least 4 are needed");
  const cv::Mat K = camera.cameraMatrix(), D = camera.distCoeffs();
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object, image_points, K, D, rvec, tvec, false, cv::SOLVEPNP_ITERATIVE))
    throw std::runtime_error("board pose: PnP failed");
  cv::solvePnPRefineLM(
      object, image_points, K, D, rvec, tvec,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  Eigen::Vector3d te;
  cv::cv2eigen(R, Re);
  cv::cv2eigen(tvec, te);
  BoardPose out;
  out.T_cam_board.linear() = Re;
  out.T_cam_board.translation() = te;
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, K, D, projected);
  double sum2 = 0;
  for (size_t i = 0; i < object.size(); ++i) {
    const cv::Point2f d = image_points[i] - projected[i];
    sum2 += d.dot(d);
  }
  out.rms_px = std::sqrt(sum2 / object.size());
  return out;
}

}  // namespace

BoardPose estimateBoardPose(const CameraModel& camera, const BoardSpec& board,
                            const std::vector<cv::Point2f>& image_points) {
  const std::vector<cv::Point3f> object = board.objectPoints();
  if (image_points.size() != object.size())
    throw std::invalid_argument("board pose: " + std::to_string(image_points.size()) +
                                " image points for a board of " + std::to_string(object.size()));
  return poseFromPoints(camera, object, image_points);
}

BoardPose estimateBoardPose(const CameraModel& camera, const BoardSpec& board,
                            const Detection& detection) {
  return poseFromPoints(camera, detectedObjectPoints(board, detection), detection.points);
}

cv::Mat boardPatternMask(const CameraModel& camera, const BoardSpec& board, const Pose& T_cam_board,
                         double inset_px) {
  // Outline sampled densely so lens distortion bends it correctly.
  std::vector<Eigen::Vector3d> outline;
  const auto corners = board.patternCorners();
  Eigen::Vector2d c[4];
  for (int e = 0; e < 4; ++e) c[e] = {corners[e].x, corners[e].y};
  for (int e = 0; e < 4; ++e)
    for (int k = 0; k < 32; ++k) {
      const Eigen::Vector2d p = c[e] + (c[(e + 1) % 4] - c[e]) * (k / 32.0);
      outline.emplace_back(p.x(), p.y(), 0.0);
    }
  std::vector<cv::Point> polygon;
  for (const auto& p : outline) {
    const Eigen::Vector3d pc = T_cam_board * p;
    if (pc.z() <= 0) continue;
    const Eigen::Vector2d uv = camera.project(pc);
    polygon.emplace_back(cvRound(uv.x()), cvRound(uv.y()));
  }
  cv::Mat mask = cv::Mat::zeros(camera.height, camera.width, CV_8U);
  if (polygon.size() >= 3) cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, 255);
  if (inset_px > 0) {
    const int k = 2 * static_cast<int>(std::ceil(inset_px)) + 1;
    cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  }
  return mask;
}

}  // namespace stria

namespace stria {

cv::Mat brightPrintMask(const cv::Mat& image, const cv::Mat& region, double inset_px) {
  cv::Mat gray;
  if (image.depth() == CV_8U) {
    gray = image;
  } else {
    double hi = 0;
    cv::minMaxLoc(image, nullptr, &hi);
    image.convertTo(gray, CV_8U, hi > 0 ? 255.0 / hi : 1.0);
  }
  // Otsu over the region only: collect its pixels into one row.
  std::vector<uint8_t> values;
  for (int j = 0; j < gray.rows; ++j) {
    const uint8_t* g = gray.ptr<uint8_t>(j);
    const uint8_t* m = region.ptr<uint8_t>(j);
    for (int i = 0; i < gray.cols; ++i)
      if (m[i]) values.push_back(g[i]);
  }
  cv::Mat bright = cv::Mat::zeros(gray.size(), CV_8U);
  if (values.size() < 16) return bright;
  cv::Mat row(1, static_cast<int>(values.size()), CV_8U, values.data());
  cv::Mat ignored;
  const double t = cv::threshold(row, ignored, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  cv::threshold(gray, bright, t, 255, cv::THRESH_BINARY);
  bright &= region;
  if (inset_px > 0) {
    const int k = 2 * static_cast<int>(std::ceil(inset_px)) + 1;
    cv::erode(bright, bright, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
  }
  return bright;
}

}  // namespace stria
