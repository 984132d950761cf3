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

}  // namespace

std::vector<Fig> stage_figures(const Results& results, const std::vector<Row>& rows, const Marks& mk,
                               std::vector<std::string>* notes) {
  std::vector<Fig> figs;
  const std::vector<StageOutcome>& stages = results.outcome.stages;
  if (stages.empty()) {
    notes->push_back("Stage figures: omitted, the results have no stages.");
    return figs;
  }
  const bool staged = results.study.method() == Method::staged;
  for (std::size_t si = 0; si < stages.size(); ++si) {
    const StageOutcome& st = stages[si];
    const std::vector<std::size_t>& members = st.members;
    const std::string& name = st.name;
    const std::vector<LineView> views = stage_views(rows, members);
    if (views.empty()) {
      notes->push_back("Stage \"" + name + "\": no parameter varies among its " + std::to_string(members.size()) +
                       " design(s); no line plot.");
      continue;
    }
    const std::optional<std::size_t> stage_sel = selected_of(st.selection);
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
          const std::vector<std::string> vary = varying_parameters(rows, members);
          std::string fixed;
          if (!members.empty() && members.front() < rows.size())
            for (const char* p : {"n", "material", "R", "r", "H0"})
              if (!std::count(vary.begin(), vary.end(), p))
                fixed += (fixed.empty() ? "" : ", ") + std::string(p) + "=" + fmt(param(rows[members.front()], p)) +
                         (is_length(p) ? " m" : "");
          if (!fixed.empty()) sub1 += "; fixed " + fixed;
        }
        f.subtitles = {sub1, model_line(results.model)};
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

}  // namespace springopt::report_detail
