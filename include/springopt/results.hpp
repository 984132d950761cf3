// The results file of `springopt optimise` (schema in docs/RESULTS-FORMAT.md): the
// problem, model options, every evaluated design with its figures, the stages, the
// Pareto front, the optimal set, the selected design, the runner-up, the reference
// design (e.g. the paper's choice), NLopt details, timings and the version.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "springopt/search.hpp"

namespace springopt {

/// Written by this springopt; kResultsFormatV1 (full rows only, timings inside) is still read.
constexpr const char* kResultsFormat = "springopt-results/2";
constexpr const char* kResultsFormatV1 = "springopt-results/1";

/// Where the reference design stands against the selection (nullopt if none declared).
struct ReferenceReport {
  std::size_t id = 0;                 ///< index into the evaluations
  bool in_optimal_set = false;
  bool is_selected = false;
  bool evaluated_in_final_stage = false;
  /// Per criterion: ties with the selected design under that criterion's tie rule.
  std::vector<bool> ties_selected;
};

/// Evaluates the spec's reference design if the search did not, and reports on it.
std::optional<ReferenceReport> report_reference(const Problem& p, const SearchSpec& s, SearchOutcome* out);

/// The whole results document. `shard_index/count` are recorded for partial results.
nlohmann::json results_json(const Problem& p, const SearchSpec& s, const SearchOutcome& out,
                            const std::optional<ReferenceReport>& ref, const RunOptions& o);

/// A few lines for a human: the verdict paragraph (verdict.hpp), then the selected design,
/// optimal set, A_w, min f_J, runner-up margin, the reference and why the others are out.
/// The wall time comes from `run` (the run record, run_record.hpp) when given.
std::string results_summary(const nlohmann::json& results, const nlohmann::json& run = nlohmann::json());

/// "n=10,material=4,R=0.015,r=0.0015[,H0=…][ (part P)]" of a design object.
std::string design_text(const nlohmann::json& design);


/// Loads a results file and checks its format and version and then, by validate_results,
/// every key a reader uses (InputError otherwise).
nlohmann::json load_results(const std::string& file);

/// Checks the type, range and ids of every key that merge, report, check and
/// results_summary read (unknown extra keys are accepted). Throws InputError
/// "FILE: PATH: value V: RULE". src/results_check.cpp.
void validate_results(const nlohmann::json& results, const std::string& file);

/// The inputs of a run with their SHA-256 digests: [{role, file, sha256, digest_of}] for
/// the problem document and every catalogue file (materials, tensile strength, series or
/// stock list) it read. src/results_inputs.cpp.
nlohmann::json input_digests(const Problem& p, const SearchSpec& s);
/// The absolute folder of the problem file (catalogues resolve against it).
std::string problem_folder(const Problem& p);
/// The problem and search of a set of parts: InputError unless every part records the same
/// inputs and the catalogues, re-read from the recorded absolute folder, still match.
/// The problem's `file` is then the absolute path of the recorded problem file.
Problem merge_problem(const std::vector<nlohmann::json>& parts, const std::vector<std::string>& files, SearchSpec* spec);

/// Combines the partial results of `springopt optimise --shard K/N` (one per K, any
/// order) into the result of the one-process run: the designs in their original order,
/// the Pareto front, the optimal set, the selection and the reference recomputed from
/// them. The parts must come from the same problem document and the same N, each K
/// exactly once (InputError naming the file otherwise). Timings are those of the parts.
nlohmann::json merge_results(const std::vector<nlohmann::json>& parts,
                             const std::vector<std::string>& files);
/// merge_results of the part files (load_results of each), holding one part's JSON tree at
/// a time: what `springopt merge` runs.
nlohmann::json merge_result_files(const std::vector<std::string>& files);

}  // namespace springopt
