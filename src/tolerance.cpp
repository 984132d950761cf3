#include "springopt/tolerance.hpp"
#include "springopt/valid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "springopt/types.hpp"

namespace springopt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Index of the row holding x (lower < x <= upper); the nearest row outside, noted.
template <class Row>
std::size_t row_of(const std::vector<Row>& rows, double x, const char* what, std::string* note) {
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (x > rows[i].lo && x <= rows[i].hi) return i;
  if (note) *note += std::string(*note->c_str() ? "; " : "") + what;
  return x <= rows.front().lo ? 0 : rows.size() - 1;
}

std::size_t column_of(const std::vector<std::array<double, 2>>& cols, double w, const char* what, std::string* note) {
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (w >= cols[i][0] && w <= cols[i][1]) return i;
  *note += std::string(note->empty() ? "" : "; ") + what;
  return w < cols.front()[0] ? 0 : cols.size() - 1;
}

}  // namespace

ToleranceBox tolerance_box(const ToleranceTables& t, int grade, const Spring& s) {
  if (grade < 1 || grade > 3) throw std::invalid_argument("tolerance_box: grade must be 1, 2 or 3");  // ToleranceSpec::valid's rule
  if (!(s.r > 0.0 && s.R > s.r && s.H0 > 0.0)) throw std::invalid_argument("tolerance_box: needs 0 < r < R and H0 > 0");
  ToleranceBox b;
  const double D = 2e3 * s.R, d = 2e3 * s.r, L0 = 1e3 * s.H0, w = D / d;  // mm
  const std::size_t dr = row_of(t.d_rows, D, "D outside the D table", &b.extrapolated);
  const std::size_t dc = column_of(t.d_w_columns, w, "spring index outside 4-20 (D table)", &b.extrapolated);
  b.dD = 1e-3 * t.d_rows[dr].grade[grade - 1][dc];
  const double q = t.quality_factor[grade - 1] / t.quality_factor[1];
  if (L0 > t.l0_rows.back().hi) {
    b.dL0 = 1e-3 * q * t.l0_beyond_fraction * L0;
  } else {
    const std::size_t lr = row_of(t.l0_rows, L0, "L0 outside the L0 table", &b.extrapolated);
    const std::size_t lc = column_of(t.l0_w_columns, w, "spring index outside 4-20 (L0 table)", &b.extrapolated);
    b.dL0 = 1e-3 * q * t.l0_rows[lr].grade2[lc];
  }
  b.rate = q * t.rate_grade2;
  b.dd = 1e-3 * t.wire_rows[row_of(t.wire_rows, d, "d outside the wire table", &b.extrapolated)].tol;
  return b;
}

Spring perturbed(const Spring& s, const ToleranceBox& b, const std::array<double, 4>& u) {
  Spring p = s;
  p.R += 0.5 * u[0] * b.dD;
  p.r += 0.5 * u[1] * b.dd;
  p.H0 += u[2] * b.dL0;
  p.E *= 1.0 + u[3] * b.rate;
  p.G *= 1.0 + u[3] * b.rate;
  return p;
}

ToleranceResult tolerance_intervals(const Joint& j, const Limits& lim, const SpringOptions& sopt,
                                    const WorkspaceOptions& wopt, const Spring& s,
                                    const WorkspaceResult& nominal, const ToleranceSpec& spec) {
  require_valid(spec, "tolerance_intervals", "tolerances");
  ToleranceResult t;
  t.grade = spec.grade;
  t.method = spec.method;
  t.box = tolerance_box(spec.tables, spec.grade, s);
  struct Values { double A_w, A_w_err, A_xy, A_xy_err, fJ; };
  auto values = [](const WorkspaceResult& w) { return Values{w.A_w, w.A_w_error, w.A_xy, w.A_xy_error, w.min_fJ}; };
  const Values v0 = values(nominal);
  auto at = [&](const std::array<double, 4>& u) {
    ++t.evaluations;
    return values(analyse_workspace(j, perturbed(s, t.box, u), lim, sopt, wopt));
  };
  // Each figure: value and error accessors.
  using Get = double (*)(const Values&);
  struct Fig { FigureInterval* out; Get val; Get err; };
  const Fig figs[] = {
      {&t.A_w, [](const Values& v) { return v.A_w; }, [](const Values& v) { return v.A_w_err; }},
      {&t.A_xy, [](const Values& v) { return v.A_xy; }, [](const Values& v) { return v.A_xy_err; }},
      {&t.min_fJ, [](const Values& v) { return v.fJ; }, [](const Values&) { return 0.0; }}};
  if (spec.method == ToleranceMethod::sensitivity) {
    std::vector<std::array<Values, 2>> ends;
    for (int i = 0; i < 4; ++i) {
      std::array<double, 4> up{}, down{};
      up[i] = 1.0;
      down[i] = -1.0;
      ends.push_back({at(up), at(down)});
    }
    for (const Fig& f : figs) {
      double lo = f.val(v0), hi = f.val(v0), err = f.err(v0);
      for (const auto& e : ends) {
        const double a = f.val(e[0]) - f.val(v0), b = f.val(e[1]) - f.val(v0);
        lo += std::min({0.0, a, b});
        hi += std::max({0.0, a, b});
        err += f.err(e[0]) + f.err(e[1]);
      }
      *f.out = std::isnan(lo) || std::isnan(hi) ? FigureInterval{kNaN, kNaN, 0.0} : FigureInterval{lo, hi, err};
    }
  } else {
    std::vector<Values> all = {v0};
    for (int c = 0; c < 16; ++c)
      all.push_back(at({c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0, c & 8 ? 1.0 : -1.0}));
    for (const Fig& f : figs) {
      FigureInterval r{f.val(v0), f.val(v0), 0.0};
      const Values* lo = &all[0];
      const Values* hi = &all[0];
      bool undefined = false;
      for (const Values& v : all) {
        undefined = undefined || std::isnan(f.val(v));
        if (f.val(v) < f.val(*lo)) lo = &v;
        if (f.val(v) > f.val(*hi)) hi = &v;
      }
      r = undefined ? FigureInterval{kNaN, kNaN, 0.0} : FigureInterval{f.val(*lo), f.val(*hi), std::max(f.err(*lo), f.err(*hi))};
      *f.out = r;
    }
  }
  return t;
}

}  // namespace springopt
