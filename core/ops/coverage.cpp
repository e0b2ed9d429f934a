#include "core/ops/coverage.h"

#include <cmath>
#include <limits>

namespace stria::ops {

ViewParameters viewParameters(const std::vector<cv::Point2f>& corners, const BoardSpec& board,
                              cv::Size image_size, const std::vector<int>& ids) {
  // A coverage of one view has min == max for every parameter: those are the view's values.
  const Coverage c = computeCoverage({{"view", corners, ids}}, board, image_size);
  return {c.x.min, c.y.min, c.size.min, c.skew.min};
}

double parameterDistance(const ViewParameters& a, const ViewParameters& b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.size - b.size) +
         std::abs(a.skew - b.skew);
}

bool isNewView(const ViewParameters& candidate, const std::vector<ViewParameters>& captured,
               double min_distance) {
  for (const ViewParameters& v : captured)
    if (parameterDistance(candidate, v) < min_distance) return false;
  return true;
}

double cornerMotion(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  if (a.empty() || a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += cv::norm(a[i] - b[i]);
  return sum / static_cast<double>(a.size());
}

CaptureCoverage captureCoverage(const std::vector<std::vector<cv::Point2f>>& views,
                                const BoardSpec& board, cv::Size image_size) {
  std::vector<ViewObservation> observations;
  for (const auto& corners : views)
    observations.push_back({"view " + std::to_string(observations.size()), corners});
  return coverageOfViews(observations, board, image_size);
}

CaptureCoverage coverageOfViews(const std::vector<ViewObservation>& views, const BoardSpec& board,
                                cv::Size image_size) {
  CaptureCoverage out;
  std::vector<ViewObservation> observations;
  for (const ViewObservation& v : views) {
    const bool whole =
        v.ids.empty() && static_cast<int>(v.image_points.size()) == board.pointCount();
    const bool partial = !v.ids.empty() && v.ids.size() == v.image_points.size();
    if (board.pointCount() > 0 && (whole || partial)) observations.push_back(v);
  }
  out.views = static_cast<int>(observations.size());
  if (observations.empty()) {
    out.coverage.cell_counts.assign(kCoverageCols * kCoverageRows, 0);
    return out;
  }
  out.coverage = computeCoverage(observations, board, image_size);
  return out;
}

}  // namespace stria::ops
