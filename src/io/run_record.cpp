// The run record beside a results file (run_record.hpp, docs/RESULTS-FORMAT.md).
#include "springopt/io/run_record.hpp"
#include "springopt/io/documents.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "springopt/digest.hpp"
#include "springopt/io/json_util.hpp"

namespace springopt {
namespace {

using json = nlohmann::json;

json timing(double wall_s, std::vector<double> times) {
  std::sort(times.begin(), times.end());
  double total = 0.0;
  for (double t : times) total += t;
  return {{"wall_s", wall_s},
          {"evaluation_s_total", total},
          {"evaluation_s_median", times.empty() ? 0.0 : times[times.size() / 2]}};
}

bool finite_at_least_zero(const json& v) { return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= 0.0; }

// A record this springopt wrote: its format, its digest, and finite non-negative timings.
bool well_formed(const json& r) {
  if (!r.is_object() || r.value("format", json()) != kRunRecordFormat) return false;
  if (!r.contains("results_sha256") || !r.at("results_sha256").is_string()) return false;
  if (!r.contains("timing") || !r.at("timing").is_object()) return false;
  for (const char* k : {"wall_s", "evaluation_s_total", "evaluation_s_median"}) {
    const json& t = r.at("timing");
    if (t.contains(k) && !finite_at_least_zero(t.at(k))) return false;
  }
  if (r.contains("threads") && !(r.at("threads").is_number_integer() && r.at("threads").get<long long>() >= 1)) return false;
  return true;
}

std::optional<json> read_record(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  json r = json::parse(s.str(), nullptr, false);
  if (r.is_discarded() || !well_formed(r)) return std::nullopt;
  return r;
}

}  // namespace

std::string run_record_file(const std::string& results_file) { return results_file + ".run"; }

json optimise_run_record(const SearchOutcome& out, const RunOptions& o, const ResultsSha256& results) {
  std::vector<double> times;
  for (const Evaluation& e : out.evaluations) times.push_back(e.timing_s);
  return {{"format", kRunRecordFormat},
          {"command", "optimise"},
          {"springopt_version", SPRINGOPT_VERSION},
          {"results_sha256", results.hex},
          {"threads", out.threads},
          {"shard", {{"index", o.shard_index}, {"count", o.shard_count}}},
          {"timing", timing(out.wall_s, times)},
          {"evaluation_s", times}};
}

json merge_run_record(const std::vector<std::string>& files, double wall_s, const ResultsSha256& results) {
  json parts = json::array();
  for (const std::string& f : files) {
    const std::optional<json> r = read_record(run_record_file(f));
    json entry = {{"file", f}, {"run", r ? *r : json()}};
    if (entry["run"].is_object()) entry["run"].erase("evaluation_s");  // the parts' records keep them
    parts.push_back(entry);
  }
  return {{"format", kRunRecordFormat},
          {"command", "merge"},
          {"springopt_version", SPRINGOPT_VERSION},
          {"results_sha256", results.hex},
          {"merged_from", files},
          {"parts", parts},
          {"timing", {{"wall_s", wall_s}}}};
}

std::optional<json> matching_run_record(const std::string& results_file) {
  std::optional<json> r = read_record(run_record_file(results_file));
  if (!r || r->at("results_sha256") != sha256_file(results_file)) return std::nullopt;
  return r;
}

namespace {

// The figures of a "timing" object and a thread count over those of `t` (absent keys keep them).
void take_times(const json& timing, const json& threads, RunTimes* t) {
  for (const auto& [key, field] : {std::pair<const char*, double*>{"wall_s", &t->wall_s},
                                   {"evaluation_s_total", &t->evaluation_s_total},
                                   {"evaluation_s_median", &t->evaluation_s_median}})
    if (timing.is_object() && timing.contains(key) && timing.at(key).is_number()) *field = timing.at(key).get<double>();
  if (threads.is_number_integer()) t->threads = threads.get<int>();
}

}  // namespace

RunTimes run_times(const Results& r) {
  RunTimes t;
  if (r.file.empty()) return t;
  if (r.format == kResultsFormatV1) {  // the file held them (validate_results checked their types)
    const json j = read_json_file(r.file);
    const json& search = j.at("search");
    take_times(j.value("timing", json()), search.value("threads", json()), &t);
  }
  if (const std::optional<json> run = matching_run_record(r.file)) {
    t.wall_s = t.evaluation_s_total = t.evaluation_s_median = RunTimes::kNaN;  // the record's timing replaces the file's
    take_times(run->at("timing"), run->value("threads", json()), &t);
  }
  return t;
}

}  // namespace springopt
