// The design-review report (docs/REPORT.md). C++ computes every number and writes it as
// a data file with a gnuplot script beside it; gnuplot draws PNG and SVG from them; the
// HTML page references the files by relative names, so the folder is self-contained.
#include "springopt/report.hpp"

#include "report/html.hpp"
#include "report/front_table.hpp"

#include "springopt/figures.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "springopt/evaluate.hpp"
#include "springopt/joint.hpp"
#include "springopt/json_util.hpp"
#include "springopt/results.hpp"
#include "springopt/verdict.hpp"
#include "springopt/workspace.hpp"

namespace springopt {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
constexpr const char* kMarker = ".springopt-report";

// ---- Formatting ------------------------------------------------------------------------

double num(const json& v) { return v.is_number() ? v.get<double>() : kNaN; }
double num(const json& j, const char* key) { return j.is_object() && j.contains(key) ? num(j.at(key)) : kNaN; }

std::string fmt(double v, int prec = 6) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::setprecision(prec) << v;
  return s.str();
}
/// A number in a data file: full precision, NaN for undefined (gnuplot skips it).
std::string dat(double v) { return std::isfinite(v) ? fmt(v, 10) : "NaN"; }
/// A number for people: "—" when undefined.
std::string human(double v, int prec = 6) { return std::isfinite(v) ? fmt(v, prec) : "—"; }

std::string html(const std::string& s) { return report_html::escape(s); }

/// A gnuplot double-quoted string literal.
std::string gq(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '\\' || c == '"') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}

/// A shell single-quoted word.
std::string shq(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// ---- The designs of a results file ---------------------------------------------------

struct Row {
  std::size_t id = 0;
  json design;
  double n = kNaN, material = kNaN, R = kNaN, r = kNaN, H0 = kNaN, E = kNaN, G = kNaN;
  double A_w = kNaN, A_w_error = kNaN, A_xy = kNaN, min_fJ = kNaN, fJ_y = kNaN, fJ_theta = kNaN;
  bool admissible = false;
  bool searched = true;  ///< a member of some stage (false: evaluated only as the reference)
  std::string admissible_text;  ///< verdict.hpp admissibility_text ("" before write_report fills it)
  json checks;  ///< null when the design has none
  json figures;  ///< the design's "figures" object (docs/FIGURES.md), empty in older files
};

Row row_of(const json& d, std::size_t id) {
  Row r;
  r.id = id;
  r.design = d.value("design", json::object());
  const json sp = d.value("spring", json::object());
  r.n = num(r.design, "n");
  r.material = num(r.design, "material");
  r.R = num(r.design, "R");
  r.r = num(r.design, "r");
  r.H0 = std::isfinite(num(sp, "H0")) ? num(sp, "H0") : num(r.design, "H0");
  r.E = num(sp, "E");
  r.G = num(sp, "G");
  r.A_w = num(d, "A_w");
  r.A_w_error = num(d, "A_w_error");
  r.A_xy = num(d, "A_xy");
  r.min_fJ = num(d, "min_fJ");
  if (d.contains("min_fJ_pose")) {
    r.fJ_y = num(d.at("min_fJ_pose"), "y");
    r.fJ_theta = num(d.at("min_fJ_pose"), "theta");
  }
  r.admissible = d.value("admissible", false);
  r.figures = d.value("figures", json::object());
  if (d.contains("checks") && d.at("checks").is_object() && !d.at("checks").empty()) r.checks = d.at("checks");
  return r;
}

std::vector<Row> rows_of(const json& designs) {
  std::vector<Row> rows;
  for (std::size_t i = 0; i < designs.size(); ++i) rows.push_back(row_of(designs.at(i), i));
  return rows;
}

double param(const Row& r, const std::string& name) {
  if (name == "n") return r.n;
  if (name == "material") return r.material;
  if (name == "R") return r.R;
  if (name == "r") return r.r;
  if (name == "H0") return r.H0;
  return kNaN;
}

std::string design_text(const Row& r) {
  std::ostringstream s;
  s << "n=" << fmt(r.n) << ", material " << fmt(r.material) << ", R=" << fmt(r.R) << " m, r=" << fmt(r.r) << " m";
  if (r.design.contains("H0")) s << ", H0=" << fmt(r.H0) << " m";
  if (r.design.contains("part") && r.design.at("part").is_string()) s << " (part " << r.design.at("part").get<std::string>() << ")";
  return s.str();
}

std::string material_text(const Row& r) {
  std::string s = "material " + fmt(r.material);
  if (std::isfinite(r.E) && std::isfinite(r.G)) s += " (E/G = " + fmt(r.E / 1e9, 4) + "/" + fmt(r.G / 1e9, 4) + " GPa)";
  return s;
}

std::string param_label(const std::string& p) {
  if (p == "n") return "n (active coils)";
  if (p == "material") return "material id";
  if (p == "R") return "R, mean coil radius [mm]";
  if (p == "r") return "r, wire radius [mm]";
  if (p == "H0") return "H_0, free height [mm]";
  return p;
}
/// Lengths are plotted in mm on the axes of the stage figures (the data files stay in SI).
bool is_length(const std::string& p) { return p == "R" || p == "r" || p == "H0"; }

std::string param_value_text(const std::string& p, double v, const std::vector<Row>& rows) {
  if (p == "material") {
    for (const Row& r : rows)
      if (r.material == v) return material_text(r);
    return "material " + fmt(v);
  }
  if (p == "n") return "n = " + fmt(v);
  return p + " = " + fmt(v * 1e3) + " mm";
}

std::string model_line(const json& results) {
  const json m = results.value("model", json::object());
  const json w = m.value("workspace", json::object());
  std::ostringstream s;
  s << "model: dx_form=" << m.value("dx_form", std::string("?")) << ", coil_integral=" << m.value("coil_integral", std::string("?"));
  if (m.value("coil_integral", std::string()) == "gauss_legendre") s << ", quadrature_nodes=" << m.value("quadrature_nodes", 0);
  s << ", ny=" << w.value("ny", 0) << ", ntheta=" << w.value("ntheta", 0) << ", tol=" << fmt(num(w, "area_rel_tol"))
    << ", max_depth=" << w.value("max_depth", 0);
  return s.str();
}

std::string problem_name(const json& results) {
  const json& p = results.at("problem");
  return p.is_object() && p.contains("name") && p.at("name").is_string() ? p.at("name").get<std::string>() : "(unnamed)";
}

std::optional<std::size_t> id_of(const json& j) {
  if (j.is_object() && j.contains("id") && j.at("id").is_number_unsigned()) return j.at("id").get<std::size_t>();
  if (j.is_number_unsigned()) return j.get<std::size_t>();
  return std::nullopt;
}

std::vector<std::size_t> ids_of(const json& j) {
  std::vector<std::size_t> v;
  if (j.is_array())
    for (const json& e : j)
      if (e.is_number_unsigned()) v.push_back(e.get<std::size_t>());
  return v;
}

/// A gnuplot tic format with enough significant digits to tell the tics of [lo, hi] apart
/// (a tic step is about an eighth of the span).
std::string tic_format(double lo, double hi) {
  const double m = std::max(std::abs(lo), std::abs(hi)), span = hi - lo;
  int digits = 4;
  if (std::isfinite(m) && std::isfinite(span) && m > 0 && span > 0)
    digits = std::clamp(static_cast<int>(std::ceil(std::log10(m / (span / 8)))) + 1, 3, 10);
  return "'%." + std::to_string(digits) + "g'";
}

/// A power of ten that brings `v` to [1, 10), for axis labels of large numbers.
int decade(double v) { return std::isfinite(v) && v > 0 ? static_cast<int>(std::floor(std::log10(v))) : 0; }

// ---- Figures as gnuplot scripts ------------------------------------------------------

struct Fig {
  ReportFigure meta;
  std::string title;                   ///< enhanced text (A_w etc. as subscripts)
  std::vector<std::string> subtitles;  ///< literal text
  std::string body;                    ///< settings and the plot command
  std::vector<std::pair<std::string, std::string>> files;  ///< data files written with it
  int width = 1100, height = 700;
  double extra_top = 0.0;  ///< more top margin [character heights], e.g. for an x2 axis
};

const char* kFont = "DejaVu Sans,12";

std::string script_of(const Fig& f) {
  std::ostringstream s;
  s << "# springopt report: " << f.meta.title << "\n"
    << "# Re-plot from this folder: gnuplot " << f.meta.stem << ".gp  (writes " << f.meta.stem << ".png and "
    << f.meta.stem << ".svg)\n"
    << "set encoding utf8\n"
    << "set terminal pngcairo size " << f.width << "," << f.height << " enhanced font " << gq(kFont)
    << " background rgb 'white'\n"
    << "set output " << gq(f.meta.stem + ".png") << "\n";
  const double top = 1.6 + 1.25 * static_cast<double>(f.subtitles.size());
  s << "set tmargin " << fmt(top + 1.2 + f.extra_top, 3) << "\n";
  s << "set label 901 " << gq(f.title) << " at screen 0.5, screen 1 center offset 0,-1.3 font ',15'\n";
  for (std::size_t i = 0; i < f.subtitles.size(); ++i)
    s << "set label " << 902 + i << " " << gq(f.subtitles[i]) << " at screen 0.5, screen 1 center offset 0,"
      << fmt(-2.6 - 1.25 * static_cast<double>(i), 3) << " noenhanced font ',10'\n";
  s << f.body;
  s << "set output\n"
    << "set terminal svg size " << f.width << "," << f.height << " dynamic enhanced font " << gq(kFont)
    << " background rgb 'white'\n"
    << "set output " << gq(f.meta.stem + ".svg") << "\n"
    << "replot\nset output\n";
  return s.str();
}

void write_text(const fs::path& file, const std::string& text) {
  errno = 0;
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError("cannot write " + file.string() + ": " + std::strerror(errno ? errno : EIO));
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool valid_png(const fs::path& file) {
  const std::string s = read_text(file);
  static const char sig[] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  return s.size() > 33 && std::equal(sig, sig + 8, s.begin()) && s.compare(12, 4, "IHDR") == 0;
}

bool valid_svg(const fs::path& file) {
  const std::string s = read_text(file);
  return (s.rfind("<?xml", 0) == 0 || s.rfind("<svg", 0) == 0) && s.find("</svg>") != std::string::npos;
}

/// Runs gnuplot on STEM.gp in `dir`; returns its warnings (empty if none).
std::string run_gnuplot(const std::string& gnuplot, const fs::path& dir, const std::string& stem) {
  const std::string log = stem + ".log";
  const std::string cmd = "cd " + shq(dir.string()) + " && " + shq(gnuplot) + " " + shq(stem + ".gp") + " > " + shq(log) + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::string messages = read_text(dir / log);
  fs::remove(dir / log);
  const bool exited = status != -1 && WIFEXITED(status);
  const int rc = exited ? WEXITSTATUS(status) : -1;
  if (rc != 0)
    throw std::runtime_error("gnuplot failed on " + stem + ".gp (exit status " + std::to_string(rc) + "): " + messages);
  if (!valid_png(dir / (stem + ".png")))
    throw std::runtime_error("gnuplot did not write a valid " + stem + ".png: " + messages);
  if (!valid_svg(dir / (stem + ".svg")))
    throw std::runtime_error("gnuplot did not write a valid " + stem + ".svg: " + messages);
  while (!messages.empty() && (messages.back() == '\n' || messages.back() == ' ')) messages.pop_back();
  return messages;
}

// ---- Colours and styles ----------------------------------------------------------------

const char* kLineColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
const int kLinePoints[] = {7, 5, 9, 11, 13, 15, 4, 6, 8};
const char* kSelected = "#d62728";
const char* kReference = "#ff7f0e";
const char* kOptimal = "#2ca02c";
const char* kFront = "#1f77b4";
const char* kRunnerUp = "#9467bd";

struct ReasonStyle {
  Reason reason;
  const char* colour;
  int r, g, b;
  const char* text;
};
const ReasonStyle kReasons[] = {
    {Reason::feasible, "#2ca02c", 0x2c, 0xa0, 0x2c, "feasible"},
    {Reason::outside_range, "#7f7f7f", 0x7f, 0x7f, 0x7f, "outside the (θ, y) domain"},
    {Reason::singular, "#000000", 0x00, 0x00, 0x00, "singular (det A = 0)"},
    {Reason::x_below_min, "#9467bd", 0x94, 0x67, 0xbd, "x < x_min"},
    {Reason::x_above_max, "#1f77b4", 0x1f, 0x77, 0xb4, "x > x_max"},
    {Reason::cable_too_short, "#8c564b", 0x8c, 0x56, 0x4b, "cable shorter than l_min"},
    {Reason::tension_below_min, "#ffbb78", 0xff, 0xbb, 0x78, "tension < T_min (slack)"},
    {Reason::tension_above_max, "#d62728", 0xd6, 0x27, 0x28, "tension > T_max"},
};
const ReasonStyle& style_of(Reason r) {
  for (const ReasonStyle& s : kReasons)
    if (s.reason == r) return s;
  return kReasons[1];
}

/// Explicit colour-box tics of a log scale over [lo, hi]: 1-2-5 steps over up to 3 decades,
/// powers of ten beyond.
std::string log_cbtics(double lo, double hi) {
  if (!(lo > 0) || !(hi > lo)) return "";
  const int k0 = static_cast<int>(std::floor(std::log10(lo))), k1 = static_cast<int>(std::ceil(std::log10(hi)));
  const bool fine = k1 - k0 <= 3;
  std::ostringstream s;
  s << "set cbtics (";
  bool first = true;
  for (int k = k0; k <= k1; ++k)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, k);
      if (v < lo * 0.999 || v > hi * 1.001) continue;
      s << (first ? "" : ", ") << gq(fmt(v, 3)) << " " << dat(v);
      first = false;
    }
  s << ")\n";
  return first ? "" : s.str();
}

