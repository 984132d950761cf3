// `springopt report RESULTS.json --out DIR [--problem PROBLEM.json] [--map-grid NYxNTHETA]`:
// the design-review report of a results file (docs/REPORT.md). All input is checked
// before any output; the folder is built beside DIR and renamed into place on success.
// The command re-creates the problem, computes the design figures' maps in it
// (design_maps.hpp) and hands them to write_report, which runs no model.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "springopt/design_maps.hpp"
#include "springopt/io/evaluation.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/output_file.hpp"
#include "springopt/paths.hpp"
#include "springopt/io/problem.hpp"
#include "springopt/report.hpp"
#include "springopt/results.hpp"
#include "springopt/run_record.hpp"
#include "springopt/types.hpp"

namespace springopt::cli {

namespace {

void parse_grid(const std::string& text, DesignMapOptions* o) {
  const auto x = text.find_first_of("xX");
  const auto ny = x == std::string::npos ? std::nullopt : parse_integer(text.substr(0, x), 2, 2000);
  const auto nt = x == std::string::npos ? std::nullopt : parse_integer(text.substr(x + 1), 2, 2000);
  if (!ny || !nt)
    throw InputError("--map-grid \"" + text + "\": must be NYxNTHETA with integers in [2, 2000], e.g. 120x148");
  o->ny = static_cast<int>(*ny);
  o->ntheta = static_cast<int>(*nt);
}

/// The problem the design figures are computed in, or why there is none.
struct ReportProblem {
  std::optional<Problem> problem;
  std::string source;              ///< where it came from
  std::vector<std::string> notes;  ///< why it is missing, or how it differs from the record
};

/// The problem of a results document: from `problem_file` when given (load errors are
/// InputErrors: the user asked for that file), else parsed from /problem/document with
/// catalogue paths resolved against the folder of /problem/file (relative to the current
/// directory). A recorded problem that cannot be parsed (e.g. its catalogue is not found)
/// gives no problem and a note that says why and suggests --problem.
ReportProblem report_problem(const nlohmann::json& results, const std::optional<std::string>& problem_file) {
  ReportProblem rp;
  const nlohmann::json& pr = results.at("problem");
  const nlohmann::json doc = pr.is_object() && pr.contains("document") ? pr.at("document") : nlohmann::json();
  if (problem_file) {
    rp.problem = load_problem(*problem_file);  // InputError: the user named this file
    rp.source = *problem_file + " (--problem)";
    if (!doc.is_null() && problem_document(*rp.problem) != doc)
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
  const std::string base = folder_of(file);
  const std::string where = (file.empty() ? std::string("<results>") : file) + " (the problem recorded in the results)";
  try {
    Problem p = parse_problem(doc, where, base);
    p.file = file.empty() ? where : file;
    rp.problem = std::move(p);
    rp.source = where;
  } catch (const InputError& e) {
    rp.notes.push_back(std::string("Cannot re-create the problem recorded in the results (catalogue paths are resolved against "
                                   "the folder of /problem/file, \"") + base +
                       "\", from the current directory): " + e.what() +
                       ". The figures of the selected design are omitted; run the report from the folder the "
                       "optimisation ran in, or pass --problem PROBLEM.json.");
  }
  return rp;
}

/// The id of a {"id": …} object of the results (the selected design, the reference).
std::optional<std::size_t> marked_id(const nlohmann::json& results, const char* key) {
  if (!results.contains(key)) return std::nullopt;
  const nlohmann::json& m = results.at(key);
  if (!m.is_object() || !m.contains("id") || !m.at("id").is_number_unsigned()) return std::nullopt;
  const auto id = m.at("id").get<std::size_t>();
  if (id >= results.at("designs").size()) return std::nullopt;
  return id;
}

/// The maps of the selected design and of the reference (when it is another design) in
/// the problem, as write_report draws them.
DesignFigureData design_figure_data(const nlohmann::json& results, ReportProblem rp, const DesignMapOptions& mo) {
  DesignFigureData d;
  d.problem_notes = std::move(rp.notes);
  d.ny = mo.ny;
  d.ntheta = mo.ntheta;
  if (!rp.problem) return d;
  d.problem_source = rp.source;
  auto maps = [&](std::size_t id, const std::string& label) {
    const Evaluation e = evaluation_from_json(results.at("designs").at(id));
    const std::string who = "design #" + std::to_string(id) + " (" + label + ")";
    return design_maps(*rp.problem, e, mo, who, rp.source + ": design #" + std::to_string(id));
  };
  const auto sel = marked_id(results, "selected"), ref = marked_id(results, "reference");
  if (sel) d.selected = maps(*sel, "selected design");
  if (ref && ref != sel) {
    std::string label = results.at("reference").value("label", std::string("reference"));
    d.reference = maps(*ref, label.empty() ? "reference" : label);
  }
  return d;
}

}  // namespace

int run_report(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {"out", "problem", "map-grid", "tension-theta", "threads"}, {"quiet"});
  if (a.positional.size() != 1) throw InputError("expected exactly one RESULTS.json argument (see springopt report --help)");
  const auto out = a.value("out");
  if (!out || out->empty()) throw InputError("report needs --out DIR (the folder to write the report into)");
  check_output_folder(*out);
  ReportOptions o;
  DesignMapOptions mo;
  if (auto g = a.value("map-grid")) parse_grid(*g, &mo);
  if (auto t = a.number("tension-theta")) mo.tension_theta = *t;
  mo.threads = a.integer("threads", 1, 1024).value_or(0);
  mo.progress = stderr_progress(a.flag("quiet"));
  o.results_file = a.positional[0];

  const std::string gnuplot = find_program("gnuplot");
  if (gnuplot.empty()) throw InputError("gnuplot not found: install it with `apt-get install gnuplot-nox`");
  o.gnuplot = gnuplot;

  nlohmann::json results = load_results(a.positional[0]);
  // Threads and timings are run metadata, in the run record beside the file (run_record.hpp).
  if (const auto run = matching_run_record(a.positional[0])) {
    results["timing"] = run->at("timing");
    if (run->contains("threads")) results["search"]["threads"] = run->at("threads");
  }
  const nlohmann::json& shard = results.at("search").at("shard");
  if (shard.at("count").get<long long>() > 1)
    throw InputError(input_error_message(a.positional[0], "/search/shard", shard,
                                         "is shard " + shard.at("index").dump() + " of " + shard.at("count").dump() +
                                             ", a partial result: combine the shards with 'springopt merge' and report that"));
  const auto t0 = std::chrono::steady_clock::now();
  ReportProblem problem = report_problem(results, a.value("problem"));
  for (const std::string& n : problem.notes) std::fprintf(stderr, "springopt report: warning: %s\n", n.c_str());
  const std::vector<std::string> problem_notes = problem.notes;

  const DesignFigureData designs = design_figure_data(results, std::move(problem), mo);
  const ReportOutcome r = write_report_folder(results, designs, o, *out);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string shown = *out;
  while (shown.size() > 1 && shown.back() == '/') shown.pop_back();
  std::printf("report written to %s/index.html: %zu figures (PNG and SVG), %.2f s\n", shown.c_str(), r.figures.size(), wall_s);
  for (const std::string& n : r.notes) {
    bool already = false;
    for (const std::string& p : problem_notes) already = already || p == n;
    if (!already) std::printf("  note: %s\n", n.c_str());
  }
  return 0;
}

}  // namespace springopt::cli
