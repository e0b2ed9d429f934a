#include "core/ops/camera_view_plan.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "core/robot/positioning.h"

namespace stria::ops {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The image of the board's centre point: through the board-to-image homography, so it is the
// projection of one physical point under perspective (the mean of the corners is not, and that
// bias is as large as the effect of the centre's depth on the rotation probes).
Eigen::Vector2d centreOf(const BoardSpec& b, const std::vector<cv::Point2f>& c) {
  std::vector<cv::Point2f> board_xy;
  cv::Point2f centre(0, 0);
  for (const auto& p : b.objectPoints()) {
    board_xy.emplace_back(p.x, p.y);
    centre += cv::Point2f(p.x, p.y) / static_cast<float>(b.pointCount());
  }
  const cv::Mat H = cv::findHomography(board_xy, c, 0);
  if (H.empty()) throw std::runtime_error("robot view plan: degenerate board detection");
  std::vector<cv::Point2f> out;
  cv::perspectiveTransform(std::vector<cv::Point2f>{centre}, out, H);
  return {out[0].x, out[0].y};
}

// sqrt(area) of the quad of the outer corners, px.
double sizeOf(const BoardSpec& b, const std::vector<cv::Point2f>& c) {
  const int cols = b.pointCols(), rows = b.pointRows();
  const cv::Point2f q[4] = {c[0], c[cols - 1], c[c.size() - 1], c[(rows - 1) * cols]};
  double area = 0;
  for (int i = 0; i < 4; ++i) area += q[i].x * q[(i + 1) % 4].y - q[(i + 1) % 4].x * q[i].y;
  return std::sqrt(std::abs(area) / 2);
}

void requireDetected(const BoardSpec& b, const std::vector<cv::Point2f>& c,
                     const std::string& what) {
  if (static_cast<int>(c.size()) != b.pointCount())
    throw std::runtime_error("robot view plan: the board was not detected " + what +
                             "; present the board fully in view and try again");
}

// The board's printed area in board coordinates (z = 0): the pattern plus the white the
// detector needs around it, as 8 points (corners and edge midpoints).
std::vector<cv::Point2f> boardOutline(const BoardSpec& b) {
  const double s = b.spacing_mm;
  double x1 = (b.pointCols() - 1) * s, y1 = (b.pointRows() - 1) * s, pad = 0.8 * s;
  if (b.type == BoardType::Chessboard || b.type == BoardType::Charuco) pad = 1.25 * s;
  if (b.type == BoardType::AsymmetricCircles) x1 = (2.0 * (b.cols - 1) + (b.rows > 1)) * s;
  const double x0 = -pad, y0 = -pad;
  x1 += pad;
  y1 += pad;
  const double xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
  std::vector<cv::Point2f> out;
  for (auto [x, y] :
       {std::pair{x0, y0}, {xm, y0}, {x1, y0}, {x1, ym}, {x1, y1}, {xm, y1}, {x0, y1}, {x0, ym}})
    out.emplace_back(static_cast<float>(x), static_cast<float>(y));
  return out;
}

double frac(double x) { return x - std::floor(x); }

}  // namespace

std::vector<Pose> probePoses(const Pose& start, const ProbeMoves& m) {
  std::vector<Pose> out;
  for (int k = 0; k < 3; ++k) {
    Pose T = start;
    T.translation() += m.step_mm * Eigen::Vector3d::Unit(k);
    out.push_back(T);
  }
  for (int k = 0; k < 3; ++k) {
    Pose T = start;
    T.linear() = Eigen::AngleAxisd(m.step_deg * kDeg, Eigen::Vector3d::Unit(k)) * start.linear();
    out.push_back(T);
  }
  return out;
}

Eigen::Vector2d BoardImageModel::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d camera = centre_base - distance_mm * view_dir;
  const Eigen::Vector3d w = p - camera;
  const double depth = w.dot(view_dir);
  const Eigen::Vector3d lateral = w - depth * view_dir;
  return centre_px + J * lateral * (distance_mm / depth);
}

