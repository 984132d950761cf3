// The report's Pareto-front figures (figures.hpp).
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "figures.hpp"
#include "style.hpp"
#include "springopt/figures.hpp"

namespace springopt::report_detail {
namespace {

// The front figure of objectives `ia` (abscissa) and `ib` (ordinate); with its zoom for the
// first pair. With more than two objectives each figure is a projection of the front: its
// members are drawn as points, not joined, since they need not be non-dominated in the pair.
std::vector<Fig> pareto_pair_figures(const Results& results, const FrontSummary& fs, const std::vector<Row>& all_rows,
                                     const Marks& mk, std::vector<std::string>* notes, std::size_t ia, std::size_t ib) {
  // The default axes are A_w and min_fJ. The plotting code below keeps its field names:
  // A_w is the abscissa, min_fJ the ordinate.
  const std::vector<Objective>& objs = results.study.objectives;
  const std::string fx = objs.size() > ia ? objs[ia].figure.name() : "A_w";
  const std::string fy = objs.size() > ib ? objs[ib].figure.name() : "min_fJ";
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
  const std::optional<std::size_t> knee = fs.knee;
  const std::string& knee_note = fs.knee_note;
  const std::string& front_of = fs.of;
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
  for (const Objective& o : objs) objectives += (objectives.empty() ? "" : ", ") + o.figure.name() + (o.maximise ? " (max)" : " (min)");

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
                   model_line(results.model)};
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

}  // namespace

std::vector<Fig> pareto_figures(const Results& results, const FrontSummary& front, const std::vector<Row>& rows,
                                const Marks& mk, std::vector<std::string>* notes) {
  const std::size_t m = results.study.objectives.size();
  if (m != 3) return pareto_pair_figures(results, front, rows, mk, notes, 0, 1);
  std::vector<Fig> out;
  for (auto [a, b] : {std::pair<std::size_t, std::size_t>{0, 1}, {0, 2}, {1, 2}})
    for (Fig& f : pareto_pair_figures(results, front, rows, mk, notes, a, b)) out.push_back(std::move(f));
  return out;
}


}  // namespace springopt::report_detail
