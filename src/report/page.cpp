// The report's HTML page (write_report, report.hpp): runs the figure writers of
// figures.hpp, gnuplot on each figure, and writes index.html around the figures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

#include "figures.hpp"
#include "folder.hpp"
#include "front_table.hpp"
#include "gnuplot.hpp"
#include "html.hpp"
#include "springopt/valid.hpp"
#include "review.hpp"
#include "springopt/datasheet.hpp"
#include "springopt/enum_names.hpp"
#include "springopt/front_selection.hpp"
#include "springopt/verdict.hpp"

namespace springopt {

using namespace report_detail;

namespace {

using report_html::table;

std::vector<std::string> design_cells(const Row& r) {
  return {std::to_string(r.id), fmt(r.n), fmt(r.material), fmt(r.R), fmt(r.r), fmt(r.H0), human(r.A_w, 6),
          human(r.A_w_error, 2), human(r.A_xy, 5), human(r.min_fJ, 7),
          !r.searched ? "— (not searched)" : !r.admissible_text.empty() ? r.admissible_text : r.admissible ? "yes" : "no"};
}
const std::vector<std::string> kDesignHead = {"id", "n", "material", "R [m]", "r [m]", "H0 [m]", "A_w [m·rad]", "± [m·rad]",
                                              "A_xy [m²]", "min f_J [SI]", "admissible"};

// The margins of the selected design over design `other` (margins(), results.hpp) on each
// criterion of a lexicographic rule, or on each objective of a front rule (it has none).
std::string margin_table(const Results& r, std::size_t other, const std::vector<Row>& rows, const Marks& mk) {
  if (!mk.selected || *mk.selected >= rows.size() || other >= rows.size()) return "";
  const std::vector<FigureMargin> m = margins(r.study, *rows[*mk.selected].e, *rows[other].e);
  std::vector<std::pair<std::string, bool>> by;  // figure, maximise
  for (const Criterion& c : r.study.selection.criteria) by.push_back({c.figure.name(), c.maximise});
  if (by.empty())
    for (const Objective& o : r.study.objectives) by.push_back({o.figure.name(), o.maximise});
  std::vector<std::vector<std::string>> body;
  for (const auto& [fig, max] : by) {
    // The last margin of the figure (the results file keeps one per figure name: the last).
    const auto it = std::find_if(m.rbegin(), m.rend(), [&, fig = fig](const FigureMargin& f) { return f.figure == fig; });
    const bool found = it != m.rend();
    body.push_back({fig + (max ? " (max)" : " (min)"), human(row_figure(rows[*mk.selected], fig), 8), human(row_figure(rows[other], fig), 8),
                    human(found ? it->difference : kNaN, 4), human(found ? it->relative : kNaN, 3),
                    found ? (it->tied ? "tied" : "not tied") : "—"});
  }
  return table({"criterion", "selected", "this design", "margin (selected − this)", "relative", "tie rule"}, body);
}

std::string tie_text(const TieRule& tie) {
  switch (tie.kind) {
    case TieRule::Kind::none: return "exact equality only";
    case TieRule::Kind::error_estimate: return "within the error estimates (|a − b| ≤ err_a + err_b)";
    case TieRule::Kind::relative: return "relative tolerance " + fmt(tie.value);
    case TieRule::Kind::absolute: return "absolute tolerance " + fmt(tie.value);
    default: return io::name_of(io::kTieKinds, tie.kind);
  }
}

// What a results file's "constraints" entry shows: "FIGURE OP VALUE". A constraint on a
// maker's check has no figure, operator or value there, so it reads "? ? NaN" (as the report
// has always shown it).
std::string constraint_text(const FigureConstraint& c) {
  if (!c.check.empty())  // a maker's check that must pass (docs/MANUFACTURABILITY.md)
    return "check " + c.check + " passes (" + (c.is_default ? "a default constraint, " : "") + c.source + ")";
  return c.figure.name() + (c.at_least ? " >= " : " <= ") + fmt(c.value);
}

// The data sheet of each design that has one in the results file (the rows in full detail),
// computed as the writer computes it: datasheet() in the problem. None without a problem.
std::vector<std::optional<Datasheet>> datasheets_of(const Results& r) {
  std::vector<std::optional<Datasheet>> sheets(r.outcome.evaluations.size());
  if (!r.problem) return sheets;
  for (std::size_t i = 0; i < sheets.size(); ++i)
    if (i >= r.compact.size() || !r.compact[i]) sheets[i] = datasheet(*r.problem, r.outcome.evaluations[i]);
  return sheets;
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

// The page's model: the results' rows (with their verdict texts and whether a stage searched
// them), the marked designs, the front and the data sheets, as index.html and review.html use them.
struct Page {
  const Results& results;
  const DesignFigureData& dd;
  const ReportOptions& o;
  std::vector<Row> rows;
  Marks mk;
  FrontSummary front;
  std::vector<std::optional<Datasheet>> sheets;
};

Page page_of(const Results& results, const DesignFigureData& dd, const ReportOptions& o) {
  const SearchOutcome& outcome = results.outcome;
  std::vector<Row> rows = rows_of(outcome);
  for (Row& r : rows) r.admissible_text = admissibility_text(results, r.id);
  {
    std::set<std::size_t> members;
    for (const StageOutcome& st : outcome.stages) members.insert(st.members.begin(), st.members.end());
    for (Row& r : rows) r.searched = members.count(r.id) > 0;
  }
  const std::optional<std::size_t> ref_id = results.reference ? std::optional<std::size_t>(results.reference->id) : std::nullopt;
  Marks mk = marks_of(outcome, ref_id, results.study.reference_label);
  return Page{results, dd, o, std::move(rows), std::move(mk), front_summary(results.study, outcome), datasheets_of(results)};
}

// The figures of every section, in the page's order; what is left out goes to out->notes.
std::vector<Fig> figures_of(const Page& pg, ReportOutcome* out_ptr) {
  ReportOutcome& out = *out_ptr;
  const DesignFigureData& dd = pg.dd;
  const FrontSummary& front = pg.front;
  const Results& results = pg.results;
  const std::vector<Row>& rows = pg.rows;
  const Marks& mk = pg.mk;
  std::vector<Fig> figs;
  for (auto& f : pareto_figures(results, front, rows, mk, &out.notes)) figs.push_back(std::move(f));
  for (auto& f : stage_figures(results, rows, mk, &out.notes)) figs.push_back(std::move(f));
  if (dd.problem_source) {
    struct Drawn {
      DesignContext dc;
      const std::optional<DesignMaps>* maps;
    };
    std::vector<Drawn> designs;
    if (mk.selected && *mk.selected < rows.size()) designs.push_back({{"selected", "selected design", &rows[*mk.selected]}, &dd.selected});
    else out.notes.push_back("Design figures: the results have no selected design.");
    if (mk.reference && *mk.reference < rows.size() && !(mk.selected && *mk.selected == *mk.reference))
      designs.push_back({{"reference", mk.reference_label, &rows[*mk.reference]}, &dd.reference});
    for (const Drawn& d : designs) {
      if (!*d.maps) {
        out.notes.push_back("Figures of design #" + std::to_string(d.dc.row->id) + " (" + d.dc.label +
                            "): omitted, its maps were not computed (design_maps).");
        continue;
      }
      out.map_s += (*d.maps)->map_s;
      for (auto& f : design_figures(results, **d.maps, d.dc, &out.notes)) figs.push_back(std::move(f));
    }
  } else {
    out.notes.push_back("Design figures (workspace, tensions, spring index, joint index): omitted, no problem to re-evaluate "
                        "the selected design in (see above).");
  }
  for (auto& f : checks_figures(results, rows, mk, &out.notes)) figs.push_back(std::move(f));
  return figs;

}

// Numbers the figures of the page in the order the sections show them.
struct FigureNumbers {
  const std::vector<ReportFigure>& figures;
  int number = 1;
  std::string section(const std::string& name) {
    std::string h;
    for (const ReportFigure& f : figures)
      if (f.section == name) h += figure_html(f, number++);
    return h;
  }
};

// The title, verdict, the run's table and the notes.
std::string head_html(const Page& pg, const ReportOutcome& out, const std::string& gp_version) {
  const DesignFigureData& dd = pg.dd;
  const ReportOptions& o = pg.o;
  const Results& results = pg.results;
  const SearchOutcome& outcome = results.outcome;
  const SearchSpec& study = results.study;
  const std::vector<Row>& rows = pg.rows;
  std::ostringstream h;
  const std::string name = problem_name(results);
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Design review: " << html(name)
    << " (springopt)</title>\n<style>" << kCss << "</style>\n</head>\n<body>\n";
  h << "<h1>Design review of the spring of a cable-driven hybrid joint: " << html(name) << "</h1>\n";
  h << "<p>Interactive review (click any design for its data sheet, reasons and workspace map; filters; comparison): "
       "<a href=\"review.html\">review.html</a>.</p>\n";
  h << "<p class=\"verdict\"><strong>" << html(verdict(results)) << "</strong></p>\n";
  if (results.problem && !results.problem->description.empty()) h << "<p>" << html(results.problem->description) << "</p>\n";
  std::vector<std::vector<std::string>> info = {
      {"problem", name},
      {"problem file (as recorded)", results.recorded.file},
      {"results file", o.results_file.empty() ? "—" : o.results_file},
      {"results written by", "springopt " + results.version},
      {"report written by", std::string("springopt ") + SPRINGOPT_VERSION + ", " + gp_version},
      {"model options", model_line(results.model).substr(7)},
      {"search", std::string(io::name_of(io::kMethods, study.method())) + " over a " + io::name_of(io::kSpaceKinds, study.kind) +
                     " space (" + study.space_source + ")"},
      {"designs evaluated", std::to_string(rows.size())},
      {"design figures computed in", dd.problem_source ? *dd.problem_source : "— (no problem)"}};
  h << table({"", ""}, info);
  if (!out.notes.empty()) {
    h << "<h2 id=\"notes\">Notes</h2>\n";
    for (const std::string& n : out.notes) h << "<p class=\"note\">" << html(n) << "</p>\n";
  }

  // Why the designs that are out are out (docs/RESULTS-FORMAT.md, reasons_summary).
  const std::vector<ReasonCount> reasons = reason_counts(study, outcome);
  if (!reasons.empty()) {
    h << "<h2 id=\"reasons\">Why designs are out</h2>\n<p>Each rule with the number of designs it puts out (a design "
         "can fail several); every design's own reasons, with its value and limit, are in the results file under "
         "<code>designs[i].reasons</code>.</p>\n";
    std::vector<std::vector<std::string>> body;
    for (const ReasonCount& r : reasons) body.push_back({std::to_string(r.designs), r.rule, r.kind, r.status});
    h << table({"designs", "rule", "kind", "status"}, body);
  }

  return h.str();
}

// Why designs are out, the selection rule, the selected design, the optimal set, runner-up, reference.
std::string selection_html(const Page& pg) {
  const std::vector<std::optional<Datasheet>>& sheets = pg.sheets;
  const Results& results = pg.results;
  const SearchOutcome& outcome = results.outcome;
  const SearchSpec& study = results.study;
  const std::vector<Row>& rows = pg.rows;
  const Marks& mk = pg.mk;
  std::ostringstream h;
  // Selection.
  h << "<h2 id=\"selection\">Selection</h2>\n";
  std::vector<std::vector<std::string>> crit;
  int ci = 1;
  for (const Criterion& c : study.selection.criteria)
    crit.push_back({std::to_string(ci++), c.figure.name(), c.maximise ? "larger is better" : "smaller is better", tie_text(c.tie)});
  h << "<p>Rule: " << html(io::name_of(io::kSelectionKinds, study.selection.kind)) << " — the criteria in order; a design stays in the running while it "
       "ties with the leader of each criterion.</p>\n"
    << table({"#", "figure", "sense", "ties"}, crit);
  std::vector<std::vector<std::string>> oc;
  for (const Objective& ob : study.objectives) oc.push_back({"objective (Pareto front)", ob.figure.name() + (ob.maximise ? " max" : " min")});
  for (const FigureConstraint& c : study.constraints) oc.push_back({"constraint", constraint_text(c)});
  if (oc.empty() || study.constraints.empty()) oc.push_back({"constraints", "none"});
  h << table({"", ""}, oc);
  if (mk.selected && *mk.selected < rows.size()) {
    const Row& s = rows[*mk.selected];
    h << "<h3>Selected design</h3>\n<p><b>#" << s.id << ": " << html(design_text(s)) << "</b>"
      << (std::isfinite(s.E) ? ", E/G = " + fmt(s.E / 1e9, 4) + "/" + fmt(s.G / 1e9, 4) + " GPa" : std::string()) << ".</p>\n"
      << table(kDesignHead, {design_cells(s)});
    if (std::isfinite(s.fJ_theta)) h << "<p>min f_J is reached at θ = " << fmt(s.fJ_theta, 5) << " rad, y = " << fmt(s.fJ_y, 5) << " m.</p>\n";
    h << "<p>Explanation of the selection:</p>\n<pre>" << html(outcome.explanation) << "</pre>\n";
    if (sheets[s.id]) h << "<h4>Spring data sheet of the selected design</h4>\n" << report_html::datasheet_table(*sheets[s.id]);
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
      << margin_table(results, *mk.runner_up, rows, mk);
  }
  if (mk.reference && *mk.reference < rows.size()) {
    const ReferenceReport& ref = *results.reference;
    h << "<h3>Reference: " << html(mk.reference_label) << "</h3>\n<p>#" << *mk.reference << ": " << html(design_text(rows[*mk.reference]))
      << ". In the optimal set: " << (ref.in_optimal_set ? "yes" : "no") << "; selected: " << (ref.is_selected ? "yes" : "no")
      << "; evaluated in the final stage: " << (ref.evaluated_in_final_stage ? "yes" : "no") << ".</p>\n"
      << table(kDesignHead, {design_cells(rows[*mk.reference])}) << "<p>Margins of the selected design over the reference:</p>\n"
      << margin_table(results, *mk.reference, rows, mk);
  }

  return h.str();
}

// Each stage's summary, members and figures.
std::string stages_html(const Page& pg, FigureNumbers* numbers) {
  const Results& results = pg.results;
  const SearchOutcome& outcome = results.outcome;
  const std::vector<Row>& rows = pg.rows;
  const Marks& mk = pg.mk;
  std::ostringstream h;
  // Stages.
  h << "<h2 id=\"stages\">Stages</h2>\n";
  for (std::size_t si = 0; si < outcome.stages.size(); ++si) {
    const StageOutcome& st = outcome.stages[si];
    const std::vector<std::size_t>& members = st.members;
    const std::vector<std::string> vary = varying_parameters(rows, members);
    std::string vs;
    for (const auto& v : vary) vs += (vs.empty() ? "" : ", ") + v;
    h << "<h3>" << html(st.name) << "</h3>\n";
    const std::optional<std::size_t> ssel = selected_of(st.selection);
    const auto srun = st.selection.runner_up;
    std::string opt;
    for (std::size_t id : st.selection.optimal_set) opt += (opt.empty() ? "#" : ", #") + std::to_string(id);
    h << table({"", ""}, {{"designs", std::to_string(members.size())},
                          {"varying", vs.empty() ? "none" : vs},
                          {"selected", ssel && *ssel < rows.size() ? "#" + std::to_string(*ssel) + ": " + design_text(rows[*ssel]) : "none"},
                          {"runner-up", srun && *srun < rows.size() ? "#" + std::to_string(*srun) + ": " + design_text(rows[*srun]) : "none"},
                          {"optimal set", opt.empty() ? "none" : opt}});
    h << "<pre>" << html(st.selection.explanation) << "</pre>\n";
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
    h << numbers->section("stage" + std::to_string(si + 1));
  }

  return h.str();
}

// The selected design in the joint and the manufacturability checks.
std::string design_and_checks_html(const Page& pg, FigureNumbers* numbers) {
  const DesignFigureData& dd = pg.dd;
  const std::vector<Row>& rows = pg.rows;
  const Marks& mk = pg.mk;
  std::ostringstream h;
  h << "<h2 id=\"design\">The selected design in the joint</h2>\n";
  if (dd.problem_source) {
    h << "<p>Recomputed from the problem (" << html(*dd.problem_source) << ") on a " << dd.ntheta + 1 << " × " << dd.ny + 1
      << " grid of (θ, y) nodes.</p>\n";
  } else {
    h << "<p class=\"note\">Not available: no problem to re-evaluate the design in (see Notes). Pass <code>--problem PROBLEM.json</code>.</p>\n";
  }
  h << numbers->section("design");

  h << "<h2 id=\"checks\">Manufacturability checks</h2>\n";
  bool any_checks = false;
  for (const Row& r : rows) any_checks = any_checks || !r.checks.empty();
  if (!any_checks) {
    h << "<p class=\"note\">The designs in this results file carry no manufacturability checks (no \"checks\" object per "
         "design), so there is no checks figure.</p>\n";
  } else {
    h << numbers->section("checks");
    if (mk.selected && *mk.selected < rows.size() && !rows[*mk.selected].checks.empty()) {
      std::vector<std::vector<std::string>> body;
      for (const CheckResult* c : rows[*mk.selected].checks)
        body.push_back({c->name, human(c->value, 5), c->relation, human(c->limit, 5), c->unit, status_name(c->status),
                        c->advisory ? "advisory" : "", c->basis});
      h << "<h3>Checks of the selected design</h3>\n" << table({"check", "value", "relation", "limit", "unit", "status", "", "basis"}, body);
    } else {
      h << "<p class=\"note\">The selected design carries no checks.</p>\n";
    }
  }

  return h.str();
}

// NLopt, the timings and the files.
std::string tail_html(const Page& pg, ReportOutcome* out_ptr, std::chrono::steady_clock::time_point t0) {
  ReportOutcome& out = *out_ptr;
  const ReportOptions& o = pg.o;
  const Results& results = pg.results;
  const SearchOutcome& outcome = results.outcome;
  std::ostringstream h;
  if (const NloptRecord* nr = outcome.record_as<NloptRecord>(); nr && !nr->materials.empty()) {
    h << "<h2 id=\"nlopt\">NLopt</h2>\n";
    std::vector<std::vector<std::string>> body;
    for (const NloptOutcome& n : nr->materials)
      body.push_back({std::to_string(n.material), n.global_algorithm + " → " + n.local_algorithm,
                      n.global_result_name + " / " + n.local_result_name, std::to_string(n.evaluations),
                      "n=" + fmt(n.n) + ", R=" + fmt(n.R) + ", r=" + fmt(n.r), fmt(n.objective)});
    h << table({"material", "algorithms", "results", "evaluations", "continuous optimum", "objective"}, body);
  }

  h << "<h2 id=\"timing\">Timings</h2>\n";
  const RunTimes& tm = o.run;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  h << table({"", ""}, {{"optimisation wall time", human(tm.wall_s, 4) + " s"},
                        {"evaluations, total", human(tm.evaluation_s_total, 4) + " s"},
                        {"evaluation, median", human(tm.evaluation_s_median, 4) + " s"},
                        {"threads", tm.threads > 0 ? std::to_string(tm.threads) : "—"},
                        {"report: workspace maps", fmt(out.map_s, 3) + " s"},
                        {"report: total (before this page)", fmt(out.wall_s, 3) + " s"}});
  h << "<h2 id=\"files\">Files</h2>\n<p>Every figure is in this folder as PNG and SVG, with the gnuplot script (<code>.gp</code>) "
       "and the data (<code>.dat</code>) it was drawn from: run <code>gnuplot NAME.gp</code> here to draw it again. "
       "docs/REPORT.md of springopt describes each figure.</p>\n";
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace

bool ReportOptions::valid(std::string* why) const {
  if (!gnuplot.empty()) return true;
  if (why) *why = "gnuplot: must name a program (value \"\")";
  return false;
}

ReportOutcome write_report(const Results& results, const DesignFigureData& dd, const ReportOptions& o, const std::string& dir_name) {
  require_valid(o, "write_report", "report options");
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(dir_name);
  ReportOutcome out;
  const Page pg = page_of(results, dd, o);
  for (const std::string& n : dd.problem_notes) out.notes.push_back(n);
  if (!results.problem)
    out.notes.push_back("Data sheets (of the selected design, and the front table's data-sheet columns): omitted, they are "
                        "computed in the problem (its /checks end coils and ends, its /tolerances grade); pass --problem "
                        "PROBLEM.json.");
  const std::vector<Fig> figs = figures_of(pg, &out);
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

  FigureNumbers numbers{out.figures};
  // One piece after the other: the figures are numbered in this order.
  std::string h = head_html(pg, out, gp_version);
  h += selection_html(pg);
  h += "<h2 id=\"pareto\">Pareto front</h2>\n";
  h += numbers.section("pareto");
  h += report_html::front_table(results, pg.front, pg.sheets);
  h += stages_html(pg, &numbers);
  h += design_and_checks_html(pg, &numbers);
  h += tail_html(pg, &out, t0);
  write_text(dir / "index.html", h);
  if (o.review_json) {
    const ReviewPage rp = review_page(results, dd, pg.rows, pg.mk, pg.front, pg.sheets, o.results_file);
    write_text(dir / "review.html", review_html(rp, o.review_json(rp)));
  } else {
    out.notes.push_back("review.html: not written, the caller passed no writer of its data (ReportOptions::review_json).");
  }
  write_text(dir / kMarker, std::string("springopt report ") + SPRINGOPT_VERSION + "\n");
  return out;
}

}  // namespace springopt