const char* kPalette =
    "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')\n";

// ---- Pareto front --------------------------------------------------------------------

struct Marks {
  std::optional<std::size_t> selected, reference, runner_up;
  std::vector<std::size_t> optimal, front;
  std::string reference_label = "reference";
};

Marks marks_of(const json& results) {
  Marks m;
  m.selected = id_of(results.at("selected"));
  if (results.contains("runner_up")) m.runner_up = id_of(results.at("runner_up"));
  if (results.contains("reference") && results.at("reference").is_object()) {
    m.reference = id_of(results.at("reference"));
    m.reference_label = results.at("reference").value("label", std::string("reference"));
    if (m.reference_label.empty()) m.reference_label = "reference";
  }
  m.optimal = ids_of(results.at("optimal_set"));
  m.front = ids_of(results.value("pareto_front", json::array()));
  return m;
}

struct Box {
  double x0 = kNaN, x1 = kNaN, y0 = kNaN, y1 = kNaN;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::isnan(x0) ? x : std::min(x0, x);
    x1 = std::isnan(x1) ? x : std::max(x1, x);
    y0 = std::isnan(y0) ? y : std::min(y0, y);
    y1 = std::isnan(y1) ? y : std::max(y1, y);
  }
  bool valid() const { return std::isfinite(x0); }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// The value of figure `name` of a row: its "figures" entry, else the fields of old files.
double row_figure(const Row& r, const std::string& name) {
  if (r.figures.contains(name) && r.figures.at(name).is_number()) return r.figures.at(name).get<double>();
  return name == "A_w" ? r.A_w : name == "min_fJ" ? r.min_fJ : kNaN;
}

