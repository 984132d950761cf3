#include "springopt/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "springopt/json_util.hpp"
#include "springopt/types.hpp"
#include "springopt/paths.hpp"

namespace springopt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::array<double, 2> pair_of(const JsonObject& o, const char* key) {
  const nlohmann::json& v = o.at(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() || !(v[0].get<double>() < v[1].get<double>()))
    o.fail(key, "must be [lower, upper] with lower < upper");
  return {v[0].get<double>(), v[1].get<double>()};
}

template <std::size_t N>
std::array<double, N> numbers_of(const JsonObject& o, const char* key) {
  const nlohmann::json& v = o.at(key);
  if (!v.is_array() || v.size() != N) o.fail(key, "must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!v[i].is_number() || !(v[i].get<double>() > 0.0)) o.fail(key, "each entry must be a number > 0");
    out[i] = v[i].get<double>();
  }
  return out;
}

std::vector<std::array<double, 2>> columns_of(const JsonObject& o, std::size_t n) {
  const nlohmann::json& v = o.at("w_columns");
  if (!v.is_array() || v.size() != n) o.fail("w_columns", "must hold " + std::to_string(n) + " [lower, upper] bands");
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].is_array() || v[i].size() != 2 || !v[i][0].is_number() || !v[i][1].is_number())
      o.fail("w_columns", "each band must be [lower, upper]");
    out.push_back({v[i][0].get<double>(), v[i][1].get<double>()});
  }
  return out;
}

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

ToleranceTables load_tolerance_tables(const std::string& file) {
  const nlohmann::json doc = read_json_file(file);
  const JsonObject root(doc, file, "");
  root.allow_only({"format", "description", "grades", "mean_diameter", "free_length", "quality_factor", "rate", "wire_diameter"});
  if (root.string("format") != "springopt-tolerances/1") root.fail("format", "must be \"springopt-tolerances/1\"");
  ToleranceTables t;
  t.source = file;
  {
    const JsonObject md = root.object("mean_diameter");
    t.d_w_columns = columns_of(md, 3);
    for (const JsonObject& r : md.objects("rows")) {
      const auto D = pair_of(r, "D");
      const JsonObject g = r.object("grade");
      ToleranceTables::DRow row{D[0], D[1], r.has("confirmed") && r.at("confirmed") == true, {}};
      for (int k = 0; k < 3; ++k) row.grade[k] = numbers_of<3>(g, std::to_string(k + 1).c_str());
      t.d_rows.push_back(row);
    }
  }
  {
    const JsonObject fl = root.object("free_length");
    t.l0_w_columns = columns_of(fl, 2);
    for (const JsonObject& r : fl.objects("rows")) {
      const auto L = pair_of(r, "L0");
      t.l0_rows.push_back({L[0], L[1], numbers_of<2>(r, "grade2")});
    }
    t.l0_beyond_fraction = fl.positive("beyond_last_row_fraction");
  }
  {
    const JsonObject q = root.object("quality_factor").object("grade");
    for (int k = 0; k < 3; ++k) t.quality_factor[k] = q.positive(std::to_string(k + 1).c_str());
  }
  t.rate_grade2 = root.object("rate").positive("grade2_relative");
  {
    const JsonObject wd = root.object("wire_diameter");
    for (const JsonObject& r : wd.objects("rows")) {
      const auto d = pair_of(r, "d");
      t.wire_rows.push_back({d[0], d[1], r.positive("tol")});
    }
  }
  return t;
}

ToleranceSpec parse_tolerances(const nlohmann::json& j, const std::string& where, const std::string& path,
                               const std::string& base_dir) {
  const JsonObject o(j, where, path);
  o.allow_only({"grade", "method", "catalog"});
  ToleranceSpec s;
  s.grade = o.integer("grade", 2);
  if (s.grade < 1 || s.grade > 3) o.fail("grade", "must be 1, 2 or 3 (EN 15800 tolerance grades)");
  s.method = o.choice("method", {"sensitivity", "corners"}, "sensitivity") == "corners" ? ToleranceMethod::corners
                                                                                       : ToleranceMethod::sensitivity;
  const std::string name = o.string("catalog", "../catalogs/tolerances-en15800.json");
  const std::string file = resolve_path(base_dir, name);
  if (!std::filesystem::is_regular_file(file)) o.fail("catalog", "cannot open tolerances catalogue " + file);
  s.tables = load_tolerance_tables(file);
  return s;
}

ToleranceBox tolerance_box(const ToleranceTables& t, int grade, const Spring& s) {
  if (grade < 1 || grade > 3) throw std::invalid_argument("tolerance_box: grade must be 1, 2 or 3");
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

namespace {
nlohmann::json interval_json(const FigureInterval& f) {
  return {{"lo", number_or_null(f.lo)}, {"hi", number_or_null(f.hi)}, {"error", f.error}};
}
FigureInterval interval_from(const nlohmann::json& j) {
  auto n = [](const nlohmann::json& v) { return v.is_null() ? kNaN : v.get<double>(); };
  return {n(j.at("lo")), n(j.at("hi")), n(j.at("error"))};  // NaN is written as null
}
}  // namespace

nlohmann::json to_json(const ToleranceResult& t) {
  return {{"grade", t.grade},
          {"method", t.method == ToleranceMethod::corners ? "corners" : "sensitivity"},
          {"evaluations", t.evaluations},
          {"box", {{"dD", t.box.dD}, {"dd", t.box.dd}, {"dL0", t.box.dL0}, {"rate", t.box.rate},
                   {"extrapolated", t.box.extrapolated}}},
          {"A_w", interval_json(t.A_w)},
          {"A_xy", interval_json(t.A_xy)},
          {"min_fJ", interval_json(t.min_fJ)}};
}

ToleranceResult tolerance_from_json(const nlohmann::json& j) {
  ToleranceResult t;
  t.grade = j.at("grade");
  t.method = j.at("method") == "corners" ? ToleranceMethod::corners : ToleranceMethod::sensitivity;
  t.evaluations = j.at("evaluations");
  const auto& b = j.at("box");
  t.box = {b.at("dD"), b.at("dd"), b.at("dL0"), b.at("rate"), b.at("extrapolated")};
  t.A_w = interval_from(j.at("A_w"));
  t.A_xy = interval_from(j.at("A_xy"));
  t.min_fJ = interval_from(j.at("min_fJ"));
  return t;
}

}  // namespace springopt
