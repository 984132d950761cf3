// The run record: what one run of `optimise` or `merge` did that is not part of its result
// (the threads it used, its wall time, each evaluation's time, the shard files it merged).
// It is written beside the results file, as RESULTS.json.run, so that the results file
// holds only what the problem determines: the same bytes for any thread count, for a
// sharded run merged and for the one-process run (docs/RESULTS-FORMAT.md, "Run record").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/search.hpp"

namespace springopt {

constexpr const char* kRunRecordFormat = "springopt-run/1";

/// The record's file for a results file: "R.json" -> "R.json.run" (not "*.json", so that
/// `springopt merge parts/*.json` never takes a record for a part).
std::string run_record_file(const std::string& results_file);

/// The SHA-256 (hex) of a results text, when the text itself was streamed to its file and
/// not kept (write_results_file, io/results.hpp).
struct ResultsSha256 {
  std::string hex;
};

/// The record of an `optimise` run: threads, shard, wall time, evaluation times by design
/// id (in seconds) and the SHA-256 of the results text it goes with.
nlohmann::json optimise_run_record(const SearchOutcome& out, const RunOptions& o, const std::string& results_text);
nlohmann::json optimise_run_record(const SearchOutcome& out, const RunOptions& o, const ResultsSha256& results);

/// The record of a `merge`: the part files, each part's own record when one lies beside it
/// (null otherwise), the merge's wall time and the digest of the merged results text.
nlohmann::json merge_run_record(const std::vector<std::string>& files, double wall_s, const std::string& results_text);
nlohmann::json merge_run_record(const std::vector<std::string>& files, double wall_s, const ResultsSha256& results);

/// The record beside `results_file` when one exists, is a valid record and names the
/// digest of the file's bytes; nullopt otherwise (no record, or a record of another run:
/// a stale record is ignored, never trusted).
std::optional<nlohmann::json> matching_run_record(const std::string& results_file);

}  // namespace springopt
