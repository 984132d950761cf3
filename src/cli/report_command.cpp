// `springopt report RESULTS.json --out DIR [--problem PROBLEM.json] [--map-grid NYxNTHETA]`:
// the design-review report of a results file (docs/REPORT.md). All input is checked
// before any output; the folder is built beside DIR and renamed into place on success.
#include <cstdio>
#include <iostream>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/output_file.hpp"
#include "springopt/report.hpp"
#include "springopt/io/results.hpp"
#include "springopt/io/run_record.hpp"
#include "springopt/types.hpp"

namespace springopt::cli {

namespace {

void parse_grid(const std::string& text, ReportOptions* o) {
  const auto x = text.find_first_of("xX");
  const auto ny = x == std::string::npos ? std::nullopt : parse_integer(text.substr(0, x), 2, 2000);
  const auto nt = x == std::string::npos ? std::nullopt : parse_integer(text.substr(x + 1), 2, 2000);
  if (!ny || !nt)
    throw InputError("--map-grid \"" + text + "\": must be NYxNTHETA with integers in [2, 2000], e.g. 120x148");
  o->map_ny = static_cast<int>(*ny);
  o->map_ntheta = static_cast<int>(*nt);
}

}  // namespace

int run_report(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {"out", "problem", "map-grid", "tension-theta", "threads"}, {"quiet"});
  if (a.positional.size() != 1) throw InputError("expected exactly one RESULTS.json argument (see springopt report --help)");
  const auto out = a.value("out");
  if (!out || out->empty()) throw InputError("report needs --out DIR (the folder to write the report into)");
  check_output_folder(*out);
  ReportOptions o;
  if (auto g = a.value("map-grid")) parse_grid(*g, &o);
  if (auto t = a.number("tension-theta")) o.tension_theta = *t;
  o.threads = a.integer("threads", 1, 1024).value_or(0);
  o.progress = stderr_progress(a.flag("quiet"));
  o.results_file = a.positional[0];

  const std::string gnuplot = find_program("gnuplot");
  if (gnuplot.empty()) throw InputError("gnuplot not found: install it with `apt-get install gnuplot-nox`");
  o.gnuplot = gnuplot;

  nlohmann::json results = load_results_document(a.positional[0]);
  ResultsReadOptions ro;
  ro.problem_file = a.value("problem");
  ro.problem_optional = true;  // the report says what it cannot draw without it
  const Results typed = results_from_json(results, a.positional[0], ro);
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
  ReportProblem problem;
  problem.problem = typed.problem;
  problem.source = typed.problem_source;
  problem.notes = typed.problem_notes;
  for (const std::string& n : problem.notes) std::fprintf(stderr, "springopt report: warning: %s\n", n.c_str());

  const ReportOutcome r = write_report_folder(typed, results, problem, o, *out);
  std::string shown = *out;
  while (shown.size() > 1 && shown.back() == '/') shown.pop_back();
  std::printf("report written to %s/index.html: %zu figures (PNG and SVG), %.2f s\n", shown.c_str(), r.figures.size(), r.wall_s);
  for (const std::string& n : r.notes) {
    bool already = false;
    for (const std::string& p : problem.notes) already = already || p == n;
    if (!already) std::printf("  note: %s\n", n.c_str());
  }
  return 0;
}

}  // namespace springopt::cli