// The front figure of objectives `ia` (abscissa) and `ib` (ordinate); with its zoom for the
// first pair. With more than two objectives each figure is a projection of the front: its
// members are drawn as points, not joined, since they need not be non-dominated in the pair.
std::vector<Fig> pareto_pair_figures(const json& results, const std::vector<Row>& all_rows, const Marks& mk,
                                     std::vector<std::string>* notes, std::size_t ia, std::size_t ib) {
  // The default axes are A_w and min_fJ. The plotting code below keeps its field names:
  // A_w is the abscissa, min_fJ the ordinate.
  const json objs = results.value("objectives", json::array());
  const std::string fx = objs.size() > ia ? objs[ia].value("figure", std::string("A_w")) : "A_w";
  const std::string fy = objs.size() > ib ? objs[ib].value("figure", std::string("min_fJ")) : "min_fJ";
  const bool first = ia == 0 && ib == 1, projection = objs.size() > 2;
  const std::string stem = first ? "pareto" : "pareto-" + fx + "-" + fy, datname = stem + ".dat";
  std::vector<Row> rows = all_rows;
  for (Row& r : rows) {
    r.A_w = row_figure(r, fx);
    r.min_fJ = row_figure(r, fy);
  }
  auto unit_of = [](const std::string& f) {
    const FigureDef* d = find_figure(f);
    return d ? std::string(d->unit) : std::string("?");
  };
  const std::string xlabel = fx == "A_w" ? "A_w, workspace area [m·rad]" : fx + " [" + unit_of(fx) + "]";
  std::string yname = fy == "min_fJ" ? "min f_J over the workspace" : "";
  if (fy != "min_fJ")  // literal underscores in gnuplot's enhanced text
    for (char ch : fy) yname += ch == '_' ? std::string("\\\\_") : std::string(1, ch);
  auto literal = [](const std::string& f) {  // underscores as text in gnuplot's enhanced mode
    std::string t;
    for (char ch : f) t += ch == '_' ? std::string("\\_") : std::string(1, ch);
    return t;
  };
  const std::string pair = (fx == "A_w" ? "A_w" : literal(fx)) + " against " + (fy == "min_fJ" ? "min f_J" : literal(fy));
  std::optional<std::size_t> knee;
  if (results.contains("front") && results.at("front").is_object()) knee = id_of(results.at("front").value("knee", json()));
  const std::string knee_note = results.contains("front") && results.at("front").is_object()
                                    ? results.at("front").value("knee_note", std::string()) : std::string();
  const std::string front_of = results.contains("front") && results.at("front").is_object()
                                   ? results.at("front").value("of", std::string()) : std::string();
  std::vector<const Row*> adm;
  std::size_t undefined = 0, inadmissible = 0;
  for (const Row& r : rows) {
    if (!r.admissible) {
      ++inadmissible;
      continue;
    }
    if (std::isfinite(r.A_w) && std::isfinite(r.min_fJ)) adm.push_back(&r);
    else ++undefined;
  }
  if (adm.empty()) {
    notes->push_back("Pareto front: omitted, no admissible design has both A_w and min f_J defined.");
    return {};
  }
  auto valid = [&](std::optional<std::size_t> id) {
    return id && *id < rows.size() && std::isfinite(rows[*id].A_w) && std::isfinite(rows[*id].min_fJ);
  };
  std::vector<const Row*> front;
  for (std::size_t id : mk.front)
    if (valid(id)) front.push_back(&rows[id]);
  std::sort(front.begin(), front.end(), [](const Row* a, const Row* b) { return a->A_w < b->A_w; });
  std::vector<const Row*> optimal;
  for (std::size_t id : mk.optimal)
    if (valid(id)) optimal.push_back(&rows[id]);

  double fmax = 0.0;
  for (const Row* r : adm) fmax = std::max(fmax, r->min_fJ);
  const int k = decade(fmax);
  const double scale = std::pow(10.0, k);

  std::ostringstream d;
  d << "# Pareto front data (" << problem_name(results) << "). Columns of every block: id " << fx << " " << fy
    << " (SI units, not scaled).\n";
  d << "# index 0: admissible designs\n";
  for (const Row* r : adm) d << r->id << ' ' << dat(r->A_w) << ' ' << dat(r->min_fJ) << '\n';
  d << "\n\n# index 1: Pareto front (by A_w): id A_w min_fJ\n";
  for (const Row* r : front) d << r->id << ' ' << dat(r->A_w) << ' ' << dat(r->min_fJ) << '\n';
  if (front.empty()) d << "-1 NaN NaN\n";
  // An empty block would merge with the next (gnuplot counts blocks by double blank lines),
  // shifting every later index: an absent mark is one undefined point, never plotted.
  const char* none = "-1 NaN NaN\n";
  d << "\n\n# index 2: optimal set: id A_w min_fJ\n";
  for (const Row* r : optimal) d << r->id << ' ' << dat(r->A_w) << ' ' << dat(r->min_fJ) << '\n';
  if (optimal.empty()) d << none;
  d << "\n\n# index 3: selected: id A_w min_fJ\n";
  if (valid(mk.selected)) d << *mk.selected << ' ' << dat(rows[*mk.selected].A_w) << ' ' << dat(rows[*mk.selected].min_fJ) << '\n';
  else d << none;
  d << "\n\n# index 4: reference: id A_w min_fJ\n";
  if (valid(mk.reference)) d << *mk.reference << ' ' << dat(rows[*mk.reference].A_w) << ' ' << dat(rows[*mk.reference].min_fJ) << '\n';
  else d << none;
  d << "\n\n# index 5: runner-up: id A_w min_fJ\n";
  if (valid(mk.runner_up)) d << *mk.runner_up << ' ' << dat(rows[*mk.runner_up].A_w) << ' ' << dat(rows[*mk.runner_up].min_fJ) << '\n';
  else d << none;
  d << "\n\n# index 6: knee of the front: id A_w min_fJ\n";
  if (valid(knee)) d << *knee << ' ' << dat(rows[*knee].A_w) << ' ' << dat(rows[*knee].min_fJ) << '\n';
  const std::string data = d.str();

  std::string objectives;
  for (const json& o : results.value("objectives", json::array()))
    objectives += (objectives.empty() ? "" : ", ") + o.value("figure", std::string("?")) + " (" + o.value("sense", std::string("?")) + ")";

  auto build = [&](bool zoom) {
    Fig f;
    f.meta.stem = zoom ? "pareto-zoom" : stem;
    f.height = 800;
    f.meta.section = "pareto";
    f.meta.data_files = {datname};
    f.meta.title = zoom ? "Pareto front, zoomed on the front" : "Pareto front: " + fx + " against " + fy;
    f.title = zoom ? "Pareto front (zoom): " + pair : "Pareto front: " + pair;
    f.subtitles = {"problem " + problem_name(results) + ": " + std::to_string(adm.size()) + " admissible designs of " +
                       std::to_string(rows.size()) + " evaluated",
                   model_line(results)};
    if (valid(mk.selected)) f.subtitles.insert(f.subtitles.begin() + 1, "selected #" + std::to_string(*mk.selected) + ": " + design_text(rows[*mk.selected]));
    if (!zoom) f.files = {{datname, data}};
    std::ostringstream b;
    b << "set xlabel " << gq(xlabel) << " noenhanced\n"
      << "set ylabel \"" << yname << " [×10^{" << k << "}, SI]\"\n"
      << "set grid lc rgb '#dddddd'\n"
      << "set key below left Left reverse vertical maxrows 6 width 2 spacing 1.15\n";
    Box box;
    if (zoom) {
      // The marked designs, then the front designs nearest to them in A_w.
      for (const Row* r : optimal) box.add(r->A_w, r->min_fJ);
      for (auto id : {mk.selected, mk.reference, mk.runner_up})
        if (valid(id)) box.add(rows[*id].A_w, rows[*id].min_fJ);
      if (!box.valid())
        for (const Row* r : front) box.add(r->A_w, r->min_fJ);
      Box fb;
      for (const Row* r : front) fb.add(r->A_w, r->min_fJ);
      const double reach = std::max(0.5 * (box.x1 - box.x0), 0.05 * (fb.x1 - fb.x0));
      const double xlo = box.x0 - reach, xhi = box.x1 + reach;
      for (const Row* r : front)
        if (r->A_w >= xlo && r->A_w <= xhi) box.add(r->A_w, r->min_fJ);
      double dx = box.x1 - box.x0, dy = box.y1 - box.y0;
      if (!(dx > 0)) dx = std::max(std::abs(box.x1) * 0.01, 1e-9);
      if (!(dy > 0)) dy = std::max(std::abs(box.y1) * 1e-4, 1e-9);
      box.x0 -= 0.12 * dx;
      box.x1 += 0.30 * dx;
      box.y0 -= 0.2 * dy;
      box.y1 += 0.15 * dy;
      b << "set format x " << tic_format(box.x0, box.x1) << "\nset format y " << tic_format(box.y0 / scale, box.y1 / scale) << "\n";
      b << "set xrange [" << dat(box.x0) << ":" << dat(box.x1) << "]\n"
        << "set yrange [" << dat(box.y0 / scale) << ":" << dat(box.y1 / scale) << "]\n";
    } else {
      Box all;
      for (const Row* r : adm) all.add(r->A_w, r->min_fJ);
      b << "set offsets graph 0.04, graph 0.22, graph 0.08, graph 0.06\n"
        << "set format x " << tic_format(all.x0, all.x1) << "\nset format y " << tic_format(all.y0 / scale, all.y1 / scale) << "\n";
    }
    // Labels only for the marked designs.
    struct Callout {
      const Row* row;
      std::string text;
      const char* colour;
    };
    std::vector<Callout> callouts;
    if (valid(mk.selected)) callouts.push_back({&rows[*mk.selected], "selected #" + std::to_string(*mk.selected), kSelected});
    if (valid(mk.runner_up) && !(mk.reference && *mk.reference == *mk.runner_up))
      callouts.push_back({&rows[*mk.runner_up], "runner-up #" + std::to_string(*mk.runner_up), kRunnerUp});
    if (valid(mk.reference) && !(mk.selected && *mk.selected == *mk.reference))
      callouts.push_back({&rows[*mk.reference], mk.reference_label + " #" + std::to_string(*mk.reference), kReference});
    std::size_t labelled = 0;
    for (const Row* r : optimal) {
      if (mk.selected && r->id == *mk.selected) continue;
      if (labelled++ >= 6) break;
      callouts.push_back({r, "optimal set #" + std::to_string(r->id), kOptimal});
    }
    int tag = 1;
    if (zoom) {
      // Beside each point, the selected and the reference label on opposite sides.
      bool ref_left = false, ref_below = true;
      if (valid(mk.reference) && valid(mk.selected)) {
        ref_left = rows[*mk.reference].A_w < rows[*mk.selected].A_w;
        ref_below = rows[*mk.reference].min_fJ <= rows[*mk.selected].min_fJ;
      }
      const std::string ref_off = std::string("char ") + (ref_left ? "-1.5" : "1.5") + "," + (ref_below ? "-1.3" : "1.3") + (ref_left ? " right" : " left");
      const std::string sel_off = std::string("char ") + (ref_left ? "1.5" : "-1.5") + "," + (ref_below ? "1.3" : "-1.3") + (ref_left ? " left" : " right");
      for (const Callout& c : callouts) {
        if (!box.contains(c.row->A_w, c.row->min_fJ)) continue;
        const std::string off = c.colour == kSelected ? sel_off : c.colour == kReference ? ref_off
                              : c.colour == kRunnerUp ? std::string("char 0,-1.5 center") : std::string("char -1.2,1.1 right");
        b << "set label " << tag++ << " " << gq(c.text) << " at " << dat(c.row->A_w) << "," << dat(c.row->min_fJ / scale)
          << " offset " << off << " tc rgb '" << c.colour << "' font ',11' noenhanced front\n";
      }
    } else {
      // Marked designs are often too close to label beside each point: a column of labels in
      // the emptiest quarter of the plot, each with an arrow to its point.
      Box all;
      for (const Row* r : adm) all.add(r->A_w, r->min_fJ);
      const double w = all.x1 - all.x0 > 0 ? all.x1 - all.x0 : 1.0, hgt = all.y1 - all.y0 > 0 ? all.y1 - all.y0 : 1.0;
      int count[4] = {0, 0, 0, 0};  // bottom-right, top-left, bottom-left, top-right
      for (const Row* r : adm) {
        const double u = (r->A_w - all.x0) / w, v = (r->min_fJ - all.y0) / hgt;
        if (u > 0.55 && v < 0.5) ++count[0];
        if (u < 0.45 && v > 0.5) ++count[1];
        if (u < 0.45 && v < 0.5) ++count[2];
        if (u > 0.55 && v > 0.5) ++count[3];
      }
      const int q = static_cast<int>(std::min_element(count, count + 4) - count);
      const double gx = q == 0 || q == 3 ? 0.70 : 0.06;
      const double gy0 = q == 1 || q == 3 ? 0.92 : 0.06 + 0.075 * static_cast<double>(callouts.size() - 1);
      b << "set style textbox opaque noborder\n";
      for (std::size_t i = 0; i < callouts.size(); ++i) {
        const Callout& c = callouts[i];
        const double gy = gy0 - 0.075 * static_cast<double>(i);
        const int id = tag++;
        b << "set label " << id << " " << gq(c.text) << " at graph " << fmt(gx, 3) << ", graph " << fmt(gy, 3)
          << " left tc rgb '" << c.colour << "' font ',11' noenhanced boxed front\n"
          << "set arrow " << id << " from graph " << fmt(gx < 0.5 ? gx + 0.0075 * static_cast<double>(c.text.size()) : gx - 0.005, 3) << ", graph " << fmt(gy, 3) << " to first "
          << dat(c.row->A_w) << ", first " << dat(c.row->min_fJ / scale) << " lc rgb '" << c.colour
          << "' lw 1 head size screen 0.008,20 back\n";
      }
    }
    b << "plot '" << datname << "' index 0 using 2:($3/" << dat(scale) << ") with points pt 7 ps 0.6 lc rgb '#a8a8a8' title "
      << gq("admissible designs (" + std::to_string(adm.size()) + ")") << " noenhanced";
    if (!front.empty())
      b << ", \\\n  '' index 1 using 2:($3/" << dat(scale) << ") with " << (projection ? "points" : "linespoints") << " pt 7 ps 0.9 lw 2 lc rgb '" << kFront
        << "' title " << gq("Pareto front (" + std::to_string(front.size()) + " designs)") << " noenhanced";
    if (!optimal.empty())
      b << ", \\\n  '' index 2 using 2:($3/" << dat(scale) << ") with points pt 6 ps 2.4 lw 2 lc rgb '" << kOptimal
        << "' title " << gq("optimal set of the selection (" + std::to_string(optimal.size()) + ")") << " noenhanced";
    if (valid(mk.selected))
      b << ", \\\n  '' index 3 using 2:($3/" << dat(scale) << ") with points pt 3 ps 2.8 lw 2.5 lc rgb '" << kSelected
        << "' title " << gq("selected #" + std::to_string(*mk.selected)) << " noenhanced";
    if (valid(mk.runner_up))
      b << ", \\\n  '' index 5 using 2:($3/" << dat(scale) << ") with points pt 8 ps 2.2 lw 2 lc rgb '" << kRunnerUp
        << "' title " << gq("runner-up #" + std::to_string(*mk.runner_up)) << " noenhanced";
    if (valid(knee))
      b << ", \\\n  '' index 6 using 2:($3/" << dat(scale) << ") with points pt 4 ps 3.2 lw 2 lc rgb '#2ca02c' title "
        << gq("knee of the front #" + std::to_string(*knee)) << " noenhanced";
    if (valid(mk.reference))
      b << ", \\\n  '' index 4 using 2:($3/" << dat(scale) << ") with points pt 12 ps 2.6 lw 2 lc rgb '" << kReference
        << "' title " << gq(mk.reference_label + " #" + std::to_string(*mk.reference)) << " noenhanced";
    b << "\n";
    f.body = b.str();
    std::ostringstream c;
    if (zoom) {
      c << "The same data as the Pareto-front figure, zoomed on the selection: the axes span the selected design, the "
           "runner-up, the reference, the optimal set and the front designs nearest to them in A_w; points outside are "
           "not shown.";
    } else {
      c << "Every admissible evaluated design (grey; " << adm.size() << " of " << rows.size()
        << " evaluated) by " << fx << " and " << fy << " (docs/FIGURES.md; the ordinate scaled by 10^"
        << k << "). The Pareto front (blue, non-dominated on the objectives " << objectives
        << (projection ? ") is drawn as points: this is a projection of the " + std::to_string(objs.size()) +
                             "-objective front onto two of its objectives, so a member may look dominated here"
                       : std::string(") is joined by a line"))
        << "; the optimal set of the selection rule (green rings), the selected design (red), the "
           "runner-up (purple triangle) and "
        << mk.reference_label << " (orange diamond) are marked and labelled by design id; no other point is labelled.";
      c << " Marked:";
      if (valid(mk.selected)) c << " selected #" << *mk.selected << " (" << design_text(rows[*mk.selected]) << ");";
      if (valid(mk.runner_up)) c << " runner-up #" << *mk.runner_up << " (" << design_text(rows[*mk.runner_up]) << ");";
      if (valid(knee)) c << " knee #" << *knee << " (" << design_text(rows[*knee]) << ");";
      if (valid(mk.reference)) c << " " << mk.reference_label << " #" << *mk.reference << " (" << design_text(rows[*mk.reference]) << ").";
      if (valid(knee)) c << " The knee of the front (largest sum of normalised objectives, docs/SELECTION.md) is the green square.";
      else if (!knee_note.empty()) c << " The front has " << knee_note << ".";
      if (!front_of.empty()) c << " The front is that of " << front_of << ".";
      std::size_t unsearched = 0;
      for (const Row& r : rows) unsearched += !r.searched;
      if (inadmissible > unsearched)
        c << " " << inadmissible - unsearched << " design(s) that violate the constraints are left out of the grey cloud.";
      if (undefined) c << " " << undefined << " admissible design(s) without min f_J (empty workspace) cannot be drawn.";
      if (valid(mk.reference) && !rows[*mk.reference].admissible && objectives == "A_w (max), min_fJ (max)") {
        const Row& ref = rows[*mk.reference];
        bool dominated = false;
        for (const Row* r : adm)
          dominated = dominated || (r->A_w >= ref.A_w && r->min_fJ >= ref.min_fJ && (r->A_w > ref.A_w || r->min_fJ > ref.min_fJ));
        c << " " << mk.reference_label << " was evaluated only for comparison, not as part of the search, so it cannot be on "
                                          "the front; "
          << (dominated ? "it is dominated by a searched design." : "no searched design dominates it.");
      }
    }
    f.meta.caption = c.str();
    return f;
  };
  if (!first) return {build(false)};
  return {build(false), build(true)};
}

std::vector<Fig> pareto_figures(const json& results, const std::vector<Row>& rows, const Marks& mk,
                                std::vector<std::string>* notes) {
  const std::size_t m = results.value("objectives", json::array()).size();
  if (m != 3) return pareto_pair_figures(results, rows, mk, notes, 0, 1);
  std::vector<Fig> out;
  for (auto [a, b] : {std::pair<std::size_t, std::size_t>{0, 1}, {0, 2}, {1, 2}})
    for (Fig& f : pareto_pair_figures(results, rows, mk, notes, a, b)) out.push_back(std::move(f));
  return out;
}

}  // namespace

// ---- Stage views (public for tests) ---------------------------------------------------

std::vector<std::string> varying_parameters(const json& designs, const std::vector<std::size_t>& ids) {
  std::vector<std::string> out;
  for (const char* p : {"n", "material", "R", "r", "H0"}) {
    std::set<double> values;
    for (std::size_t id : ids)
      if (id < designs.size()) {
        const double v = param(row_of(designs.at(id), id), p);
        if (std::isfinite(v)) values.insert(v);
      }
    if (values.size() > 1) out.push_back(p);
  }
  return out;
}

std::vector<LineView> stage_views(const json& designs, const std::vector<std::size_t>& members) {
  const std::vector<std::string> vary = varying_parameters(designs, members);
  std::vector<std::vector<std::string>> groups;
  if (vary.size() <= 2) {
    if (!vary.empty()) groups.push_back(vary);
  } else {
    // The paper's two views: (n, material) and (R, r); H0 (if it varies) gets its own.
    std::vector<std::string> a, b, c;
    for (const std::string& p : vary) (p == "n" || p == "material" ? a : p == "H0" ? c : b).push_back(p);
    for (auto* g : {&a, &b, &c})
      if (!g->empty()) groups.push_back(*g);
  }
  std::vector<LineView> views;
  for (const auto& g : groups) {
    LineView v;
    for (const char* p : {"n", "R", "r", "H0", "material"})
      if (std::count(g.begin(), g.end(), p)) {
        v.x = p;
        break;
      }
    for (const std::string& p : g)
      if (p != v.x) v.line = p;
    for (const std::string& p : vary)
      if (!std::count(g.begin(), g.end(), p)) v.aggregated_over.push_back(p);
    // Group members by (line value, x value), keeping the best A_w and the best min f_J.
    std::map<double, std::map<double, LinePoint>> table;
    for (std::size_t id : members) {
      if (id >= designs.size()) continue;
      const Row r = row_of(designs.at(id), id);
      const double lv = v.line.empty() ? 0.0 : param(r, v.line);
      const double xv = param(r, v.x);
      if (!std::isfinite(lv) || !std::isfinite(xv)) continue;
      auto& line = table[lv];
      auto it = line.find(xv);
      if (it == line.end()) {
        LinePoint p;
        p.x = xv;
        p.A_w = r.A_w;
        p.A_w_id = id;
        p.min_fJ = r.min_fJ;
        p.min_fJ_id = id;
        p.admissible = r.admissible;
        line.emplace(xv, p);
        continue;
      }
      LinePoint& p = it->second;
      if (p.admissible && !r.admissible) continue;  // admissible designs first
      if (r.admissible && !p.admissible) {
        p.A_w = r.A_w;
        p.A_w_id = id;
        p.min_fJ = r.min_fJ;
        p.min_fJ_id = id;
        p.admissible = true;
        continue;
      }
      if (std::isfinite(r.A_w) && !(p.A_w >= r.A_w)) {
        p.A_w = r.A_w;
        p.A_w_id = id;
      }
      if (std::isfinite(r.min_fJ) && !(p.min_fJ >= r.min_fJ)) {
        p.min_fJ = r.min_fJ;
        p.min_fJ_id = id;
      }
    }
    for (auto& [lv, pts] : table) {
      Line l;
      l.value = v.line.empty() ? kNaN : lv;
      for (auto& [xv, p] : pts) l.points.push_back(p);
      v.lines.push_back(l);
    }
    views.push_back(v);
  }
  return views;
}

