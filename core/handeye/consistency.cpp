#include "core/handeye/consistency.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/handeye/pose_math.h"

namespace stria::handeye {

namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kChi2Median = 0.454936;  // median of chi^2 with 1 degree of freedom
constexpr double kNearHalfTurnDeg = 170;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  if (v.size() % 2) return v[m];
  return 0.5 * (v[m] + *std::max_element(v.begin(), v.begin() + m));
}

struct Invariants {
  double angle_deg = 0, pitch = 0, radius = 0, length = 0;
};

Invariants invariantsOf(const Pose& T) {
  const Screw s = screwOf(T);
  return {s.angle / kDeg, s.pitch, s.radius, T.translation().norm()};
}

struct Diff {
  double angle_deg = 0, pitch_mm = 0, radius_mm = 0;
};

}  // namespace

void ConsistencyOptions::check() const {
  if (!(angle_floor_deg >= 0) || !(pitch_floor_mm >= 0))
    throw std::invalid_argument("consistency options: the floors must be >= 0");
  if (!(k_sigma > 0)) throw std::invalid_argument("consistency options: k_sigma must be > 0");
  if (!(small_angle_deg >= 0))
    throw std::invalid_argument("consistency options: small_angle_deg must be >= 0");
  if (!(min_bad_share > 0 && min_bad_share <= 1))
    throw std::invalid_argument("consistency options: min_bad_share must be in (0, 1]");
}

ConsistencyReport checkConsistency(const Problem& p, const ConsistencyOptions& o) {
  checkProblem(p);
  o.check();
  const int n = static_cast<int>(p.A.size());
  ConsistencyReport rep;
  std::vector<Diff> diffs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Invariants a = invariantsOf(p.A[i].inverse() * p.A[j]);
      const Invariants b = invariantsOf(p.B[i].inverse() * p.B[j]);
      Diff d;
      d.angle_deg = a.angle_deg - b.angle_deg;
      const double angle = 0.5 * (a.angle_deg + b.angle_deg);
      if (angle < o.small_angle_deg) {
        d.pitch_mm = a.length - b.length;
      } else if (angle > kNearHalfTurnDeg) {
        d.pitch_mm = std::abs(a.pitch) - std::abs(b.pitch);
        d.radius_mm = std::max(a.radius, b.radius);
      } else {
        d.pitch_mm = a.pitch - b.pitch;
        d.radius_mm = std::max(a.radius, b.radius);
      }
      diffs.push_back(d);
      PairCheck c;
      c.i = i;
      c.j = j;
      c.angle_diff_deg = d.angle_deg;
      c.pitch_diff_mm = d.pitch_mm;
      rep.pairs.push_back(c);
    }

  // Robust noise scales.
  std::vector<double> sq;
  for (const auto& d : diffs) sq.push_back(d.angle_deg * d.angle_deg);
  const double s_a = std::sqrt(median(sq) / kChi2Median) * kDeg;  // rad
  auto medianRatio = [&](double st2) {
    std::vector<double> r;
    for (const auto& d : diffs) {
      const double v = st2 + std::pow(s_a * d.radius_mm, 2);
      r.push_back(v > 0 ? d.pitch_mm * d.pitch_mm / v : (d.pitch_mm == 0 ? 0 : 1e300));
    }
    return median(r);
  };
  double st2 = 0;
  if (medianRatio(0) > kChi2Median) {
    double lo = 0, hi = 1;
    while (medianRatio(hi) > kChi2Median && hi < 1e12) hi *= 4;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (medianRatio(mid) > kChi2Median ? lo : hi) = mid;
    }
    st2 = hi;
  }

  rep.angle_tol_deg = std::max(o.angle_floor_deg, o.k_sigma * s_a / kDeg);
  std::vector<double> tols;
  for (size_t k = 0; k < diffs.size(); ++k) {
    const double s = std::sqrt(st2 + std::pow(s_a * diffs[k].radius_mm, 2));
    PairCheck& c = rep.pairs[k];
    c.pitch_tol_mm = std::max(o.pitch_floor_mm, o.k_sigma * s);
    tols.push_back(c.pitch_tol_mm);
    c.consistent = std::abs(c.angle_diff_deg) <= rep.angle_tol_deg &&
                   std::abs(c.pitch_diff_mm) <= c.pitch_tol_mm;
  }
  rep.pitch_tol_mm = median(tols);

  // Name the poses that take part mostly in inconsistent pairs, worst first; a named pose's pairs
  // no longer count against the others.
  std::vector<bool> named(n, false);
  for (;;) {
    int worst = -1;
    double worst_share = 0;
    int worst_bad = 0;
    for (int q = 0; q < n; ++q) {
      if (named[q]) continue;
      int bad = 0, total = 0;
      for (const auto& c : rep.pairs) {
        if ((c.i != q && c.j != q) || named[c.i == q ? c.j : c.i]) continue;
        ++total;
        bad += !c.consistent;
      }
      const double share = total ? static_cast<double>(bad) / total : 0;
      if (bad > worst_bad || (bad == worst_bad && share > worst_share)) {
        worst = q;
        worst_bad = bad;
        worst_share = share;
      }
    }
    if (worst < 0 || worst_bad < 2 || worst_share < o.min_bad_share) break;
    named[worst] = true;
    rep.inconsistent_poses.push_back(p.names[worst]);
  }
  return rep;
}

std::vector<std::string> inconsistentPairNames(const Problem& p, const ConsistencyReport& r) {
  std::vector<std::string> out;
  for (const auto& c : r.pairs)
    if (!c.consistent) out.push_back(p.names.at(c.i) + "-" + p.names.at(c.j));
  return out;
}

}  // namespace stria::handeye
