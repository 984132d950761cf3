// The report's manufacturability-checks figure (figures.hpp).
#include <map>
#include <set>
#include <sstream>

#include "figures.hpp"

namespace springopt::report_detail {

std::vector<Fig> checks_figures(const Results& results, const std::vector<Row>& rows, const Marks& mk,
                                std::vector<std::string>* notes) {
  std::vector<std::string> names;
  std::map<std::string, std::map<std::string, std::size_t>> counts;
  std::set<std::string> advisory;
  std::size_t with = 0;
  for (const Row& r : rows) {
    if (r.checks.empty()) continue;
    ++with;
    for (const CheckResult* c : r.checks) {
      if (!counts.count(c->name)) names.push_back(c->name);
      if (c->advisory) advisory.insert(c->name);
      ++counts[c->name][status_name(c->status)];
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
  const Row* sel = mk.selected && *mk.selected < rows.size() && !rows[*mk.selected].checks.empty() ? &rows[*mk.selected] : nullptr;
  d << "# manufacturability checks over the " << with << " designs that carry them\n"
    << "# columns: check pass fail not_evaluable other total selected_status(0 pass, 1 fail, 2 not_evaluable, 3 other, -1 none) "
       "selected_colour\n";
  const int colours[] = {0x2ca02c, 0xd62728, 0x9a9a9a, 0x9467bd};
  for (const std::string& n : names) {
    auto& c = counts[n];
    int code = -1;
    if (sel)
      for (const CheckResult* c : sel->checks)
        if (c->name == n) code = c->status == CheckResult::Status::pass ? 0 : c->status == CheckResult::Status::fail ? 1 : 2;
    d << gq(advisory.count(n) ? n + " (advisory)" : n) << ' ' << c["pass"] << ' ' << c["fail"] << ' ' << c["not_evaluable"] << ' '
      << c["other"] << ' ' << c["pass"] + c["fail"] + c["not_evaluable"] + c["other"] << ' ' << code << ' '
      << (code >= 0 ? colours[code] : 0) << '\n';
  }
  f.files = {{"checks.dat", d.str()}};
  f.meta.title = "Manufacturability checks: designs passing each check";
  f.title = "Manufacturability checks: designs passing each check";
  std::string sub = "problem " + problem_name(results) + ": " + std::to_string(with) + " designs with checks";
  if (mk.selected && *mk.selected < rows.size()) sub += "; selected #" + std::to_string(*mk.selected) + ": " + design_text(rows[*mk.selected]);
  f.subtitles = {sub, model_line(results.model)};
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

}  // namespace springopt::report_detail