namespace {

std::string stem_word(const std::string& p) { return p == "H0" ? "H0" : p; }

std::vector<Fig> stage_figures(const json& results, const std::vector<Row>& rows, const Marks& mk,
                               std::vector<std::string>* notes) {
  std::vector<Fig> figs;
  const json& stages = results.at("stages");
  if (!stages.is_array() || stages.empty()) {
    notes->push_back("Stage figures: omitted, the results have no stages.");
    return figs;
  }
  const bool staged = results.contains("search") && results.at("search").value("method", std::string()) == "staged";
  for (std::size_t si = 0; si < stages.size(); ++si) {
    const json& st = stages.at(si);
    const std::vector<std::size_t> members = ids_of(st.value("members", json::array()));
    const std::string name = st.value("name", "stage " + std::to_string(si + 1));
    const std::vector<LineView> views = stage_views(results.at("designs"), members);
    if (views.empty()) {
      notes->push_back("Stage \"" + name + "\": no parameter varies among its " + std::to_string(members.size()) +
                       " design(s); no line plot.");
      continue;
    }
    const std::optional<std::size_t> stage_sel = id_of(st.value("selected", json()));
    for (const LineView& v : views) {
      const std::string base = "stage" + std::to_string(si + 1) + "-" + stem_word(v.x) + (v.line.empty() ? "" : "-" + stem_word(v.line));
      const std::string datafile = base + ".dat";
      const bool agg = !v.aggregated_over.empty();
      std::set<double> xs;
      double fmax = 0.0;
      std::size_t inadm = 0;
      Box awbox, fjbox;
      std::ostringstream d;
      d << "# " << name << ": " << v.x << " on the abscissa, one block (index) per " << (v.line.empty() ? "(single line)" : v.line) << "\n";
      if (agg) {
        d << "# aggregated over";
        for (const auto& p : v.aggregated_over) d << " " << p;
        d << ": A_w = best A_w, min_fJ = best min_fJ over those (each with the id of its design)\n";
      }
      d << "# columns: x A_w[m*rad] A_w_id min_fJ[SI] min_fJ_id admissible\n";
      for (std::size_t li = 0; li < v.lines.size(); ++li) {
        const Line& l = v.lines[li];
        if (li) d << "\n\n";
        d << "# index " << li << ": " << (v.line.empty() ? std::string("all") : v.line + " = " + fmt(l.value)) << "\n";
        for (const LinePoint& p : l.points) {
          d << dat(p.x) << ' ' << dat(p.A_w) << ' ' << p.A_w_id << ' ' << dat(p.min_fJ) << ' ' << p.min_fJ_id << ' '
            << (p.admissible ? 1 : 0) << '\n';
          xs.insert(p.x);
          awbox.add(p.x, p.A_w);
          fjbox.add(p.x, p.min_fJ);
          if (std::isfinite(p.min_fJ)) fmax = std::max(fmax, p.min_fJ);
          if (!p.admissible) ++inadm;
        }
      }
      // Marks: the stage's selection and the reference, where they are members.
      struct Mark {
        std::size_t id;
        std::string what;
        const char* colour;
        int pt;
      };
      std::vector<Mark> marks;
      if (stage_sel && *stage_sel < rows.size() && std::count(members.begin(), members.end(), *stage_sel))
        marks.push_back({*stage_sel, staged ? "selected in this stage" : "selected", kSelected, 3});
      if (mk.reference && *mk.reference < rows.size() && std::count(members.begin(), members.end(), *mk.reference) &&
          !(stage_sel && *stage_sel == *mk.reference))
        marks.push_back({*mk.reference, mk.reference_label, "#000000", 12});
      const std::size_t mark_index = v.lines.size();
      for (std::size_t mi = 0; mi < marks.size(); ++mi) {
        const Row& r = rows[marks[mi].id];
        d << "\n\n# index " << mark_index + mi << ": " << marks[mi].what << " #" << r.id << ": x A_w id min_fJ id 1\n"
          << dat(param(r, v.x)) << ' ' << dat(r.A_w) << ' ' << r.id << ' ' << dat(r.min_fJ) << ' ' << r.id << " 1\n";
      }
      const std::string data = d.str();
      const int k = decade(fmax);
      const double scale = std::pow(10.0, k);

      for (int which = 0; which < 2; ++which) {  // 0: A_w (Figures 3, 7), 1: min f_J (Figures 4, 8)
        Fig f;
        f.meta.stem = base + (which ? "-minfJ" : "-Aw");
        f.meta.section = "stage" + std::to_string(si + 1);
        f.meta.data_files = {datafile};
        if (which == 0) f.files = {{datafile, data}};
        const std::string fig_name = which ? "min f_J" : "A_w";
        f.meta.title = name + ": " + fig_name + " against " + v.x + (v.line.empty() ? "" : ", one line per " + v.line);
        f.title = (which ? std::string("min f_J") : std::string("A_w")) + " against " + v.x +
                  (v.line.empty() ? "" : ", one line per " + v.line);
        std::string sub1 = "problem " + problem_name(results) + ", " + name + " (" + std::to_string(members.size()) + " designs)";
        if (agg) {
          std::string over;
          for (const auto& p : v.aggregated_over) over += (over.empty() ? "" : ", ") + p;
          sub1 += "; each point: the best " + fig_name + " over " + over;
        } else {
          // The parameters held fixed in this stage.
          const std::vector<std::string> vary = varying_parameters(results.at("designs"), members);
          std::string fixed;
          if (!members.empty() && members.front() < rows.size())
            for (const char* p : {"n", "material", "R", "r", "H0"})
              if (!std::count(vary.begin(), vary.end(), p))
                fixed += (fixed.empty() ? "" : ", ") + std::string(p) + "=" + fmt(param(rows[members.front()], p)) +
                         (is_length(p) ? " m" : "");
          if (!fixed.empty()) sub1 += "; fixed " + fixed;
        }
        f.subtitles = {sub1, model_line(results)};
        std::ostringstream b;
        b << "set xlabel " << gq(param_label(v.x)) << "\n";
        if (which == 0) b << "set ylabel \"A_w, workspace area [m·rad]\"\nset format y " << tic_format(awbox.y0, awbox.y1) << "\n";
        else b << "set ylabel \"min f_J [×10^{" << k << "}, SI]\"\nset format y " << tic_format(fjbox.y0 / scale, fjbox.y1 / scale) << "\n";
        b << "set grid lc rgb '#dddddd'\nset key outside right top Left reverse spacing 1.2\n"
          << "set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06\n";
        if (xs.size() <= 16) {
          b << "set xtics (";
          bool first = true;
          for (double x : xs) {
            b << (first ? "" : ", ") << gq(fmt(is_length(v.x) ? x * 1e3 : x, 5)) << " " << dat(is_length(v.x) ? x * 1e3 : x);
            first = false;
          }
          b << ")\n";
        }
        if (v.x != "material") b << "set format x '%.5g'\n";
        const std::string xcol = is_length(v.x) ? "($1*1000)" : "1";
        b << "plot ";
        const std::string col = which ? "($4/" + dat(scale) + ")" : "2";
        for (std::size_t li = 0; li < v.lines.size(); ++li) {
          const std::string t = v.line.empty() ? std::string(which ? "min f_J" : "A_w") : param_value_text(v.line, v.lines[li].value, rows);
          b << (li ? ", \\\n  " : "") << "'" << datafile << "' index " << li << " using " << xcol << ":" << col << " with linespoints lw 2 pt "
            << kLinePoints[li % 9] << " ps 1.2 lc rgb '" << kLineColours[li % 9] << "' title " << gq(t) << " noenhanced";
        }
        if (inadm)
          for (std::size_t li = 0; li < v.lines.size(); ++li)
            b << ", \\\n  '" << datafile << "' index " << li << " using " << xcol << ":($6 > 0.5 ? NaN : " << (which ? col.substr(1, col.size() - 2) : "$2")
              << ") with points pt 2 ps 2 lw 2 lc rgb 'black' " << (li ? std::string("notitle") : agg ? std::string("title 'no admissible design'") : std::string("title 'not admissible'"));
        for (std::size_t mi = 0; mi < marks.size(); ++mi)
          b << ", \\\n  '" << datafile << "' index " << mark_index + mi << " using " << xcol << ":" << col << " with points pt " << marks[mi].pt
            << " ps 3 lw 2.5 lc rgb '" << marks[mi].colour << "' title "
            << gq(marks[mi].what + ": #" + std::to_string(marks[mi].id)) << " noenhanced";
        b << "\n";
        f.body = b.str();
        std::ostringstream c;
        c << (which ? "Minimum joint stiffness index min f_J over the feasible workspace (SI, scaled by 10^" + std::to_string(k) + ")"
                    : std::string("Workspace area A_w [m·rad]"))
          << " of the designs of " << name << " against " << v.x;
        if (!v.line.empty()) c << ", one line per " << v.line;
        c << (which ? (v.x == "n" ? " (as the paper's Figure 4)" : v.x == "R" ? " (as the paper's Figure 8)" : "")
                    : (v.x == "n" ? " (as the paper's Figure 3)" : v.x == "R" ? " (as the paper's Figure 7)" : ""))
          << ".";
        if (agg) {
          c << " More parameters vary in this " << (staged ? "stage" : "search") << " than one plot can show: each point is the best "
            << fig_name << " over";
          for (const auto& p : v.aggregated_over) c << " " << p;
          c << " (the upper envelope), at that " << v.x << (v.line.empty() ? "" : " and " + v.line)
            << ", among the admissible designs where there are any (a cross marks a point where none is admissible); "
               "the data file names the design behind each point.";
        }
        if (which) c << " Gaps are designs with an empty workspace (min f_J undefined).";
        if (inadm) c << " Crosses mark designs that violate the constraints.";
        for (const Mark& m : marks) c << " Marked: " << m.what << ", #" << m.id << " (" << design_text(rows[m.id]) << ").";
        f.meta.caption = c.str();
        figs.push_back(f);
      }
    }
  }
  return figs;
}

// ---- Design figures: workspace maps ----------------------------------------------------

/// workspace_map over the problem's domain in θ-chunks (for threads and progress).
std::vector<MapRow> chunked_map(const Problem& p, const Spring& s, int ny, int nt, int threads, bool progress,
                                const std::string& what) {
  const Limits& lim = p.limits;
  auto theta_at = [&](int i) { return lim.theta_min + (lim.theta_max - lim.theta_min) * i / nt; };
  const int per = std::max(1, std::min(8, nt / 16));
  std::vector<std::pair<int, int>> chunks;
  for (int c0 = 0; c0 < nt; c0 += per) chunks.emplace_back(c0, std::min(nt, c0 + per));
  const std::size_t col = static_cast<std::size_t>(ny + 1);
  std::vector<MapRow> out(col * static_cast<std::size_t>(nt + 1));
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex mu;
  std::exception_ptr error;
  auto worker = [&]() {
    for (;;) {
      const std::size_t k = next++;
      if (k >= chunks.size()) return;
      try {
        const auto [c0, c1] = chunks[k];
        Limits lc = lim;
        lc.theta_min = theta_at(c0);
        lc.theta_max = theta_at(c1);
        const std::vector<MapRow> part = workspace_map(p.joint, s, lc, p.model.spring, ny, c1 - c0);
        const int keep = c1 == nt ? c1 - c0 + 1 : c1 - c0;
        std::copy(part.begin(), part.begin() + static_cast<std::ptrdiff_t>(col * keep), out.begin() + static_cast<std::ptrdiff_t>(col * c0));
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next = chunks.size();
        return;
      }
      const std::size_t n = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(mu);
        std::fprintf(stderr, "\rspringopt report: workspace map of %s: %3d%% (%zu/%zu theta chunks)", what.c_str(),
                     static_cast<int>(100.0 * n / chunks.size()), n, chunks.size());
        std::fflush(stderr);
      }
    }
  };
  int nthreads = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  nthreads = std::min<int>(nthreads, static_cast<int>(chunks.size()));
  std::vector<std::thread> pool;
  for (int i = 1; i < nthreads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (progress) std::fputs("\n", stderr);
  if (error) std::rethrow_exception(error);
  return out;
}

struct DesignContext {
  std::string role;   ///< "selected" or "reference"
  std::string label;  ///< "selected design" / the reference's label
  const Row* row = nullptr;
};

std::vector<Fig> design_figures(const json& results, const ReportProblem& rp, const DesignContext& dc,
                                const ReportOptions& o, std::vector<std::string>* notes, double* map_s,
                                std::vector<std::pair<std::string, std::string>>* facts) {
  std::vector<Fig> figs;
  const Problem& p = *rp.problem;
  const Row& row = *dc.row;
  const Evaluation recorded = evaluation_from_json(results.at("designs").at(row.id));
  const std::string who = "design #" + std::to_string(row.id) + " (" + dc.label + ")";
  Spring s;
  try {
    s = make_spring(p, recorded.design, rp.source + ": design #" + std::to_string(row.id));
  } catch (const InputError& e) {
    notes->push_back("Figures of " + who + ": omitted, the design does not fit the problem: " + e.what());
    return figs;
  }
  if (s.E != recorded.spring.E || s.G != recorded.spring.G || s.H0 != recorded.spring.H0)
    notes->push_back("For " + who + ", the problem's material data differ from the results (E/G = " + fmt(s.E / 1e9) + "/" +
                     fmt(s.G / 1e9) + " GPa now, " + fmt(recorded.spring.E / 1e9) + "/" + fmt(recorded.spring.G / 1e9) +
                     " GPa recorded); the figures use the problem's.");
  // A cheap consistency check: re-evaluate A_w with the problem's options.
  const Evaluation again = evaluate_design(p, recorded.design, rp.source);
  const double tol = 4.0 * (std::max(0.0, recorded.workspace.A_w_error) + std::max(0.0, again.workspace.A_w_error)) +
                     1e-12 * std::abs(recorded.workspace.A_w);
  const bool agrees = std::abs(again.workspace.A_w - recorded.workspace.A_w) <= tol;
  facts->push_back({dc.label + ": A_w re-evaluated from the problem",
                    fmt(again.workspace.A_w, 8) + " m·rad (recorded " + fmt(recorded.workspace.A_w, 8) + "): " +
                        (agrees ? "agrees" : "DIFFERS: the problem is not the one the results were computed with")});
  if (!agrees)
    notes->push_back("For " + who + ", A_w re-evaluated from the problem (" + fmt(again.workspace.A_w, 8) +
                     ") differs from the recorded value (" + fmt(recorded.workspace.A_w, 8) + ").");

  const Limits& lim = p.limits;
  const int ny = o.map_ny, nt = o.map_ntheta;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<MapRow> map = chunked_map(p, s, ny, nt, o.threads, o.progress, who);
  *map_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::string design_line = dc.label + " #" + std::to_string(row.id) + ": " + design_text(row) + ", " +
                                  material_text(row) + ", H0=" + fmt(s.H0) + " m";
  const std::string grid_line = model_line(results) + "; map " + std::to_string(ny) + " × " + std::to_string(nt) + " cells (y × θ)";
  const double dth = (lim.theta_max - lim.theta_min) / nt, dyy = (lim.y_max - lim.y_min) / ny;
  const std::string mapfile = dc.role + "-map.dat";

  // The map's data file (shared by three figures).
  std::map<Reason, std::size_t> counts;
  double fmin = kNaN, fmax = kNaN, fpos = kNaN, jmin = kNaN, jmax = kNaN;
  std::size_t fzero = 0;
  std::ostringstream d;
  d << "# workspace map of " << who << ", " << design_text(row) << ": " << (nt + 1) << " theta x "
    << (ny + 1) << " y nodes, y fastest; one block per theta\n"
    << "# columns: theta[rad] y[m] dy=y-H0[m] reason_code red green blue f[SI] fJ[SI, NaN if infeasible] T1[N] T2[N]\n"
    << "# reason codes:";
  for (const ReasonStyle& rs : kReasons) d << " " << static_cast<int>(rs.reason) << "=" << to_string(rs.reason);
  d << "\n";
  for (std::size_t i = 0; i < map.size(); ++i) {
    const MapRow& m = map[i];
    if (i && i % static_cast<std::size_t>(ny + 1) == 0) d << "\n";
    const ReasonStyle& rs = style_of(m.reason);
    ++counts[m.reason];
    const bool feas = m.reason == Reason::feasible;
    const double f = m.mech.spring.f;
    const double fj = feas && m.mech.has_joint_stiffness ? m.mech.joint.f : kNaN;
    if (std::isfinite(f)) {
      fmin = std::isnan(fmin) ? f : std::min(fmin, f);
      if (f > 0) fpos = std::isnan(fpos) ? f : std::min(fpos, f);
      else ++fzero;
      fmax = std::isnan(fmax) ? f : std::max(fmax, f);
    }
    if (std::isfinite(fj)) {
      jmin = std::isnan(jmin) ? fj : std::min(jmin, fj);
      jmax = std::isnan(jmax) ? fj : std::max(jmax, fj);
    }
    d << dat(m.pose.theta) << ' ' << dat(m.pose.y) << ' ' << dat(m.pose.y - s.H0) << ' ' << static_cast<int>(m.reason) << ' '
      << rs.r << ' ' << rs.g << ' ' << rs.b << ' ' << dat(f) << ' ' << dat(fj) << ' ' << dat(m.mech.T.x()) << ' '
      << dat(m.mech.T.y()) << '\n';
  }
  const std::string mapdata = d.str();
  const std::size_t nodes = map.size();
  const double domain = (lim.theta_max - lim.theta_min) * (lim.y_max - lim.y_min);
  const double grid_area = domain * static_cast<double>(counts[Reason::feasible]) / static_cast<double>(nodes);
  const std::string range = "set xrange [" + dat(lim.theta_min - dth / 2) + ":" + dat(lim.theta_max + dth / 2) + "]\n";
  const std::string degrees = "set x2label 'θ [°]'\nset link x2 via x*180/pi inverse x*pi/180\nset x2tics 10\nset xtics nomirror\n";

  // 1. The workspace coloured by reason (paper Figure 9).
  {
    Fig f;
    f.meta.stem = dc.role + "-workspace";
    f.meta.section = "design";
    f.meta.data_files = {mapfile};
    f.extra_top = 2.6;
    f.files = {{mapfile, mapdata}};
    f.meta.title = "Workspace of" + who + " in the (θ, y) plane, by the reason of each pose";
    f.title = "Workspace in the (θ, y) plane: feasibility of each pose";
    f.subtitles = {design_line, grid_line};
    std::ostringstream b;
    b << "set xlabel 'θ, bending angle [rad]'\nset ylabel 'y, height of the platform centre [m]'\n" << degrees << range
      << "set yrange [" << dat(lim.y_min - dyy / 2) << ":" << dat(lim.y_max + dyy / 2) << "]\n"
      << "set key outside right top Left reverse spacing 1.3 title 'reason (first violated rule)'\n"
      << "set format y '%.3f'\n";
    if (o.tension_theta >= lim.theta_min && o.tension_theta <= lim.theta_max)
      b << "set arrow 1 from " << dat(o.tension_theta) << ", graph 0 to " << dat(o.tension_theta)
        << ", graph 1 nohead dt 2 lw 2 lc rgb 'black' front\n";
    b << "plot '" << mapfile << "' using 1:2:5:6:7 with rgbimage notitle";
    for (const ReasonStyle& rs : kReasons) {
      const std::size_t c = counts[rs.reason];
      if (!c) continue;
      b << ", \\\n  keyentry with boxes fs solid 1.0 fc rgb '" << rs.colour << "' title "
        << gq(std::string(rs.text) + ": " + std::to_string(c) + " (" + fmt(100.0 * c / nodes, 3) + " %)") << " noenhanced";
    }
    if (o.tension_theta >= lim.theta_min && o.tension_theta <= lim.theta_max)
      b << ", \\\n  keyentry with lines dt 2 lw 2 lc rgb 'black' title " << gq("θ = " + fmt(o.tension_theta) + " rad (tension plot)")
        << " noenhanced";
    b << "\n";
    f.body = b.str();
    f.meta.caption = "Every node of a " + std::to_string(nt + 1) + " × " + std::to_string(ny + 1) +
                     " grid over the problem's (θ, y) domain, evaluated by workspace_map and coloured by the first "
                     "feasibility rule it violates (green: feasible; as the paper's Figure 9). Feasible fraction × domain "
                     "area = " + fmt(grid_area, 5) + " m·rad, against the recorded A_w = " + fmt(row.A_w, 6) + " ± " +
                     fmt(row.A_w_error, 2) + " m·rad of the adaptive integration (the grid count is only a coarse check).";
    figs.push_back(f);
  }

  // 2. Cable tensions over y at one θ (paper Figure 6b/d).
  {
    double th = o.tension_theta;
    if (!(th >= lim.theta_min && th <= lim.theta_max)) {
      notes->push_back("Tension plot: θ = " + fmt(th) + " rad is outside the domain; using " + fmt(0.5 * (lim.theta_min + lim.theta_max)) + " rad.");
      th = 0.5 * (lim.theta_min + lim.theta_max);
    }
    const int N = std::max(11, o.tension_samples);
    std::ostringstream td;
    td << "# cable tensions of " << who << " at theta = " << dat(th) << " rad\n"
       << "# index 0 columns: y[m] T1[N] T2[N] feasible reason_code\n";
    double lo = 0.0, hi = lim.T_max;
    bool clipped = false;
    std::vector<std::pair<double, double>> feasible;
    const double step = (lim.y_max - lim.y_min) / (N - 1);
    for (int i = 0; i < N; ++i) {
      const double y = lim.y_min + (lim.y_max - lim.y_min) * i / (N - 1);
      const PoseMechanics pm = evaluate_pose(p.joint, s, p.model.spring, Pose{y, th}, false);
      const Reason rsn = classify(lim, pm);
      const bool feas = rsn == Reason::feasible;
      td << dat(y) << ' ' << dat(pm.T.x()) << ' ' << dat(pm.T.y()) << ' ' << (feas ? 1 : 0) << ' ' << static_cast<int>(rsn) << '\n';
      for (double t : {pm.T.x(), pm.T.y()})
        if (std::isfinite(t)) {
          lo = std::min(lo, t);
          hi = std::max(hi, t);
        }
      if (feas) {
        if (!feasible.empty() && std::abs(feasible.back().second - (y - step / 2)) < 1e-9 * step + 1e-15) feasible.back().second = y + step / 2;
        else feasible.emplace_back(y - step / 2, y + step / 2);
      }
    }
    td << "\n\n# index 1: feasible y intervals (sample spacing): y_lo y_hi\n";
    for (auto& [a, b2] : feasible) td << dat(std::max(a, lim.y_min)) << ' ' << dat(std::min(b2, lim.y_max)) << '\n';
    const double ylo = std::max(lo, -0.5 * lim.T_max), yhi = std::min(hi, 1.6 * lim.T_max);
    clipped = ylo > lo || yhi < hi;
    const double pad = 0.05 * (yhi - ylo);
    Fig f;
    f.meta.stem = dc.role + "-tensions";
    f.meta.section = "design";
    const std::string tf = dc.role + "-tensions.dat";
    f.meta.data_files = {tf};
    f.files = {{tf, td.str()}};
    f.meta.title = "Cable tensions of" + who + " over y at θ = " + fmt(th) + " rad";
    f.title = "Cable tensions T_1, T_2 over y at θ = " + fmt(th) + " rad (" + fmt(th * 180 / kPi, 3) + "°)";
    f.subtitles = {design_line, model_line(results) + "; " + std::to_string(N) + " samples in y"};
    std::ostringstream b;
    b << "set xlabel 'y, height of the platform centre [m]'\nset ylabel 'cable tension [N]'\n"
      << "set xrange [" << dat(lim.y_min) << ":" << dat(lim.y_max) << "]\n"
      << "set yrange [" << dat(ylo - pad) << ":" << dat(yhi + pad) << "]\n"
      << "set grid lc rgb '#dddddd'\nset format x '%.3f'\nset key below Left reverse maxrows 2 width 3\nset bmargin 7\n"
      << "set style fill transparent solid 0.18 noborder\n"
      << "plot ";
    if (!feasible.empty())
      b << "'" << tf << "' index 1 using (($1+$2)/2):(0):1:2:(" << dat(ylo - pad) << "):(" << dat(yhi + pad)
        << ") with boxxyerror lc rgb '#2ca02c' title 'feasible poses at this θ', \\\n  ";
    b << "'" << tf << "' index 0 using 1:2 with lines lw 2.5 lc rgb '#1f77b4' title 'T_1 (cable 1, A_1 = (−a, 0))', \\\n"
      << "  '' index 0 using 1:3 with lines lw 2.5 lc rgb '#ff7f0e' title 'T_2 (cable 2, A_2 = (a, 0))', \\\n"
      << "  " << dat(lim.T_min) << " with lines dt 2 lw 1.5 lc rgb 'black' title " << gq("T_{min} = " + fmt(lim.T_min) + " N") << ", \\\n"
      << "  " << dat(lim.T_max) << " with lines dt 4 lw 1.5 lc rgb '#d62728' title " << gq("T_{max} = " + fmt(lim.T_max) + " N") << "\n";
    f.body = b.str();
    f.meta.caption = "Tensions T1, T2 [N] of the two cables that balance the spring at θ = " + fmt(th) + " rad, for " +
                     std::to_string(N) + " heights y across the domain (as the paper's Figure 6b/d), with the limits "
                     "T_min and T_max of the problem; shaded: the poses that meet every feasibility rule. Gaps are "
                     "singular poses (tensions undefined)." +
                     (clipped ? " The tension axis is clipped to [−0.5, 1.6] × T_max; the data file has the full values." : "");
    figs.push_back(f);
  }

  // 3. Spring index f over (θ, Δy) (paper Figure 5).
  {
    const bool logf = std::isfinite(fpos) && fmax / fpos > 20.0;
    Fig f;
    f.meta.stem = dc.role + "-spring-index";
    f.meta.section = "design";
    f.meta.data_files = {mapfile};
    f.extra_top = 2.6;
    f.meta.title = "Spring stiffness index f of" + who + " over (θ, Δy)";
    f.title = "Spring stiffness index f over (θ, Δy = y − H_0)";
    f.subtitles = {design_line, grid_line};
    std::ostringstream b;
    b << "set xlabel 'θ, bending angle [rad]'\nset ylabel 'Δy = y − H_0, compression [m]'\n" << degrees << range
      << "set yrange [" << dat(lim.y_min - s.H0 - dyy / 2) << ":" << dat(lim.y_max - s.H0 + dyy / 2) << "]\n"
      << kPalette << "set cblabel 'f = k_t · k_r [SI]" << (logf ? ", log scale" : "") << "' offset char 1.5,0\n" << (logf ? "set logscale cb\n" + log_cbtics(fpos, fmax) : "")
      << "set format y '%.3f'\nset format cb '%.4g'\n"
      << "plot '" << mapfile << "' using 1:3:8 with image notitle\n";
    f.body = b.str();
    f.meta.caption = "Homogenised stiffness index f = k_t·k_r of the spring's stiffness K (eq. 14) at every grid node, "
                     "feasible or not, against θ and the compression Δy = y − H0 (as the paper's Figure 5, drawn as a "
                     "heat map). Range " + human(fmin, 4) + " … " + human(fmax, 4) + " (SI units)" +
                     (logf ? "; logarithmic colour scale" + (fzero ? std::string(", on which the ") + std::to_string(fzero) +
                                                                         " node(s) with f = 0 are blank"
                                                                   : std::string())
                           : std::string()) + ".";
    figs.push_back(f);
  }

  // 4. Joint stiffness index f_J over the workspace.
  {
    Fig f;
    f.meta.stem = dc.role + "-joint-index";
    f.meta.section = "design";
    f.meta.data_files = {mapfile};
    f.extra_top = 2.6;
    f.meta.title = "Joint stiffness index f_J of" + who + " over the workspace";
    f.title = "Joint stiffness index f_J over the feasible workspace";
    f.subtitles = {design_line, grid_line};
    const bool logcb = std::isfinite(jmin) && jmin > 0 && jmax / jmin > 20.0;
    std::ostringstream b;
    b << "set xlabel 'θ, bending angle [rad]'\nset ylabel 'y, height of the platform centre [m]'\n" << degrees << range
      << "set yrange [" << dat(lim.y_min - dyy / 2) << ":" << dat(lim.y_max + dyy / 2) << "]\n"
      << kPalette << "set cblabel 'f_J = k_{Jt} · k_{Jr} [SI]" << (logcb ? ", log scale" : "") << "' offset char 1.5,0\n"
      << (logcb ? "set logscale cb\n" + log_cbtics(jmin, jmax) : "") << "set format y '%.3f'\nset format cb '%.3g'\n"
      << "set key below Left reverse\nset bmargin 6\n";
    const bool pose_ok = std::isfinite(row.fJ_theta) && std::isfinite(row.fJ_y);
    if (counts[Reason::feasible] == 0) {
      b << "set label 'no feasible pose on this grid' at graph 0.5, graph 0.5 center front\n";
      b << "plot '" << mapfile << "' using 1:2:($9) with image notitle, 1/0 notitle\n";
    } else {
      if (pose_ok)
        b << "set label 1 '' at " << dat(row.fJ_theta) << "," << dat(row.fJ_y) << " point pt 6 ps 2.5 lw 2.5 lc rgb '" << kSelected << "' front\n";
      b << "plot '" << mapfile << "' using 1:2:9 with image notitle";
      if (pose_ok)
        b << ", \\\n  keyentry with points pt 6 ps 2.5 lw 2.5 lc rgb '" << kSelected << "' title "
          << gq("pose of the recorded min f_J = " + human(row.min_fJ, 6) + " (θ = " + fmt(row.fJ_theta, 4) + " rad, y = " +
                fmt(row.fJ_y, 4) + " m)") << " noenhanced";
      b << "\n";
    }
    f.body = b.str();
    f.meta.caption = "Homogenised joint stiffness index f_J = k_Jt·k_Jr of the Cartesian stiffness K_J (eqs. 20–23) at the "
                     "feasible grid nodes; infeasible poses are left blank. Grid range " + human(jmin, 4) + " … " +
                     human(jmax, 4) + (logcb ? " (logarithmic colour scale)" : "") +
                     "; the ring marks the pose of the recorded min f_J, which the workspace analysis locates on its "
                     "finer boundary samples.";
    figs.push_back(f);
  }
  return figs;
}

// ---- Manufacturability checks ---------------------------------------------------------

std::vector<Fig> checks_figures(const json& results, const std::vector<Row>& rows, const Marks& mk,
                                std::vector<std::string>* notes) {
  std::vector<std::string> names;
  std::map<std::string, std::map<std::string, std::size_t>> counts;
  std::set<std::string> advisory;
  std::size_t with = 0;
  for (const Row& r : rows) {
    if (r.checks.is_null()) continue;
    ++with;
    for (auto it = r.checks.begin(); it != r.checks.end(); ++it) {
      if (!counts.count(it.key())) names.push_back(it.key());
      std::string st = it.value().is_object() ? it.value().value("status", std::string("unknown")) : "unknown";
      if (st != "pass" && st != "fail" && st != "not_evaluable") st = "other";
      if (it.value().is_object() && it.value().value("advisory", false)) advisory.insert(it.key());
      ++counts[it.key()][st];
    }
  }
  if (!with) {
    notes->push_back("Manufacturability checks: the designs of this results file carry no \"checks\"; the checks figure is omitted.");
    return {};
  }
  std::size_t others = 0;
  for (auto& [n, c] : counts) others += c["other"];
  Fig f;
  f.meta.stem = "checks";
  f.meta.section = "checks";
  f.meta.data_files = {"checks.dat"};
  std::ostringstream d;
  const json* sel = mk.selected && *mk.selected < rows.size() && !rows[*mk.selected].checks.is_null() ? &rows[*mk.selected].checks : nullptr;
  d << "# manufacturability checks over the " << with << " designs that carry them\n"
    << "# columns: check pass fail not_evaluable other total selected_status(0 pass, 1 fail, 2 not_evaluable, 3 other, -1 none) "
       "selected_colour\n";
  const int colours[] = {0x2ca02c, 0xd62728, 0x9a9a9a, 0x9467bd};
  for (const std::string& n : names) {
    auto& c = counts[n];
    int code = -1;
    if (sel && sel->contains(n) && sel->at(n).is_object()) {
      const std::string st = sel->at(n).value("status", std::string());
      code = st == "pass" ? 0 : st == "fail" ? 1 : st == "not_evaluable" ? 2 : 3;
    }
    d << gq(advisory.count(n) ? n + " (advisory)" : n) << ' ' << c["pass"] << ' ' << c["fail"] << ' ' << c["not_evaluable"] << ' '
      << c["other"] << ' ' << c["pass"] + c["fail"] + c["not_evaluable"] + c["other"] << ' ' << code << ' '
      << (code >= 0 ? colours[code] : 0) << '\n';
  }
  f.files = {{"checks.dat", d.str()}};
  f.meta.title = "Manufacturability checks: designs passing each check";
  f.title = "Manufacturability checks: designs passing each check";
  std::string sub = "problem " + problem_name(results) + ": " + std::to_string(with) + " designs with checks";
  if (mk.selected && *mk.selected < rows.size()) sub += "; selected #" + std::to_string(*mk.selected) + ": " + design_text(rows[*mk.selected]);
  f.subtitles = {sub, model_line(results)};
  f.height = 750;
  std::ostringstream b;
  b << "set style data histograms\nset style histogram rowstacked\nset style fill solid 0.85 border rgb '#333333'\n"
    << "set boxwidth 0.7\nset ylabel 'designs [count]'\nset yrange [0:" << dat(1.1 * static_cast<double>(with)) << "]\nset grid y lc rgb '#dddddd'\n"
    << "set xtics rotate by -35 left noenhanced\nset key outside right top Left reverse\nset bmargin 9\n"
    << "plot 'checks.dat' using 2:xtic(1) lc rgb '#2ca02c' title 'pass', '' using 3 lc rgb '#d62728' title 'fail', "
       "'' using 4 lc rgb '#c7c7c7' title 'not evaluable'"
    << (others ? ", '' using 5 lc rgb '#9467bd' title 'other status'" : "");
  if (sel)
    b << ", \\\n  '' using ($0):($7 >= 0 ? $6 + 0.035*" << with << " : NaN):8 with points pt 7 ps 2 lc rgb variable notitle, \\\n"
      << "  keyentry with points pt 7 ps 2 lc rgb '#2ca02c' title 'selected design: pass', \\\n"
      << "  keyentry with points pt 7 ps 2 lc rgb '#d62728' title 'selected design: fail', \\\n"
      << "  keyentry with points pt 7 ps 2 lc rgb '#9a9a9a' title 'selected design: not evaluable'";
  b << "\n";
  f.body = b.str();
  f.meta.caption = "For each manufacturability check, how many of the " + std::to_string(with) +
                   " designs that carry checks pass, fail or cannot be evaluated (not evaluable: data missing, e.g. no "
                   "tensile strength for the material); a failed advisory check is a warning. The dot above each bar "
                   "is the selected design's status; its values, limits and the basis of each check are in the table below.";
  return {f};
}

// ---- HTML ------------------------------------------------------------------------------

using report_html::table;

std::vector<std::string> design_cells(const Row& r) {
  return {std::to_string(r.id), fmt(r.n), fmt(r.material), fmt(r.R), fmt(r.r), fmt(r.H0), human(r.A_w, 6),
          human(r.A_w_error, 2), human(r.A_xy, 5), human(r.min_fJ, 7),
          !r.searched ? "— (not searched)" : !r.admissible_text.empty() ? r.admissible_text : r.admissible ? "yes" : "no"};
}
const std::vector<std::string> kDesignHead = {"id", "n", "material", "R [m]", "r [m]", "H0 [m]", "A_w [m·rad]", "± [m·rad]",
                                              "A_xy [m²]", "min f_J [SI]", "admissible"};

std::string margin_table(const json& results, const json& other, const std::vector<Row>& rows, const Marks& mk) {
  if (!other.is_object() || !other.contains("margin_of_selected") || !mk.selected) return "";
  const json& m = other.at("margin_of_selected");
  std::vector<std::vector<std::string>> body;
  const auto oid = id_of(other);
  // A lexicographic rule's criteria; a front rule's objectives (it has no criteria).
  json by = results.value("selection_rule", json::object()).value("criteria", json::array());
  if (by.empty()) by = results.value("objectives", json::array());
  auto value = [&](const Row& r, const std::string& fig) {
    if (fig == "A_w") return r.A_w;
    if (fig == "min_fJ") return r.min_fJ;
    return num(r.figures, fig.c_str());
  };
  for (const json& c : by) {
    const std::string fig = c.value("figure", std::string("?"));
    const double sel = value(rows[*mk.selected], fig);
    const double oth = oid && *oid < rows.size() ? value(rows[*oid], fig) : kNaN;
    body.push_back({fig + " (" + c.value("sense", std::string("?")) + ")", human(sel, 8), human(oth, 8), human(num(m, fig.c_str()), 4),
                    human(num(m, (fig + "_relative").c_str()), 3),
                    m.contains(fig + "_tied") && m.at(fig + "_tied").is_boolean() ? (m.at(fig + "_tied").get<bool>() ? "tied" : "not tied") : "—"});
  }
  return table({"criterion", "selected", "this design", "margin (selected − this)", "relative", "tie rule"}, body);
}

std::string tie_text(const json& tie) {
  const std::string k = tie.value("kind", std::string("none"));
  if (k == "none") return "exact equality only";
  if (k == "error_estimate") return "within the error estimates (|a − b| ≤ err_a + err_b)";
  if (k == "relative") return "relative tolerance " + fmt(num(tie, "value"));
  if (k == "absolute") return "absolute tolerance " + fmt(num(tie, "value"));
  return k;
}

std::string figure_html(const ReportFigure& f, int number) {
  std::ostringstream s;
  s << "<figure id=\"" << f.stem << "\">\n<a href=\"" << f.stem << ".svg\"><img src=\"" << f.stem << ".png\" alt=\""
    << html(f.title) << "\"></a>\n<figcaption><b>Figure " << number << ".</b> " << html(f.caption) << " <span class=\"files\">Files: <a href=\""
    << f.stem << ".png\">" << f.stem << ".png</a>, <a href=\"" << f.stem << ".svg\">" << f.stem << ".svg</a>, <a href=\"" << f.stem
    << ".gp\">" << f.stem << ".gp</a>";
  for (const auto& d : f.data_files) s << ", <a href=\"" << d << "\">" << d << "</a>";
  s << ".</span></figcaption>\n</figure>\n";
  return s.str();
}

const char* kCss =
    "body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222;line-height:1.4}"
    "h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}"
    "table{border-collapse:collapse;margin:.6em 0;font-size:.9em}th,td{border:1px solid #ccc;padding:.25em .5em;text-align:left}"
    "th{background:#f0f0f0}tr.sel td{background:#fde0e0}tr.ref td{background:#fff0dc}"
    "figure{margin:1.2em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.9em;color:#333}"
    ".files{color:#666}.note{background:#fff6d6;border-left:4px solid #e0b000;padding:.4em .8em;margin:.4em 0}"
    "pre{background:#f6f6f6;padding:.6em;white-space:pre-wrap}code{background:#f3f3f3}";

std::string gnuplot_version(const std::string& gnuplot, const fs::path& dir) {
  const fs::path out = dir / ".gnuplot-version";
  const std::string cmd = shq(gnuplot) + " --version > " + shq(out.string()) + " 2>&1";
  std::string v = std::system(cmd.c_str()) == 0 ? read_text(out) : "unknown";
  fs::remove(out);
  while (!v.empty() && (v.back() == '\n' || v.back() == '\r')) v.pop_back();
  return v;
}

}  // namespace

