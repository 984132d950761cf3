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

#include "springopt/io/documents.hpp"
#include "springopt/search.hpp"

namespace springopt {

constexpr const char* kRunRecordFormat = "springopt-run/1";

// run_record_file (the record's file name) is in io/documents.hpp.

/// The record of an `optimise` run: threads, shard, wall time, evaluation times by design
/// id (in seconds) and the SHA-256 of the results text it goes with.
nlohmann::json optimise_run_record(const SearchOutcome& out, const RunOptions& o, const ResultsSha256& results);

/// The record of a `merge`: the part files, each part's own record when one lies beside it
/// (null otherwise), the merge's wall time and the digest of the merged results text.
nlohmann::json merge_run_record(const std::vector<std::string>& files, double wall_s, const ResultsSha256& results);

/// The record beside `results_file` when one exists, is a valid record and names the
/// digest of the file's bytes; nullopt otherwise (no record, or a record of another run:
/// a stale record is ignored, never trusted).
std::optional<nlohmann::json> matching_run_record(const std::string& results_file);

}  // namespace springopt