BoardImageModel fitBoardImageModel(const BoardSpec& board, cv::Size image_size, const Pose& start,
                                   const std::vector<cv::Point2f>& start_corners,
                                   const ProbeMoves& moves,
                                   const std::vector<std::vector<cv::Point2f>>& probe_corners) {
  requireDetected(board, start_corners, "at the start pose");
  if (probe_corners.size() != 6)
    throw std::invalid_argument("robot view plan: expected 6 probe detections");
  for (size_t k = 0; k < 6; ++k)
    requireDetected(board, probe_corners[k], "after probe move " + std::to_string(k + 1));
  BoardImageModel m;
  m.image_size = image_size;
  m.T_base_flange_start = start;
  m.centre_px = centreOf(board, start_corners);
  m.size_px = sizeOf(board, start_corners);
  // Translations: the image Jacobian of the board centre, and the size change per mm.
  Eigen::Vector3d dsize;
  for (int k = 0; k < 3; ++k) {
    m.J.col(k) = (centreOf(board, probe_corners[k]) - m.centre_px) / moves.step_mm;
    dsize[k] = (sizeOf(board, probe_corners[k]) - m.size_px) / moves.step_mm;
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, 2, 3>> svd(m.J);
  if (svd.singularValues()[1] < 0.05)
    throw std::runtime_error(
        "robot view plan: the board hardly moved in the image when the robot moved; is the "
        "board on the robot?");
  // Along the view direction the centre stays put and the board shrinks.
  m.view_dir = Eigen::Vector3d(m.J.row(0).transpose().cross(m.J.row(1).transpose())).normalized();
  double dsize_along = m.view_dir.dot(dsize);
  if (dsize_along > 0) {
    m.view_dir = -m.view_dir;
    dsize_along = -dsize_along;
  }
  if (-dsize_along * moves.step_mm < 0.3)
    throw std::runtime_error(
        "robot view plan: the board's size did not change when the robot moved along the view; "
        "cannot tell the distance");
  m.distance_mm = m.size_px / -dsize_along;
  // Rotations about the flange origin: image shift = J (R - I) r, linear in r (the board centre
  // from the flange origin, base frame).
  Eigen::Matrix<double, 6, 3> A;
  Eigen::Matrix<double, 6, 1> b;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(moves.step_deg * kDeg, Eigen::Vector3d::Unit(k)).toRotationMatrix();
    A.middleRows<2>(2 * k) = m.J * (R - Eigen::Matrix3d::Identity());
    b.segment<2>(2 * k) = centreOf(board, probe_corners[3 + k]) - m.centre_px;
  }
  const Eigen::Vector3d r = A.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV).solve(b);
  m.centre_base = start.translation() + r;
  m.centre_flange = start.linear().transpose() * r;
  // The board's outline: back-projected from the start image at the board's distance, assuming
  // the board faces the camera roughly square-on at the start (as presented).
  std::vector<cv::Point2f> board_xy;
  for (const auto& p : board.objectPoints()) board_xy.emplace_back(p.x, p.y);
  const cv::Mat H = cv::findHomography(board_xy, start_corners, 0);
  if (H.empty()) throw std::runtime_error("robot view plan: degenerate board detection");
  std::vector<cv::Point2f> outline_px;
  cv::perspectiveTransform(boardOutline(board), outline_px, H);
  const Eigen::Matrix<double, 3, 2> L = m.J.transpose() * (m.J * m.J.transpose()).inverse();
  for (const auto& q : outline_px)
    m.outline_base.push_back(m.centre_base + L * (Eigen::Vector2d(q.x, q.y) - m.centre_px));
  return m;
}