// ---- Public ---------------------------------------------------------------------------

ReportProblem report_problem(const json& results, const std::optional<std::string>& problem_file) {
  ReportProblem rp;
  rp.source.clear();
  const json& pr = results.at("problem");
  const json doc = pr.is_object() && pr.contains("document") ? pr.at("document") : json();
  if (problem_file) {
    rp.problem = load_problem(*problem_file);  // InputError: the user named this file
    rp.source = *problem_file + " (--problem)";
    if (!doc.is_null() && rp.problem->raw != doc)
      rp.notes.push_back("The --problem document " + *problem_file +
                         " differs from the one recorded in the results; the design figures use --problem.");
    return rp;
  }
  const std::string file = pr.is_object() && pr.contains("file") && pr.at("file").is_string() ? pr.at("file").get<std::string>() : "";
  if (doc.is_null()) {
    rp.notes.push_back("The results hold no problem document (/problem/document): the figures of the selected design are "
                       "omitted. Pass --problem PROBLEM.json.");
    return rp;
  }
  const std::string base = fs::path(file).parent_path().string();
  const std::string where = (file.empty() ? std::string("<results>") : file) + " (the problem recorded in the results)";
  try {
    Problem p = parse_problem(doc, where, base.empty() ? "." : base);
    p.file = file.empty() ? where : file;
    rp.problem = std::move(p);
    rp.source = where;
  } catch (const InputError& e) {
    rp.notes.push_back(std::string("Cannot re-create the problem recorded in the results (catalogue paths are resolved against "
                                   "the folder of /problem/file, \"") + (base.empty() ? "." : base) +
                       "\", from the current directory): " + e.what() +
                       ". The figures of the selected design are omitted; run the report from the folder the "
                       "optimisation ran in, or pass --problem PROBLEM.json.");
  }
  return rp;
}

