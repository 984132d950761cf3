// merge (results.hpp): the shards of an enumeration back into the one-process Results. In
// io/ because it re-creates the problem from the parts' recorded document.
#include <algorithm>

#include "springopt/io/json_util.hpp"
#include "springopt/enum_names.hpp"
#include "springopt/io/load.hpp"
#include "springopt/io/problem.hpp"
#include "springopt/io/results.hpp"

namespace springopt {
namespace {

using json = nlohmann::json;

json inputs_json(const std::vector<InputDigest>& inputs) {
  json a = json::array();
  for (const InputDigest& d : inputs) a.push_back(to_json(d));
  return a;
}

// Every part comes from the same problem document and N, each K once, by enumeration.
std::vector<int> shard_slots(const std::vector<Results>& parts) {
  const Results& first = parts.front();
  const int count = first.shard_count;
  std::vector<int> slot(static_cast<std::size_t>(count), -1);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Results& r = parts[i];
    if (r.recorded.document != first.recorded.document)
      throw InputError(r.file + ": /problem/document: differs from " + first.file + "'s: the parts come from different problems");
    if (r.shard_count != count)
      throw InputError(input_error_message(r.file, "/search/shard/count", json(r.shard_count),
                                           "differs from " + first.file + "'s " + std::to_string(count)));
    const int k = r.shard_index;
    if (k < 0 || k >= count || slot[k] >= 0)
      throw InputError(input_error_message(r.file, "/search/shard/index", json(k),
                                           k >= 0 && k < count ? "shard given twice (also " + parts[slot[k]].file + ")" : "out of range"));
    if (r.study.method() != Method::enumerate)
      throw InputError(input_error_message(r.file, "/search/method", json(io::name_of(io::kMethods, r.study.method())),
                                           "only enumerations are sharded"));
    slot[k] = static_cast<int>(i);
  }
  for (int k = 0; k < count; ++k)
    if (slot[k] < 0) throw InputError("merge: shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
  return slot;
}

// The problem as the parts ran it: the same inputs in every part, the catalogues re-read
// from the recorded absolute folder, and their bytes still those the parts digested.
void merged_problem(const std::vector<Results>& parts, Results* merged) {
  const Results& first = parts.front();
  for (const Results& r : parts) {
    if (r.inputs.empty() || r.recorded.folder.empty())
      throw InputError(input_error_message(r.file, "/inputs", json(json::value_t::discarded),
                                           "required to merge: the part records no input digests (written by an "
                                           "older springopt; run the shards again)"));
    if (r.inputs != first.inputs)
      throw InputError(input_error_message(r.file, "/inputs", inputs_json(r.inputs),
                                           "differs from " + first.file +
                                               "'s: the parts were computed from different problems or catalogue contents"));
  }
  merged->recorded = first.recorded;
  merged->study = first.study;
  ResultsReadOptions o;
  o.recorded_folder = true;
  recreate_problem(o, merged);
  // The catalogues as re-read now (the study keeps the source path as recorded).
  const std::vector<InputDigest> now = input_digests(*merged->problem, parse_search(*merged->problem));
  for (std::size_t k = 1; k < now.size(); ++k) {  // [0] is the document, compared above
    bool same = false;
    for (const InputDigest& t : first.inputs) same = same || (t.file == now[k].file && t.sha256 == now[k].sha256);
    if (!same)
      throw InputError(now[k].file + ": sha256 " + now[k].sha256 + ": differs from the digest the parts recorded (" + first.file +
                       ": /inputs): the catalogue changed since the shards were computed; run them again");
  }
}

}  // namespace

Results merge(std::vector<Results> parts) {
  if (parts.empty()) throw InputError("merge: no partial results given");
  const std::vector<int> slot = shard_slots(parts);
  const std::size_t count = slot.size();
  Results m;
  merged_problem(parts, &m);
  for (std::size_t i = 1; i < parts.size(); ++i)
    if (parts[i].full_detail != parts[0].full_detail) {
      const auto detail = [](const Results& r) { return std::string(r.full_detail ? "full" : "compact"); };
      throw InputError(input_error_message(parts[i].file, "/search/detail", json(detail(parts[i])),
                                           "differs from " + parts[0].file + "'s \"" + detail(parts[0]) +
                                               "\": run every shard with the same detail (--full-detail or not)"));
    }
  for (const Results& r : parts) m.part_files.push_back(r.file);
  // Shard k holds designs k, k + N, k + 2N, … of the space, in order: interleave them back.
  std::size_t total = 0;
  for (const Results& r : parts) total += r.outcome.stages.at(0).members.size();
  SearchOutcome& out = m.outcome;
  bool any_compact = false;
  for (std::size_t i = 0; i < total; ++i) {
    const std::size_t k = i % count, at = i / count;
    Results& r = parts[static_cast<std::size_t>(slot[k])];
    const std::vector<std::size_t>& members = r.outcome.stages.at(0).members;
    if (at >= members.size()) throw InputError(r.file + ": holds fewer designs than its shard of the space");
    const std::size_t id = members[at];
    out.evaluations.push_back(std::move(r.outcome.evaluations.at(id)));
    const bool compact = id < r.compact.size() && r.compact[id];
    m.compact.push_back(compact);
    any_compact = any_compact || compact;
    m.origin.push_back({static_cast<std::size_t>(slot[k]), id});
  }
  if (!any_compact) m.compact.clear();
  for (const Results& r : parts)  // the parts' screening, summed
    if (r.outcome.screened) out.screened = true, out.screened_out += r.outcome.screened_out;
  std::vector<std::size_t> all(total);
  for (std::size_t i = 0; i < total; ++i) all[i] = i;
  out.stages.push_back({"all", all, {}});
  // As the one-process run records it (enumerate.cpp): the shards together evaluated the space.
  out.stop = StopRecord{StopReason::exhausted, "every design of the space (" + std::to_string(total) + ") was evaluated"};
  rank_and_select(m.study, all, &out);
  m.reference = report_reference(*m.problem, m.study, &out);
  m.version = SPRINGOPT_VERSION;
  m.model = m.problem->model;
  m.default_constraints_on = m.problem->checks.default_constraints;
  m.inputs = parts[0].inputs;  // every path as the parts recorded it: the bytes of the one-process run
  m.full_detail = parts[0].full_detail;
  return m;
}

}  // namespace springopt