bool predictBoardVisible(const BoardImageModel& m, const Pose& T_base_flange, double margin_px) {
  const Pose delta = T_base_flange * m.T_base_flange_start.inverse();
  const Eigen::Vector3d camera = m.centre_base - m.distance_mm * m.view_dir;
  const Eigen::Vector3d centre = delta * m.centre_base;
  const Eigen::Vector3d normal = delta.linear() * -m.view_dir;  // towards the camera at start
  if (normal.dot((camera - centre).normalized()) < std::cos(75 * kDeg)) return false;
  for (const Eigen::Vector3d& p : m.outline_base) {
    const Eigen::Vector3d q = delta * p;
    if ((q - camera).dot(m.view_dir) < 0.2 * m.distance_mm) return false;
    const Eigen::Vector2d uv = m.project(q);
    if (!(uv.x() >= margin_px && uv.y() >= margin_px &&
          uv.x() <= m.image_size.width - 1 - margin_px &&
          uv.y() <= m.image_size.height - 1 - margin_px))
      return false;
  }
  return true;
}

std::vector<Eigen::Vector3d> boardPointsOnFlange(const BoardImageModel& m) {
  std::vector<Eigen::Vector3d> out;
  if (m.outline_base.size() != 8) return out;
  const Pose to_flange = m.T_base_flange_start.inverse();
  // Outline points 0, 2, 4, 6 are the corners (boardOutline): a bilinear grid over that quad,
  // grown by 10 % of its size on every side, since the printed plate's white margin is not
  // known and the outline is an estimate (a test saw a 0.7 mm contact without it).
  const Eigen::Vector3d c00 = to_flange * m.outline_base[0], c10 = to_flange * m.outline_base[2];
  const Eigen::Vector3d c11 = to_flange * m.outline_base[4], c01 = to_flange * m.outline_base[6];
  constexpr int kGrid = 5;
  constexpr double kGrow = 0.10;
  const Eigen::Vector3d centre = to_flange * m.centre_base;
  const Eigen::Vector3d view = to_flange.linear() * m.view_dir;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double u = -kGrow + (1 + 2 * kGrow) * i / (kGrid - 1);
      const double v = -kGrow + (1 + 2 * kGrow) * j / (kGrid - 1);
      const Eigen::Vector3d p =
          (1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + u * v * c11 + (1 - u) * v * c01;
      // The outline assumes the board square-on to the camera at the start; an operator's start
      // may be tilted (a cell test's 10-20 deg put a planned view 1.6 mm into the table). Each
      // point also stands where a tilt of up to 17 deg either way would put it along the view.
      const double r = (p - centre).norm();
      out.push_back(p);
      out.push_back(p + 0.3 * r * view);
      out.push_back(p - 0.3 * r * view);
    }
  return out;
}