std::string find_program(const std::string& program) {
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (program.find('/') != std::string::npos) return executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / program;
    if (executable(p)) return p.string();
  }
  return "";
}

ReportOutcome write_report(const json& results, const ReportProblem& rp, const ReportOptions& o, const std::string& dir_name) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(dir_name);
  ReportOutcome out;
  std::vector<Row> rows = rows_of(results.at("designs"));
  for (Row& r : rows) r.admissible_text = admissibility_text(results, results.at("designs").at(r.id));
  {
    std::set<std::size_t> members;
    for (const json& st : results.at("stages"))
      for (std::size_t id : ids_of(st.value("members", json::array()))) members.insert(id);
    for (Row& r : rows) r.searched = members.count(r.id) > 0;
  }
  const Marks mk = marks_of(results);
  for (const std::string& n : rp.notes) out.notes.push_back(n);

  std::vector<Fig> figs;
  for (auto& f : pareto_figures(results, rows, mk, &out.notes)) figs.push_back(std::move(f));
  for (auto& f : stage_figures(results, rows, mk, &out.notes)) figs.push_back(std::move(f));
  std::vector<std::pair<std::string, std::string>> facts;
  if (rp.problem) {
    std::vector<DesignContext> designs;
    if (mk.selected && *mk.selected < rows.size()) designs.push_back({"selected", "selected design", &rows[*mk.selected]});
    else out.notes.push_back("Design figures: the results have no selected design.");
    if (mk.reference && *mk.reference < rows.size() && !(mk.selected && *mk.selected == *mk.reference))
      designs.push_back({"reference", mk.reference_label, &rows[*mk.reference]});
    for (const DesignContext& dc : designs)
      for (auto& f : design_figures(results, rp, dc, o, &out.notes, &out.map_s, &facts)) figs.push_back(std::move(f));
  } else {
    out.notes.push_back("Design figures (workspace, tensions, spring index, joint index): omitted, no problem to re-evaluate "
                        "the selected design in (see above).");
  }
  for (auto& f : checks_figures(results, rows, mk, &out.notes)) figs.push_back(std::move(f));

  // Data, scripts, images.
  for (const Fig& f : figs) {
    for (const auto& [name, text] : f.files) write_text(dir / name, text);
    write_text(dir / (f.meta.stem + ".gp"), script_of(f));
  }
  for (const Fig& f : figs) {
    const std::string warn = run_gnuplot(o.gnuplot, dir, f.meta.stem);
    if (!warn.empty()) out.notes.push_back("gnuplot, " + f.meta.stem + ".gp: " + warn);
    out.figures.push_back(f.meta);
  }
  const std::string gp_version = gnuplot_version(o.gnuplot, dir);

  // index.html
  std::ostringstream h;
  const std::string name = problem_name(results);
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Design review: " << html(name)
    << " (springopt)</title>\n<style>" << kCss << "</style>\n</head>\n<body>\n";
  h << "<h1>Design review of the spring of a cable-driven hybrid joint: " << html(name) << "</h1>\n";
  h << "<p class=\"verdict\"><strong>" << html(verdict(results)) << "</strong></p>\n";
  const json& pr = results.at("problem");
  const json doc = pr.is_object() ? pr.value("document", json::object()) : json::object();
  if (doc.is_object() && doc.contains("description") && doc.at("description").is_string())
    h << "<p>" << html(doc.at("description").get<std::string>()) << "</p>\n";
  std::vector<std::vector<std::string>> info = {
      {"problem", name},
      {"problem file (as recorded)", pr.is_object() ? pr.value("file", std::string("?")) : "?"},
      {"results file", o.results_file.empty() ? "—" : o.results_file},
      {"results written by", "springopt " + results.value("springopt_version", std::string("?"))},
      {"report written by", std::string("springopt ") + SPRINGOPT_VERSION + ", " + gp_version},
      {"model options", model_line(results).substr(7)},
      {"search", results.contains("search") ? results.at("search").value("method", std::string("?")) + " over a " +
                                                   results.at("search").value("space", std::string("?")) + " space (" +
                                                   results.at("search").value("source", std::string("?")) + ")"
                                             : "?"},
      {"designs evaluated", std::to_string(rows.size())},
      {"design figures computed in", rp.problem ? rp.source : "— (no problem)"}};
  for (const auto& [k, v] : facts) info.push_back({k, v});
  h << table({"", ""}, info);
  if (!out.notes.empty()) {
    h << "<h2 id=\"notes\">Notes</h2>\n";
    for (const std::string& n : out.notes) h << "<p class=\"note\">" << html(n) << "</p>\n";
  }

  // Why the designs that are out are out (docs/RESULTS-FORMAT.md, reasons_summary).
  if (results.contains("reasons_summary") && results.at("reasons_summary").is_array() &&
      !results.at("reasons_summary").empty()) {
    h << "<h2 id=\"reasons\">Why designs are out</h2>\n<p>Each rule with the number of designs it puts out (a design "
         "can fail several); every design's own reasons, with its value and limit, are in the results file under "
         "<code>designs[i].reasons</code>.</p>\n";
    std::vector<std::vector<std::string>> body;
    for (const json& r : results.at("reasons_summary"))
      body.push_back({std::to_string(r.value("designs", 0)), r.value("rule", std::string("?")), r.value("kind", std::string("?")),
                      r.value("status", std::string("?"))});
    h << table({"designs", "rule", "kind", "status"}, body);
  }

  // Selection.
  h << "<h2 id=\"selection\">Selection</h2>\n";
  const json rule = results.value("selection_rule", json::object());
  std::vector<std::vector<std::string>> crit;
  int ci = 1;
  for (const json& c : rule.value("criteria", json::array()))
    crit.push_back({std::to_string(ci++), c.value("figure", std::string("?")), c.value("sense", std::string("?")) == "max" ? "larger is better" : "smaller is better",
                    tie_text(c.value("tie", json::object()))});
  h << "<p>Rule: " << html(rule.value("rule", std::string("?"))) << " — the criteria in order; a design stays in the running while it "
       "ties with the leader of each criterion.</p>\n"
    << table({"#", "figure", "sense", "ties"}, crit);
  std::vector<std::vector<std::string>> oc;
  for (const json& ob : results.value("objectives", json::array())) oc.push_back({"objective (Pareto front)", ob.value("figure", std::string("?")) + " " + ob.value("sense", std::string("?"))});
  for (const json& c : results.value("constraints", json::array()))
    oc.push_back({"constraint", c.value("figure", std::string("?")) + " " + c.value("op", std::string("?")) + " " + fmt(num(c, "value"))});
  if (oc.empty() || results.value("constraints", json::array()).empty()) oc.push_back({"constraints", "none"});
  h << table({"", ""}, oc);
  if (mk.selected && *mk.selected < rows.size()) {
    const Row& s = rows[*mk.selected];
    h << "<h3>Selected design</h3>\n<p><b>#" << s.id << ": " << html(design_text(s)) << "</b>"
      << (std::isfinite(s.E) ? ", E/G = " + fmt(s.E / 1e9, 4) + "/" + fmt(s.G / 1e9, 4) + " GPa" : std::string()) << ".</p>\n"
      << table(kDesignHead, {design_cells(s)});
    if (std::isfinite(s.fJ_theta)) h << "<p>min f_J is reached at θ = " << fmt(s.fJ_theta, 5) << " rad, y = " << fmt(s.fJ_y, 5) << " m.</p>\n";
    h << "<p>Explanation of the selection:</p>\n<pre>" << html(results.at("selected").value("explanation", std::string("—"))) << "</pre>\n";
    const std::string sheet = report_html::datasheet_table(results.at("designs").at(s.id));
    if (!sheet.empty()) h << "<h4>Spring data sheet of the selected design</h4>\n" << sheet;
  } else {
    h << "<p class=\"note\">No admissible design: nothing was selected.</p>\n";
  }
  h << "<h3>Optimal set (" << mk.optimal.size() << ")</h3>\n<p>The designs that tie with the leader on every criterion; the first is selected.</p>\n";
  {
    std::vector<std::vector<std::string>> body;
    for (std::size_t id : mk.optimal)
      if (id < rows.size()) body.push_back(design_cells(rows[id]));
    h << table(kDesignHead, body);
  }
  if (mk.runner_up && *mk.runner_up < rows.size()) {
    h << "<h3>Runner-up</h3>\n<p>#" << *mk.runner_up << ": " << html(design_text(rows[*mk.runner_up])) << "</p>\n"
      << table(kDesignHead, {design_cells(rows[*mk.runner_up])}) << "<p>Margins of the selected design over the runner-up:</p>\n"
      << margin_table(results, results.at("runner_up"), rows, mk);
  }
  if (mk.reference && *mk.reference < rows.size()) {
    const json& ref = results.at("reference");
    h << "<h3>Reference: " << html(mk.reference_label) << "</h3>\n<p>#" << *mk.reference << ": " << html(design_text(rows[*mk.reference]))
      << ". In the optimal set: " << (ref.value("in_optimal_set", false) ? "yes" : "no") << "; selected: " << (ref.value("is_selected", false) ? "yes" : "no")
      << "; evaluated in the final stage: " << (ref.value("evaluated_in_final_stage", false) ? "yes" : "no") << ".</p>\n"
      << table(kDesignHead, {design_cells(rows[*mk.reference])}) << "<p>Margins of the selected design over the reference:</p>\n"
      << margin_table(results, ref, rows, mk);
  }

  int number = 1;
  auto section_figs = [&](const std::string& section) {
    for (const ReportFigure& f : out.figures)
      if (f.section == section) h << figure_html(f, number++);
  };
  h << "<h2 id=\"pareto\">Pareto front</h2>\n";
  section_figs("pareto");
  h << report_html::front_table(results);

  // Stages.
  h << "<h2 id=\"stages\">Stages</h2>\n";
  const json& stages = results.at("stages");
  for (std::size_t si = 0; si < stages.size(); ++si) {
    const json& st = stages.at(si);
    const std::vector<std::size_t> members = ids_of(st.value("members", json::array()));
    const std::vector<std::string> vary = varying_parameters(results.at("designs"), members);
    std::string vs;
    for (const auto& v : vary) vs += (vs.empty() ? "" : ", ") + v;
    h << "<h3>" << html(st.value("name", "stage " + std::to_string(si + 1))) << "</h3>\n";
    const auto ssel = id_of(st.value("selected", json()));
    const auto srun = id_of(st.value("runner_up", json()));
    std::string opt;
    for (std::size_t id : ids_of(st.value("optimal_set", json::array()))) opt += (opt.empty() ? "#" : ", #") + std::to_string(id);
    h << table({"", ""}, {{"designs", std::to_string(members.size())},
                          {"varying", vs.empty() ? "none" : vs},
                          {"selected", ssel && *ssel < rows.size() ? "#" + std::to_string(*ssel) + ": " + design_text(rows[*ssel]) : "none"},
                          {"runner-up", srun && *srun < rows.size() ? "#" + std::to_string(*srun) + ": " + design_text(rows[*srun]) : "none"},
                          {"optimal set", opt.empty() ? "none" : opt}});
    h << "<pre>" << html(st.value("explanation", std::string())) << "</pre>\n";
    // Members: all of a small stage, the best 30 by A_w of a large one.
    std::vector<std::size_t> show;
    for (std::size_t id : members)
      if (id < rows.size()) show.push_back(id);
    const std::size_t limit = 60;
    bool cut = false;
    if (show.size() > limit) {
      std::stable_sort(show.begin(), show.end(), [&](std::size_t a, std::size_t b) {
        const double x = rows[a].A_w, y = rows[b].A_w;
        return std::isnan(y) ? !std::isnan(x) : x > y;
      });
      show.resize(30);
      cut = true;
    }
    h << "<details" << (cut ? "" : " open") << "><summary>" << (cut ? "The 30 designs with the largest A_w of " + std::to_string(members.size()) + " (all are in the results file)" : "All " + std::to_string(members.size()) + " designs of the stage")
      << "</summary>\n<table>\n<tr>";
    for (const auto& c : kDesignHead) h << "<th>" << html(c) << "</th>";
    h << "</tr>\n";
    for (std::size_t id : show) {
      const bool is_sel = ssel && *ssel == id, is_ref = mk.reference && *mk.reference == id;
      h << "<tr" << (is_sel ? " class=\"sel\"" : is_ref ? " class=\"ref\"" : "") << ">";
      for (const auto& c : design_cells(rows[id])) h << "<td>" << html(c) << "</td>";
      h << "</tr>\n";
    }
    h << "</table></details>\n";
    section_figs("stage" + std::to_string(si + 1));
  }

  h << "<h2 id=\"design\">The selected design in the joint</h2>\n";
  if (rp.problem) {
    h << "<p>Recomputed from the problem (" << html(rp.source) << ") on a " << o.map_ntheta + 1 << " × " << o.map_ny + 1
      << " grid of (θ, y) nodes.</p>\n";
  } else {
    h << "<p class=\"note\">Not available: no problem to re-evaluate the design in (see Notes). Pass <code>--problem PROBLEM.json</code>.</p>\n";
  }
  section_figs("design");

  h << "<h2 id=\"checks\">Manufacturability checks</h2>\n";
  bool any_checks = false;
  for (const Row& r : rows) any_checks = any_checks || !r.checks.is_null();
  if (!any_checks) {
    h << "<p class=\"note\">The designs in this results file carry no manufacturability checks (no \"checks\" object per "
         "design), so there is no checks figure.</p>\n";
  } else {
    section_figs("checks");
    if (mk.selected && *mk.selected < rows.size() && !rows[*mk.selected].checks.is_null()) {
      std::vector<std::vector<std::string>> body;
      const json& cs = rows[*mk.selected].checks;
      for (auto it = cs.begin(); it != cs.end(); ++it) {
        const json& c = it.value();
        body.push_back({it.key(), human(num(c, "value"), 5), c.value("relation", std::string("")), human(num(c, "limit"), 5),
                        c.is_object() ? c.value("unit", std::string("")) : "", c.is_object() ? c.value("status", std::string("?")) : "?",
                        c.is_object() && c.value("advisory", false) ? "advisory" : "", c.is_object() ? c.value("basis", std::string("")) : ""});
      }
      h << "<h3>Checks of the selected design</h3>\n" << table({"check", "value", "relation", "limit", "unit", "status", "", "basis"}, body);
    } else {
      h << "<p class=\"note\">The selected design carries no checks.</p>\n";
    }
  }

  if (results.contains("nlopt") && results.at("nlopt").is_array()) {
    h << "<h2 id=\"nlopt\">NLopt</h2>\n";
    std::vector<std::vector<std::string>> body;
    for (const json& n : results.at("nlopt")) {
      const json co = n.value("continuous_optimum", json::object());
      body.push_back({std::to_string(n.value("material", 0)), n.value("global_algorithm", std::string()) + " → " + n.value("local_algorithm", std::string()),
                      n.value("global_result_name", std::string()) + " / " + n.value("local_result_name", std::string()),
                      std::to_string(n.value("evaluations", 0)), "n=" + fmt(num(co, "n")) + ", R=" + fmt(num(co, "R")) + ", r=" + fmt(num(co, "r")),
                      fmt(num(co, "objective"))});
    }
    h << table({"material", "algorithms", "results", "evaluations", "continuous optimum", "objective"}, body);
  }

  h << "<h2 id=\"timing\">Timings</h2>\n";
  const json tm = results.value("timing", json::object());
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  h << table({"", ""}, {{"optimisation wall time", human(num(tm, "wall_s"), 4) + " s"},
                        {"evaluations, total", human(num(tm, "evaluation_s_total"), 4) + " s"},
                        {"evaluation, median", human(num(tm, "evaluation_s_median"), 4) + " s"},
                        {"threads", results.contains("search") && results.at("search").contains("threads") ? std::to_string(results.at("search").value("threads", 0)) : "—"},
                        {"report: workspace maps", fmt(out.map_s, 3) + " s"},
                        {"report: total (before this page)", fmt(out.wall_s, 3) + " s"}});
  h << "<h2 id=\"files\">Files</h2>\n<p>Every figure is in this folder as PNG and SVG, with the gnuplot script (<code>.gp</code>) "
       "and the data (<code>.dat</code>) it was drawn from: run <code>gnuplot NAME.gp</code> here to draw it again. "
       "docs/REPORT.md of springopt describes each figure.</p>\n";
  h << "</body>\n</html>\n";
  write_text(dir / "index.html", h.str());
  write_text(dir / kMarker, std::string("springopt report ") + SPRINGOPT_VERSION + "\n");
  return out;
}

