// The report's stage figures (figures.hpp) and the stage views behind them (report.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "figures.hpp"
#include "style.hpp"

namespace springopt {

using namespace report_detail;

namespace report_detail {

std::vector<std::string> varying_parameters(const std::vector<Row>& rows, const std::vector<std::size_t>& ids) {
  std::vector<std::string> out;
  for (const char* p : {"n", "material", "R", "r", "H0"}) {
    std::set<double> values;
    for (std::size_t id : ids)
      if (id < rows.size()) {
        const double v = param(rows[id], p);
        if (std::isfinite(v)) values.insert(v);
      }
    if (values.size() > 1) out.push_back(p);
  }
  return out;
}

std::vector<LineView> stage_views(const std::vector<Row>& rows, const std::vector<std::size_t>& members) {
  const std::vector<std::string> vary = varying_parameters(rows, members);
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
      if (id >= rows.size()) continue;
      const Row& r = rows[id];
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

}  // namespace report_detail

std::vector<std::string> varying_parameters(const SearchOutcome& out, const std::vector<std::size_t>& ids) {
  return report_detail::varying_parameters(rows_of(out), ids);
}

std::vector<LineView> stage_views(const SearchOutcome& out, const std::vector<std::size_t>& members) {
  return report_detail::stage_views(rows_of(out), members);
}

}  // namespace springopt

namespace springopt::report_detail {
namespace {

std::string stem_word(const std::string& p) { return p == "H0" ? "H0" : p; }

// Marks of a stage view: the stage's selection and the reference, where they are members.
struct StageMark {
  std::size_t id;
  std::string what;
  const char* colour;
  int pt;
};

// One view of one stage, with what its two figures (A_w, min f_J) share: the data file and
// its ranges, the marks, the ordinate's power of ten.
struct StageView {
  StageView(const Results& res, const std::vector<Row>& rs, const StageOutcome& s, const LineView& lv)
      : results(res), rows(rs), st(s), v(lv) {}
  const Results& results;
  const std::vector<Row>& rows;
  const StageOutcome& st;
  const LineView& v;
  std::size_t si = 0;
  bool staged = false, agg = false;
  std::string base, datafile, data;
  std::set<double> xs;
  double fmax = 0.0;
  std::size_t inadm = 0;
  Box awbox, fjbox;
  std::vector<StageMark> marks;
  std::size_t mark_index = 0;
  int k = 0;
  double scale = 1.0;
};

std::vector<StageMark> stage_marks(const StageView& sv, const Marks& mk) {
  const std::vector<std::size_t>& members = sv.st.members;
  const std::optional<std::size_t> stage_sel = selected_of(sv.st.selection);
  std::vector<StageMark> marks;
  if (stage_sel && *stage_sel < sv.rows.size() && std::count(members.begin(), members.end(), *stage_sel))
    marks.push_back({*stage_sel, sv.staged ? "selected in this stage" : "selected", kSelected, 3});
  if (mk.reference && *mk.reference < sv.rows.size() && std::count(members.begin(), members.end(), *mk.reference) &&
      !(stage_sel && *stage_sel == *mk.reference))
    marks.push_back({*mk.reference, mk.reference_label, "#000000", 12});
  return marks;
}

// The view's data file (one block per line, then one per mark), with the ranges and counts it holds.
void stage_data(StageView* sv) {
  const LineView& v = sv->v;
  std::ostringstream d;
  d << "# " << sv->st.name << ": " << v.x << " on the abscissa, one block (index) per " << (v.line.empty() ? "(single line)" : v.line) << "\n";
  if (sv->agg) {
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
      sv->xs.insert(p.x);
      sv->awbox.add(p.x, p.A_w);
      sv->fjbox.add(p.x, p.min_fJ);
      if (std::isfinite(p.min_fJ)) sv->fmax = std::max(sv->fmax, p.min_fJ);
      if (!p.admissible) ++sv->inadm;
    }
  }
  sv->mark_index = v.lines.size();
  for (std::size_t mi = 0; mi < sv->marks.size(); ++mi) {
    const Row& r = sv->rows[sv->marks[mi].id];
    d << "\n\n# index " << sv->mark_index + mi << ": " << sv->marks[mi].what << " #" << r.id << ": x A_w id min_fJ id 1\n"
      << dat(param(r, v.x)) << ' ' << dat(r.A_w) << ' ' << r.id << ' ' << dat(r.min_fJ) << ' ' << r.id << " 1\n";
  }
  sv->data = d.str();
  sv->k = decade(sv->fmax);
  sv->scale = std::pow(10.0, sv->k);
}

// "problem P, STAGE (N designs)" and what each point is: the best over the aggregated
// parameters, or the parameters held fixed.
std::string stage_subtitle(const StageView& sv, const std::string& fig_name) {
  const std::vector<std::size_t>& members = sv.st.members;
  std::string sub1 = "problem " + problem_name(sv.results) + ", " + sv.st.name + " (" + std::to_string(members.size()) + " designs)";
  if (sv.agg) {
    std::string over;
    for (const auto& p : sv.v.aggregated_over) over += (over.empty() ? "" : ", ") + p;
    return sub1 + "; each point: the best " + fig_name + " over " + over;
  }
  const std::vector<std::string> vary = varying_parameters(sv.rows, members);
  std::string fixed;
  if (!members.empty() && members.front() < sv.rows.size())
    for (const char* p : {"n", "material", "R", "r", "H0"})
      if (!std::count(vary.begin(), vary.end(), p))
        fixed += (fixed.empty() ? "" : ", ") + std::string(p) + "=" + fmt(param(sv.rows[members.front()], p)) + (is_length(p) ? " m" : "");
  return fixed.empty() ? sub1 : sub1 + "; fixed " + fixed;
}

// The settings and the plot command of figure `which` (0: A_w, 1: min f_J) of a view.
std::string stage_body(const StageView& sv, int which) {
  const LineView& v = sv.v;
  std::ostringstream b;
  b << "set xlabel " << gq(param_label(v.x)) << "\n";
  if (which == 0) b << "set ylabel \"A_w, workspace area [m·rad]\"\nset format y " << tic_format(sv.awbox.y0, sv.awbox.y1) << "\n";
  else b << "set ylabel \"min f_J [×10^{" << sv.k << "}, SI]\"\nset format y " << tic_format(sv.fjbox.y0 / sv.scale, sv.fjbox.y1 / sv.scale) << "\n";
  b << "set grid lc rgb '#dddddd'\nset key outside right top Left reverse spacing 1.2\n"
    << "set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06\n";
  if (sv.xs.size() <= 16) {
    b << "set xtics (";
    bool first = true;
    for (double x : sv.xs) {
      b << (first ? "" : ", ") << gq(fmt(is_length(v.x) ? x * 1e3 : x, 5)) << " " << dat(is_length(v.x) ? x * 1e3 : x);
      first = false;
    }
    b << ")\n";
  }
  if (v.x != "material") b << "set format x '%.5g'\n";
  const std::string xcol = is_length(v.x) ? "($1*1000)" : "1";
  b << "plot ";
  const std::string col = which ? "($4/" + dat(sv.scale) + ")" : "2";
  for (std::size_t li = 0; li < v.lines.size(); ++li) {
    const std::string t = v.line.empty() ? std::string(which ? "min f_J" : "A_w") : param_value_text(v.line, v.lines[li].value, sv.rows);
    b << (li ? ", \\\n  " : "") << "'" << sv.datafile << "' index " << li << " using " << xcol << ":" << col << " with linespoints lw 2 pt "
      << kLinePoints[li % 9] << " ps 1.2 lc rgb '" << kLineColours[li % 9] << "' title " << gq(t) << " noenhanced";
  }
  if (sv.inadm)
    for (std::size_t li = 0; li < v.lines.size(); ++li)
      b << ", \\\n  '" << sv.datafile << "' index " << li << " using " << xcol << ":($6 > 0.5 ? NaN : " << (which ? col.substr(1, col.size() - 2) : "$2")
        << ") with points pt 2 ps 2 lw 2 lc rgb 'black' " << (li ? std::string("notitle") : sv.agg ? std::string("title 'no admissible design'") : std::string("title 'not admissible'"));
  for (std::size_t mi = 0; mi < sv.marks.size(); ++mi)
    b << ", \\\n  '" << sv.datafile << "' index " << sv.mark_index + mi << " using " << xcol << ":" << col << " with points pt " << sv.marks[mi].pt
      << " ps 3 lw 2.5 lc rgb '" << sv.marks[mi].colour << "' title " << gq(sv.marks[mi].what + ": #" + std::to_string(sv.marks[mi].id)) << " noenhanced";
  b << "\n";
  return b.str();
}

std::string stage_caption(const StageView& sv, int which, const std::string& fig_name) {
  const LineView& v = sv.v;
  std::ostringstream c;
  c << (which ? "Minimum joint stiffness index min f_J over the feasible workspace (SI, scaled by 10^" + std::to_string(sv.k) + ")"
              : std::string("Workspace area A_w [m·rad]"))
    << " of the designs of " << sv.st.name << " against " << v.x;
  if (!v.line.empty()) c << ", one line per " << v.line;
  c << (which ? (v.x == "n" ? " (as the paper's Figure 4)" : v.x == "R" ? " (as the paper's Figure 8)" : "")
              : (v.x == "n" ? " (as the paper's Figure 3)" : v.x == "R" ? " (as the paper's Figure 7)" : ""))
    << ".";
  if (sv.agg) {
    c << " More parameters vary in this " << (sv.staged ? "stage" : "search") << " than one plot can show: each point is the best "
      << fig_name << " over";
    for (const auto& p : v.aggregated_over) c << " " << p;
    c << " (the upper envelope), at that " << v.x << (v.line.empty() ? "" : " and " + v.line)
      << ", among the admissible designs where there are any (a cross marks a point where none is admissible); "
         "the data file names the design behind each point.";
  }
  if (which) c << " Gaps are designs with an empty workspace (min f_J undefined).";
  if (sv.inadm) c << " Crosses mark designs that violate the constraints.";
  for (const StageMark& m : sv.marks) c << " Marked: " << m.what << ", #" << m.id << " (" << design_text(sv.rows[m.id]) << ").";
  return c.str();
}

Fig stage_figure(const StageView& sv, int which) {
  const LineView& v = sv.v;
  Fig f;
  f.meta.stem = sv.base + (which ? "-minfJ" : "-Aw");
  f.meta.section = "stage" + std::to_string(sv.si + 1);
  f.meta.data_files = {sv.datafile};
  if (which == 0) f.files = {{sv.datafile, sv.data}};
  const std::string fig_name = which ? "min f_J" : "A_w";
  f.meta.title = sv.st.name + ": " + fig_name + " against " + v.x + (v.line.empty() ? "" : ", one line per " + v.line);
  f.title = (which ? std::string("min f_J") : std::string("A_w")) + " against " + v.x + (v.line.empty() ? "" : ", one line per " + v.line);
  f.subtitles = {stage_subtitle(sv, fig_name), model_line(sv.results.model)};
  f.body = stage_body(sv, which);
  f.meta.caption = stage_caption(sv, which, fig_name);
  return f;
}

}  // namespace

std::vector<Fig> stage_figures(const Results& results, const std::vector<Row>& rows, const Marks& mk,
                               std::vector<std::string>* notes) {
  std::vector<Fig> figs;
  const std::vector<StageOutcome>& stages = results.outcome.stages;
  if (stages.empty()) {
    notes->push_back("Stage figures: omitted, the results have no stages.");
    return figs;
  }
  for (std::size_t si = 0; si < stages.size(); ++si) {
    const StageOutcome& st = stages[si];
    const std::vector<LineView> views = stage_views(rows, st.members);
    if (views.empty()) {
      notes->push_back("Stage \"" + st.name + "\": no parameter varies among its " + std::to_string(st.members.size()) +
                       " design(s); no line plot.");
      continue;
    }
    for (const LineView& v : views) {
      StageView sv(results, rows, st, v);
      sv.si = si;
      sv.staged = results.study.method() == Method::staged;
      sv.agg = !v.aggregated_over.empty();
      sv.base = "stage" + std::to_string(si + 1) + "-" + stem_word(v.x) + (v.line.empty() ? "" : "-" + stem_word(v.line));
      sv.datafile = sv.base + ".dat";
      sv.marks = stage_marks(sv, mk);
      stage_data(&sv);
      for (int which = 0; which < 2; ++which) figs.push_back(stage_figure(sv, which));  // 0: A_w (Figures 3, 7), 1: min f_J (4, 8)
    }
  }
  return figs;
}

}  // namespace springopt::report_detail
