// Compact rows of a results file (compact_rows.hpp, docs/RESULTS-FORMAT.md).
#include "springopt/io/compact_rows.hpp"

#include <cmath>
#include <set>

#include "springopt/io/datasheet.hpp"
#include "springopt/figures.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/reasons.hpp"
#include "springopt/io/results.hpp"
#include "springopt/io/values.hpp"

namespace springopt {
namespace {

using json = nlohmann::json;

void mark(const json& v, std::vector<bool>* full) {
  if (v.is_array()) {
    for (const json& x : v) mark(x, full);
  } else if (v.is_number_unsigned() && v.get<std::size_t>() < full->size()) {
    (*full)[v.get<std::size_t>()] = true;
  }
}

const json& at_or_null(const json& o, const char* key) {
  static const json null;
  return o.is_object() && o.contains(key) ? o.at(key) : null;
}

// Both null (undefined) or the same number, bit for bit.
bool same_number(const json& written, double x) {
  if (written.is_null()) return !std::isfinite(x);
  return written.is_number() && written.get<double>() == x;
}

}  // namespace

std::vector<bool> full_detail_ids(const json& j, std::size_t n) {
  std::vector<bool> full(n, false);
  for (const char* k : {"pareto_front", "optimal_set"}) mark(at_or_null(j, k), &full);
  for (const char* k : {"selected", "runner_up", "reference"}) mark(at_or_null(at_or_null(j, k), "id"), &full);
  for (const json& st : at_or_null(j, "stages"))
    for (const char* k : {"selected", "runner_up", "optimal_set"}) mark(at_or_null(st, k), &full);
  const json& front = at_or_null(j, "front");
  for (const char* k : {"members", "knee", "compromise", "epsilon_front"}) mark(at_or_null(front, k), &full);
  for (const json& d : at_or_null(front, "dominated_by_designs_outside_it"))
    for (const char* k : {"member", "dominated_by"}) mark(at_or_null(d, k), &full);
  for (const json& nl : at_or_null(j, "nlopt")) mark(at_or_null(nl, "snapped"), &full);
  return full;
}

json compact_row(const SearchSpec& s, const Evaluation& e) {
  json r = to_json(e);
  for (const char* k : {"min_fJ_pose", "poses_evaluated", "feasible_samples", "refinement", "loads", "timing_s"}) r.erase(k);
  for (const char* k : {"checks", "vendor_checks"})
    if (r.contains(k))
      for (auto& c : r[k]) c.erase("basis");  // the texts: the same rule for every design
  // The stored figures (FigureDef::storage) always, so that every figure of the table can be
  // recomputed from the row; the derived ones the study uses, for a reader's convenience.
  std::set<std::string> keep;
  for (const FigureDef& f : figure_table())
    if (f.storage == Storage::stored) keep.insert(f.name);
  for (const Objective& o : s.objectives) keep.insert(o.figure.name());
  for (const FigureConstraint& c : s.constraints)
    if (!c.figure.empty()) keep.insert(c.figure.name());
  for (const Criterion& c : s.selection.criteria) keep.insert(c.figure.name());
  for (const char* k : {"figures", "figure_errors"}) {
    json kept = json::object();
    for (auto it = r[k].begin(); it != r[k].end(); ++it)
      if (keep.count(it.key())) kept[it.key()] = it.value();
    r[k] = std::move(kept);
  }
  r["compact"] = true;
  if (e.workspace.coarse) r["screened"] = true;  // its coarse evaluation (screen.hpp)
  return r;
}

json design_row(const Problem& p, const SearchSpec& s, const SearchOutcome& out, std::size_t i, bool full) {
  const Evaluation& e = out.evaluations[i];
  json d = full ? to_json(e) : compact_row(s, e);
  d.erase("timing_s");  // run metadata: in the run record (run_record.hpp), not the result
  d["id"] = i;
  d["admissible"] = static_cast<bool>(out.admissible[i]);
  d["reasons"] = to_json(design_reasons(s, out, i));
  if (full) {
    d["datasheet"] = to_json(datasheet(p, e));
    d["advisories"] = to_json(advisories(s, e));
  }
  d["pareto_rank"] = out.pareto_rank[i];
  d["crowding"] = std::isnan(out.crowding[i]) ? json() : std::isinf(out.crowding[i]) ? json("inf") : json(out.crowding[i]);
  return d;
}

json design_rows(const Problem& p, const SearchSpec& s, const SearchOutcome& out, const std::vector<bool>& full) {
  json designs = json::array();
  for (std::size_t i = 0; i < out.evaluations.size(); ++i) designs.push_back(design_row(p, s, out, i, full[i]));
  return designs;
}

bool is_compact(const json& row) { return row.is_object() && row.contains("compact") && row.at("compact") == true; }

void check_compact_rows(const json& results, const std::string& file) {
  const json& designs = results.at("designs");
  for (std::size_t i = 0; i < designs.size(); ++i) {
    if (!is_compact(designs[i])) continue;
    const Evaluation e = evaluation_from_json(designs[i]);
    for (const char* k : {"figures", "figure_errors"}) {
      if (!designs[i].contains(k)) continue;  // validate_results requires both of a compact row
      const json& f = designs[i].at(k);
      for (auto it = f.begin(); it != f.end(); ++it) {
        const FigureDef* def = find_figure(it.key());  // the file's key: looked up once
        if (!def) continue;  // a figure of a newer springopt: not checked here
        const bool error = std::string(k) == "figure_errors";
        if (error && !def->error) continue;
        const double x = error ? def->error(e) : def->value(e);
        if (!same_number(it.value(), x))
          throw InputError(input_error_message(
              file, "/designs/" + std::to_string(i) + "/" + k + "/" + it.key(), it.value(),
              "does not match " + std::string(error ? "the error of " : "") + it.key() + " recomputed from the compact row's fields (" +
                  (std::isfinite(x) ? json(x).dump() : std::string("null")) + "): a compact row records its figures as computed"));
      }
    }
  }
}

namespace {

// What the merged result makes of design `id`, in words, for the message.
std::string role_of(const json& j, std::size_t id) {
  const auto in = [&](const json& a) {
    if (!a.is_array()) return false;
    for (const json& x : a)
      if (x == id) return true;
    return false;
  };
  if (at_or_null(at_or_null(j, "selected"), "id") == id) return "the selected design";
  if (at_or_null(at_or_null(j, "runner_up"), "id") == id) return "the runner-up";
  if (at_or_null(at_or_null(j, "reference"), "id") == id) return "the reference design";
  if (in(at_or_null(j, "optimal_set"))) return "in the optimal set";
  if (in(at_or_null(j, "pareto_front"))) return "on the Pareto front";
  return "referred to by the merged result";
}

}  // namespace

void require_full_detail(const json& merged, const std::string& part_file, std::size_t part_id, const json& design,
                         std::size_t id) {
  throw InputError(input_error_message(
      part_file, "/designs/" + std::to_string(part_id), design,
      "a compact row, but the merged result needs this design in full detail (design " + std::to_string(id) + ", " +
          role_of(merged, id) +
          "): its shard did not keep it, because under the error-estimate tie rule a design outside a shard's "
          "optimal set can be in the merged one; run the shards again with --full-detail (docs/PERFORMANCE.md)"));
}

}  // namespace springopt