ReportOutcome write_report_folder(const json& results, const ReportProblem& rp, const ReportOptions& o, const std::string& dir_name) {
  fs::path dir(dir_name);
  while (dir.has_filename() == false && dir.has_parent_path() && dir != dir.root_path()) dir = dir.parent_path();  // "out/" → "out"
  if (dir.empty() || dir == dir.root_path() || dir.filename() == "." || dir.filename() == "..")
    throw InputError("--out \"" + dir_name + "\": must name a folder to create (not . or .. or /)");
  std::error_code ec;
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) throw InputError("--out \"" + dir_name + "\": the parent folder " + parent.string() + " does not exist");
  if (fs::exists(fs::symlink_status(dir, ec))) {
    if (!fs::is_directory(fs::symlink_status(dir, ec)))
      throw InputError("--out \"" + dir_name + "\": exists and is not a folder");
    if (!fs::is_empty(dir, ec) && !fs::exists(dir / kMarker))
      throw InputError("--out \"" + dir_name + "\": the folder exists and is not a springopt report (no " + kMarker +
                       "); refusing to replace it");
  }
  const std::string pid = std::to_string(::getpid());
  check_output_folder(dir_name);
  const fs::path tmp = temporary_for(dir, true);
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec) || ec)
    throw InputError("--out \"" + dir_name + "\": cannot create the folder " + tmp.string() + ": " + ec.message());
  ReportOutcome out;
  try {
    out = write_report(results, rp, o, tmp.string());
    if (fs::exists(dir)) {
      const fs::path old = dir.string() + ".old-" + pid;
      fs::remove_all(old, ec);
      fs::rename(dir, old);
      try {
        fs::rename(tmp, dir);
      } catch (...) {
        fs::rename(old, dir, ec);
        throw;
      }
      fs::remove_all(old, ec);
    } else {
      fs::rename(tmp, dir);
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return out;
}

}  // namespace springopt
