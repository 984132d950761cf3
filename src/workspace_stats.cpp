#include "springopt/workspace_stats.hpp"
#include "springopt/valid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace springopt {
namespace {

struct Sample {
  double fJ;
  double weight;     ///< composite Simpson weight in y (θ weight applied later)
  double weight_tr;  ///< composite trapezoid weight on the same nodes (for the error indicator)
};

struct Column {
  double theta = 0.0;
  std::vector<Interval> iv;
  std::vector<Sample> samples;
};

// Area-weighted mean over the columns with index ≡ 0 mod `step` (trapezoid in θ).
double mean_of(const std::vector<Column>& cols, int step, bool trapezoid_in_y = false) {
  double num = 0.0, den = 0.0;
  const int last = static_cast<int>(cols.size()) - 1;
  for (int i = 0; i <= last; i += step) {
    const double wt = (i == 0 || i == last) ? 0.5 : 1.0;
    for (const Sample& s : cols[i].samples) {
      const double w = wt * (trapezoid_in_y ? s.weight_tr : s.weight);
      num += w * s.fJ, den += w;
    }
  }
  return den > 0.0 ? num / den : std::numeric_limits<double>::quiet_NaN();
}

double y_range_of(const std::vector<Column>& cols, int step) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < cols.size(); i += step)
    for (const Interval& v : cols[i].iv) lo = std::min(lo, v.lo), hi = std::max(hi, v.hi);
  return hi >= lo ? hi - lo : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

WorkspaceStats workspace_stats(const Joint& j, const Spring& s, const Limits& lim, const SpringOptions& sopt,
                               int ny, int ntheta) {
  require_valid(j, "workspace_stats", "joint");
  require_valid(s, "workspace_stats", "spring");
  require_valid(lim, "workspace_stats", "limits");
  require_valid(sopt, "workspace_stats", "spring options");
  if (ntheta < 2 || ntheta % 2 != 0) throw std::invalid_argument("workspace_stats: ntheta must be even and >= 2");
  if (ny < 1) throw std::invalid_argument("workspace_stats: ny must be >= 1");
  WorkspaceStats st;
  const double span = lim.theta_max - lim.theta_min;
  const double hy = (lim.y_max - lim.y_min) / ny;
  std::vector<Column> cols(ntheta + 1);
  PoseScratch scratch;  // one θ per column
  auto feasible_at = [&](double th) { return feasible_intervals(j, s, lim, sopt, th, ny); };
  for (int i = 0; i <= ntheta; ++i) {
    Column& c = cols[i];
    c.theta = i == ntheta ? lim.theta_max : lim.theta_min + span * i / ntheta;
    c.iv = feasible_at(c.theta);
    for (const Interval& v : c.iv) {
      // Composite Simpson over panels no longer than two y cells, ends included.
      const int m = std::max(1, static_cast<int>(std::ceil((v.hi - v.lo) / (2.0 * hy))));
      const double step = (v.hi - v.lo) / (2 * m);
      for (int k = 0; k <= 2 * m; ++k) {
        const double y = k == 2 * m ? v.hi : v.lo + k * step;
        const PoseMechanics pm = evaluate_pose(j, s, sopt, Pose{y, c.theta}, true, scratch);
        if (pm.kin.singular || !std::isfinite(pm.joint.f)) continue;
        const bool end = k == 0 || k == 2 * m;
        const double ws = step / 3.0 * (end ? 1.0 : k % 2 ? 4.0 : 2.0), wtr = step * (end ? 0.5 : 1.0);
        c.samples.push_back({pm.joint.f, ws, wtr});
      }
    }
  }
  st.columns = ntheta + 1;
  int first = -1, last = -1;
  for (int i = 0; i <= ntheta; ++i)
    if (!cols[i].iv.empty()) {
      ++st.feasible_columns;
      if (first < 0) first = i;
      last = i;
    }
  if (first < 0) return st;

  st.fJ_mean = mean_of(cols, 1);
  // Error indicator: the θ rule at half the columns, plus Simpson against trapezoid in y.
  st.fJ_mean_error = std::abs(st.fJ_mean - mean_of(cols, 2)) + std::abs(st.fJ_mean - mean_of(cols, 1, true));
  // Weighted 10th percentile: the smallest f_J whose cumulative weight reaches 10 %.
  std::vector<Sample> all;
  for (int i = 0; i <= ntheta; ++i) {
    const double wt = (i == 0 || i == ntheta) ? 0.5 : 1.0;
    for (const Sample& smp : cols[i].samples) all.push_back({smp.fJ, wt * smp.weight_tr, 0.0});
  }
  std::sort(all.begin(), all.end(), [](const Sample& a, const Sample& b) { return a.fJ < b.fJ; });
  double total = 0.0;
  for (const Sample& smp : all) total += smp.weight;
  double cum = 0.0;
  for (const Sample& smp : all) {
    cum += smp.weight;
    if (cum >= 0.1 * total) {
      st.fJ_p10 = smp.fJ;
      break;
    }
  }
  // θ extent: bisect each end between the outermost feasible column and its infeasible
  // neighbour (an end on the domain boundary is exact).
  const double h = span / ntheta;
  auto bisect = [&](double in, double out, double* bracket) {
    for (int k = 0; k < 12; ++k) {
      const double m = 0.5 * (in + out);
      (feasible_at(m).empty() ? out : in) = m;
    }
    *bracket = std::abs(out - in);
    return in;
  };
  double b_lo = 0.0, b_hi = 0.0;
  const double t_lo = first == 0 ? lim.theta_min : bisect(cols[first].theta, cols[first].theta - h, &b_lo);
  const double t_hi = last == ntheta ? lim.theta_max : bisect(cols[last].theta, cols[last].theta + h, &b_hi);
  st.theta_range = t_hi - t_lo;
  st.theta_range_error = b_lo + b_hi;
  st.y_range = y_range_of(cols, 1);
  st.y_range_error = std::abs(st.y_range - y_range_of(cols, 2));
  return st;
}

}  // namespace springopt