std::vector<PlannedView> planCameraViews(const BoardImageModel& m, const DhRobot& robot,
                                         const WorkspaceBox& workspace,
                                         const Eigen::VectorXd& start_joints,
                                         const ViewPlanOptions& o, ViewPlanRefusals* refusals) {
  requireKeepOutDeclared(workspace.keep_out, "robot view plan");
  ViewPlanRefusals local;
  ViewPlanRefusals& refused = refusals ? *refusals : local;
  const std::vector<Eigen::Vector3d> board_points = boardPointsOnFlange(m);
  std::vector<PlannedView> out;
  const Pose& T0 = m.T_base_flange_start;
  const Eigen::Vector3d r_flange = m.centre_flange;
  const Eigen::Vector3d camera = m.centre_base - m.distance_mm * m.view_dir;
  // Axes across the view: e1 along the image's u direction, e2 along v.
  const Eigen::Vector3d e1 =
      (m.J.row(0).transpose() - m.J.row(0).dot(m.view_dir) * m.view_dir).normalized();
  const Eigen::Vector3d e2 = m.view_dir.cross(e1);
  const Eigen::Matrix<double, 3, 2> L = m.J.transpose() * (m.J * m.J.transpose()).inverse();
  const double margin = o.image_margin * m.image_size.width;
  const double reach_px = 0.5 * std::hypot(m.image_size.width, m.image_size.height);
  const double phase = frac(static_cast<double>(o.seed) * 0.7548776662);
  for (int i = 0; static_cast<int>(out.size()) < o.views && i < 4 * o.views; ++i) {
    // Low-discrepancy sequences spread the axes, tilts, shifts and distances over the views.
    const double axis = 2 * M_PI * frac(phase + i * 0.381966);
    const double tilt0 =
        o.min_tilt_deg + (o.max_tilt_deg - o.min_tilt_deg) * frac(0.5 + i * 0.618034);
    const double twist0 = o.max_twist_deg * std::sin(2.1 * i + 1);
    const double dist0 =
        o.min_distance + (o.max_distance - o.min_distance) * frac(0.25 + i * 0.7548776662);
    const double shift_dir = 2 * M_PI * frac(phase + 0.5 + i * 0.2451223338);
    bool placed = false;
    // Prefer the planned tilt and distance; give way on them before giving up the view.
    for (const double tilt_scale : {1.0, 0.8, 0.6}) {
      const double tilt = std::max(o.min_tilt_deg, tilt0 * tilt_scale);
      for (const double dist : {dist0, 1.0, o.max_distance}) {
        for (const double twist : {twist0, 0.0}) {
          const Eigen::Vector3d tilt_axis = std::cos(axis) * e1 + std::sin(axis) * e2;
          const Eigen::Matrix3d R = (Eigen::AngleAxisd(tilt * kDeg, tilt_axis) *
                                     Eigen::AngleAxisd(twist * kDeg, m.view_dir))
                                        .toRotationMatrix();
          // Largest shift of the board centre across the image that keeps the board in view.
          for (const double shift : {1.0, 0.8, 0.6, 0.45, 0.3, 0.15, 0.0}) {
            const Eigen::Vector2d d_px =
                shift * 0.6 * reach_px * Eigen::Vector2d(std::cos(shift_dir), std::sin(shift_dir));
            const double depth = dist * m.distance_mm;
            const Eigen::Vector3d centre =
                camera + depth * m.view_dir + L * d_px * (depth / m.distance_mm);
            Pose T = Pose::Identity();
            T.linear() = R * T0.linear();
            T.translation() = centre - T.linear() * r_flange;
            if (!predictBoardVisible(m, T, margin)) continue;
            // (The keep-out test is cheap, the inverse kinematics is not: keep-out first.)
            if (auto hit = keepOutHit(workspace.keep_out, T, board_points, "the board")) {
              ++refused.keep_out;
              refused.last_keep_out = *hit;
              continue;
            }
            const ReachResult reach = checkReach(robot, T, start_joints, workspace);
            if (!reach.reachable || (reach.joints - start_joints).cwiseAbs().maxCoeff() >
                                        o.max_joint_change_deg * kDeg) {
              ++refused.unreachable;
              continue;
            }
            PlannedView v;
            v.T_base_flange = T;
            v.joints = reach.joints;
            v.tilt_deg = tilt;
            v.twist_deg = twist;
            v.distance_mm = depth;
            v.centre_px = m.project(centre);
            out.push_back(v);
            placed = true;
            break;
          }
          if (placed) break;
        }
        if (placed) break;
      }
      if (placed) break;
    }
  }
  // Visit order: always the nearest remaining view in joint space (a move's duration follows
  // its largest joint change), starting from the start pose.
  std::vector<PlannedView> ordered;
  Eigen::VectorXd at = start_joints;
  while (!out.empty()) {
    size_t best = 0;
    double best_change = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < out.size(); ++k) {
      const double change = (out[k].joints - at).cwiseAbs().maxCoeff();
      if (change < best_change) {
        best_change = change;
        best = k;
      }
    }
    // The way there must be clear too: a view reached only through the table is dropped.
    if (auto hit = jointPathKeepOutHit(workspace.keep_out, robot, at, out[best].joints,
                                       board_points, "the board")) {
      ++refused.keep_out;
      refused.last_keep_out = "on the way: " + *hit;
    } else {
      at = out[best].joints;
      ordered.push_back(out[best]);
    }
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return ordered;
}

}  // namespace stria::ops
