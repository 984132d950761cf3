// springopt check: guards a design decision (docs/CI.md). Exit 0 when every expectation
// holds, 1 when one fails, 2 on bad input (nothing written then).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "../frontend/progress.hpp"
#include "output.hpp"
#include "springopt/io/documents.hpp"
#include "springopt/output_file.hpp"

namespace springopt::cli {
int run_check(int argc, char** argv) {
  // --expect may be repeated: take them out before the strict parser sees the rest.
  std::vector<std::string> texts;
  std::vector<char*> rest = {argv[0], argv[1]};
  for (int i = 2; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--expect") {
      if (i + 1 >= argc) throw InputError("option --expect needs a value");
      texts.push_back(argv[++i]);
    } else if (s.rfind("--expect=", 0) == 0) {
      texts.push_back(s.substr(9));
    } else {
      rest.push_back(argv[i]);
    }
  }
  const Args a = parse_args(static_cast<int>(rest.size()), rest.data(), 2, {"junit", "out", "threads"},
                            {"no-file-expectations", "quiet"});
  if (a.positional.size() != 1)
    throw InputError("expected exactly one PROBLEM.json or RESULTS.json argument (see springopt check --help)");
  const std::string file = a.positional[0];
  // Every output is checked before any work: nothing is written on exit 2 (docs/CI.md).
  if (auto j = a.value("junit")) check_output_file(*j, "--junit");
  if (auto o = a.value("out")) check_output_file(*o);
  CheckSubject sub = load_check_subject(file, !a.flag("no-file-expectations"), a.value("out").has_value());
  RebuiltRun& run = sub.run;
  std::vector<Expectation> ex = std::move(sub.expectations);
  for (std::size_t i = 0; i < texts.size(); ++i) ex.push_back(parse_expectation_text(texts[i], run.problem, static_cast<int>(i + 1)));
  if (ex.empty()) throw InputError(file + ": nothing to check: no /expect block and no --expect");
  std::vector<std::string> inputs = input_files(run.problem, &run.spec);
  inputs.push_back(file);
  if (auto j = a.value("junit")) check_not_an_input(*j, inputs, "--junit");
  if (auto o = a.value("out")) check_not_an_input(*o, inputs);

  std::optional<Results> ran;  // the study run here (a problem file), written with --out
  RunOptions ro;
  ro.threads = a.integer("threads", 1, 1024).value_or(0);
  if (!sub.is_results) {  // all input is validated; now the work
    ro.progress = frontend::stderr_progress(a.flag("quiet"));
    ran = run_study(run.problem, run.spec, ro);
  }
  const SearchOutcome& out = ran ? ran->outcome : run.out;
  const std::vector<Verdict> v = check_expectations(ex, run.spec, out);
  std::size_t failing = 0;
  const std::string text = check_report(v, &failing);
  if (auto j = a.value("junit")) write_file_atomically(*j, junit_xml(v, run.problem.name), "--junit");
  if (auto o = a.value("out")) {  // as optimise writes it: streamed, with its run record
    const ResultsSha256 sha = write_results_file(*ran, *o);
    if (!written_in_place(*o)) write_file_atomically(run_record_file(*o), optimise_run_record_text(out, ro, sha));
  }
  put_stdout(text);
  return failing ? 1 : 0;
}

}  // namespace springopt::cli
