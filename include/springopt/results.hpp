// The typed result of a study (docs/RESULTS-FORMAT.md is its file form): the problem as
// run, the study, every evaluated design with its figures, the stages, the Pareto front,
// the optimal set, the selected design, the runner-up and the reference design (e.g. the
// paper's choice). run_study makes one, merge combines shards, summary describes one; the
// io layer writes and reads it (springopt/io/results.hpp), the report draws it
// (springopt/report.hpp). No JSON here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "springopt/reasons.hpp"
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

/// One input of a run and its SHA-256: the problem document (digest of its compact JSON
/// text) and every catalogue file it read (digest of the file's bytes).
struct InputDigest {
  std::string role;       ///< "problem", "materials", "tensile_strength", "series" or "stock_list"
  std::string file;       ///< the problem file as given; a catalogue's absolute path
  std::string sha256;     ///< 64 lowercase hex digits
  std::string digest_of;  ///< what was digested, in words
  bool operator==(const InputDigest& o) const {
    return role == o.role && file == o.file && sha256 == o.sha256 && digest_of == o.digest_of;
  }
};

/// The problem as a results file records it.
struct ProblemRecord {
  std::string file;      ///< the problem file as given to the run
  std::string name;
  std::string folder;    ///< absolute folder of `file` when it ran ("" in springopt-results/1)
  std::string document;  ///< the problem document, compact JSON text
};

/// Where a design of a merged result comes from: the part (index into the parts) and its id there.
struct PartRow {
  std::size_t part = 0, id = 0;
};

/// The typed archive of one study: computed by run_study or merge, or read back from a
/// results file (io::load_results).
struct Results {
  std::string file;     ///< the results file it was read from ("" when computed)
  std::string format = kResultsFormat;
  std::string version;  ///< the springopt that computed it
  ProblemRecord recorded;
  /// The problem: always set by run_study and merge. Read back, nullopt when it cannot be
  /// re-created (a catalogue moved); problem_notes then say why and what to do.
  std::optional<Problem> problem;
  /// How the problem was obtained when read back ("the problem recorded in the results",
  /// "--problem"), and any difference from the record.
  std::string problem_source;
  std::vector<std::string> problem_notes;
  /// The study. Read back without a problem it holds what the file records: the space kind,
  /// method and source, the objectives (without hypervolume references), the constraints,
  /// the selection rule and the reference label; no series or stock list.
  SearchSpec study;
  ModelOptions model;                     ///< = problem->model when there is a problem
  bool default_constraints_on = true;     ///< the problem's /checks/default_constraints
  SearchOutcome outcome;
  std::optional<ReferenceReport> reference;
  std::vector<InputDigest> inputs;
  int shard_index = 0, shard_count = 1;
  bool full_detail = false;               ///< every design in full detail (RunOptions::full_detail)
  /// Read back or merged: row i was a compact row (compact_rows.hpp: every figure, check
  /// status and decision exact; no loads, refinement record or check texts). Empty: none.
  std::vector<bool> compact;
  /// Merged: where each design comes from (index into `part_files`); empty otherwise.
  std::vector<PartRow> origin;
  std::vector<std::string> part_files;
};

/// The selected design's lead over another on one figure: a − b, (a − b)/|b| and whether
/// they tie under the criterion's tie rule. NaN where undefined.
struct FigureMargin {
  std::string figure;
  double difference = 0.0, relative = 0.0;
  bool tied = false;
};

/// The margins of a over b on each selection criterion; for a front rule (or no criteria)
/// also on each objective that is not a criterion (its tie: the error estimate under an ε
/// front, else none).
std::vector<FigureMargin> margins(const SearchSpec& s, const Evaluation& a, const Evaluation& b);

/// Why design i of an outcome is out (reasons.hpp exclusions), or, for a design evaluated
/// only as the reference (not admissible, no failed constraint), "not_searched".
std::vector<Exclusion> design_reasons(const SearchSpec& s, const SearchOutcome& out, std::size_t i);

/// How many designs each reason puts out, most frequent first (each design once per rule;
/// `rule` carries " (STATUS)" for a status other than "fail").
struct ReasonCount {
  std::string rule, kind, name, status;
  int designs = 0;
};
std::vector<ReasonCount> reason_counts(const SearchSpec& s, const SearchOutcome& out);

/// Evaluates the spec's reference design if the search did not, and reports on it.
std::optional<ReferenceReport> report_reference(const Problem& p, const SearchSpec& s, SearchOutcome* out);

/// Runs the study (run_search) and reports on its reference design (report_reference):
/// the Results of the problem, with its inputs' digests. Refuses invalid options as
/// run_search does.
Results run_study(const Problem& p, const SearchSpec& s, const RunOptions& o);

/// The Results of an outcome of `s` in `p` (run_search, then report_reference) run with
/// `o` (its shard and detail): what run_study returns, for a caller that ran the search.
Results make_results(const Problem& p, const SearchSpec& s, SearchOutcome out, std::optional<ReferenceReport> ref,
                     const RunOptions& o);

/// Combines the partial results of `springopt optimise --shard K/N` (one per K, any order,
/// each read back with its problem) into the Results of the one-process run: the designs
/// in their original order, the front, the optimal set, the selection and the reference
/// recomputed from them. The parts must come from the same problem document, inputs and N,
/// each K exactly once (InputError naming the part's file otherwise).
Results merge(std::vector<Results> parts);

/// A few lines for a human: the verdict paragraph (verdict.hpp), then the selected design,
/// optimal set, A_w, min f_J, runner-up margin, the reference and why the others are out.
/// The wall time is shown when given (it is run metadata: run_record.hpp).
std::string summary(const Results& r, std::optional<double> wall_s = std::nullopt);

/// "n=10,material=4,R=0.015,r=0.0015[,H0=…][ (part P)]": n as the results file writes it
/// (shortest round trip), lengths with `digits` significant digits.
std::string design_text(const Design& d, int digits = 6);

/// The inputs of a run with their SHA-256 digests: the problem document and every
/// catalogue file (materials, tensile strength, series or stock list) it read.
std::vector<InputDigest> input_digests(const Problem& p, const SearchSpec& s);
/// The absolute folder of the problem file (catalogues resolve against it).
std::string problem_folder(const Problem& p);

}  // namespace springopt
