#include "springopt/results.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <sstream>

#include "springopt/compact_rows.hpp"
#include "springopt/front_selection.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/nsga2_search.hpp"
#include "springopt/reasons.hpp"
#include "springopt/verdict.hpp"
#include "springopt/io/values.hpp"

namespace springopt {
namespace {

nlohmann::json id_or_null(const std::optional<std::size_t>& i) { return i ? nlohmann::json(*i) : nlohmann::json(); }

nlohmann::json margin(const SearchSpec& s, const Evaluation& a, const Evaluation& b) {
  nlohmann::json m;
  std::vector<Criterion> crit = s.selection.criteria;
  for (const Objective& o : s.objectives)  // front rules: the margins on the objectives
    if (crit.empty() || s.selection.kind != SelectionRule::Kind::lexicographic)
      if (std::none_of(crit.begin(), crit.end(), [&](const Criterion& c) { return c.figure == o.figure; }))
        crit.push_back({o.figure, o.maximise, {s.selection.epsilon_front ? TieRule::Kind::error_estimate : TieRule::Kind::none, 0.0}});
  for (const Criterion& c : crit) {
    const double va = figure(a, c.figure), vb = figure(b, c.figure);
    const double d = va - vb;
    m[c.figure] = std::isfinite(d) ? nlohmann::json(d) : nlohmann::json();
    m[c.figure + "_relative"] = std::isfinite(d) && vb != 0.0 ? nlohmann::json(d / std::abs(vb)) : nlohmann::json();
    m[c.figure + "_tied"] = ties_on(c, a, b);
  }
  return m;
}

nlohmann::json brief(const Evaluation& e, std::size_t id) {
  return {{"id", id}, {"design", to_json(e.design)}, {"A_w", e.workspace.A_w},
          {"A_w_error", e.workspace.A_w_error}, {"A_xy", e.workspace.A_xy},
          {"min_fJ", std::isfinite(e.workspace.min_fJ) ? nlohmann::json(e.workspace.min_fJ) : nlohmann::json()}};
}

}  // namespace

std::string design_text(const nlohmann::json& d) {
  std::ostringstream s;
  s << "n=" << d.at("n") << ",material=" << d.at("material") << ",R=" << d.at("R").get<double>()
    << ",r=" << d.at("r").get<double>();
  if (d.contains("H0")) s << ",H0=" << d.at("H0").get<double>();
  if (d.contains("part")) s << " (part " << d.at("part").get<std::string>() << ")";
  return s.str();
}

std::optional<ReferenceReport> report_reference(const Problem& p, const SearchSpec& s, SearchOutcome* out) {
  if (!s.reference) return std::nullopt;
  ReferenceReport r;
  const std::string key = design_key(*s.reference);
  auto it = std::find_if(out->evaluations.begin(), out->evaluations.end(),
                         [&](const Evaluation& e) { return design_key(e.design) == key; });
  if (it == out->evaluations.end()) {
    out->evaluations.push_back(evaluate_design(p, *s.reference, p.file + ": /reference/design"));
    out->admissible.push_back(false);
    out->pareto_rank.push_back(-1);
    out->crowding.push_back(std::numeric_limits<double>::quiet_NaN());
    r.id = out->evaluations.size() - 1;
  } else {
    r.id = static_cast<std::size_t>(it - out->evaluations.begin());
  }
  const auto& last = out->stages.back().members;
  r.evaluated_in_final_stage = std::count(last.begin(), last.end(), r.id) > 0;
  r.in_optimal_set = std::count(out->optimal_set.begin(), out->optimal_set.end(), r.id) > 0;
  r.is_selected = out->selected && *out->selected == r.id;
  if (out->selected) {
    const Evaluation& a = out->evaluations[r.id];
    const Evaluation& b = out->evaluations[*out->selected];
    for (const Criterion& c : s.selection.criteria)
      r.ties_selected.push_back(ties_on(c, a, b));
  }
  return r;
}

nlohmann::json results_json(const Problem& p, const SearchSpec& s, const SearchOutcome& out,
                            const std::optional<ReferenceReport>& ref, const RunOptions& o) {
  nlohmann::json j;
  j["format"] = kResultsFormat;
  j["springopt_version"] = SPRINGOPT_VERSION;
  j["problem"] = {{"file", p.file}, {"name", p.name}, {"document", problem_document(p)}, {"folder", problem_folder(p)}};
  j["inputs"] = input_digests(p, s);
  j["model"] = to_json(p.model);
  j["search"] = {{"space", io::name_of(io::kSpaceKinds, s.kind)},
                 {"source", s.space_source},
                 {"method", io::name_of(io::kMethods, s.method)},
                 {"shard", {{"index", o.shard_index}, {"count", o.shard_count}}},
                 {"detail", o.full_detail ? "full" : "compact"},
                 {"designs_evaluated", out.evaluations.size()}};
  nlohmann::json objectives = nlohmann::json::array(), constraints = nlohmann::json::array();
  for (const Objective& ob : s.objectives) objectives.push_back({{"figure", ob.figure}, {"sense", ob.maximise ? "max" : "min"}});
  for (const FigureConstraint& c : s.constraints) {
    nlohmann::json cj = c.check.empty() ? nlohmann::json{{"figure", c.figure}, {"op", c.at_least ? ">=" : "<="}, {"value", c.value}}
                                        : nlohmann::json{{"check", c.check}};
    cj["source"] = c.source;
    cj["default"] = c.is_default;
    constraints.push_back(cj);
  }
  j["objectives"] = objectives;
  j["constraints"] = constraints;
  // The default maker's constraints, on or switched off (and by which key), for every reader.
  j["default_constraints"] = {{"checks", default_constraint_checks()},
                              {"on", p.checks.default_constraints},
                              {"switch", "/checks/default_constraints"}};
  j["selection_rule"] = to_json(s.selection);

  if (s.method == Method::nsga2) j["search"]["nsga2"] = nsga2_json(s, out);  // nsga2_search.hpp
  if (out.screened)  // screen, then refine (screen.hpp): only written for a screened run
    j["search"]["screen"] = {{"coarse_divisor", kCoarseDivisor}, {"designs_screened_out", out.screened_out}};
  // How many designs pass each maker's check (the paper's study does not constrain them).
  nlohmann::json summary = nlohmann::json::object();
  for (const Evaluation& e : out.evaluations)
    for (const CheckResult& c : e.checks) {
      nlohmann::json& row = summary[c.name];
      if (row.is_null()) row = {{"pass", 0}, {"fail", 0}, {"not_evaluable", 0}, {"advisory", c.advisory}};
      row[io::name_of(io::kCheckStatuses, c.status)] = row[io::name_of(io::kCheckStatuses, c.status)].get<int>() + 1;
    }
  j["checks_summary"] = summary;

  nlohmann::json stages = nlohmann::json::array();
  for (const StageOutcome& st : out.stages) {
    nlohmann::json sj = {{"name", st.name}, {"members", st.members},
                         {"tied_sets", st.selection.tied_sets}, {"optimal_set", st.selection.optimal_set},
                         {"explanation", st.selection.explanation}};
    sj["selected"] = st.selection.selected == SelectionResult::npos ? nlohmann::json() : nlohmann::json(st.selection.selected);
    sj["runner_up"] = id_or_null(st.selection.runner_up);
    stages.push_back(sj);
  }
  j["stages"] = stages;
  j["pareto_front"] = out.pareto_front;
  j["front"] = front_json(s, out);  // which set, hypervolume, knee, ε front (front_selection.hpp)
  j["optimal_set"] = out.optimal_set;
  if (out.selected) {
    const Evaluation& sel = out.evaluations[*out.selected];
    j["selected"] = brief(sel, *out.selected);
    j["selected"]["rule"] = to_json(s.selection);
    j["selected"]["explanation"] = out.explanation;
  } else {
    j["selected"] = nullptr;
  }
  if (out.runner_up && out.selected) {
    j["runner_up"] = brief(out.evaluations[*out.runner_up], *out.runner_up);
    j["runner_up"]["margin_of_selected"] = margin(s, out.evaluations[*out.selected], out.evaluations[*out.runner_up]);
  } else {
    j["runner_up"] = nullptr;
  }
  if (ref) {
    nlohmann::json r = brief(out.evaluations[ref->id], ref->id);
    r["label"] = s.reference_label;
    r["in_optimal_set"] = ref->in_optimal_set;
    r["is_selected"] = ref->is_selected;
    r["evaluated_in_final_stage"] = ref->evaluated_in_final_stage;
    if (out.selected) r["margin_of_selected"] = margin(s, out.evaluations[*out.selected], out.evaluations[ref->id]);
    j["reference"] = r;
  } else {
    j["reference"] = nullptr;
  }
  if (!out.nlopt.empty()) {
    nlohmann::json nl = nlohmann::json::array();
    for (const NloptOutcome& n : out.nlopt)
      nl.push_back({{"material", n.material}, {"global_algorithm", n.global_algorithm},
                    {"local_algorithm", n.local_algorithm}, {"global_result", n.global_result},
                    {"global_result_name", n.global_result_name}, {"local_result", n.local_result},
                    {"local_result_name", n.local_result_name}, {"evaluations", n.evaluations},
                    {"continuous_optimum", {{"n", n.n}, {"R", n.R}, {"r", n.r}, {"objective", n.objective}}},
                    {"snapped", n.snapped}});
    j["nlopt"] = nl;
  } else {
    j["nlopt"] = nullptr;
  }
  // Last, once every part that refers to designs by id is written: full detail for those
  // designs, a compact row for the others (compact_rows.hpp).
  const std::size_t n = out.evaluations.size();
  nlohmann::json designs = design_rows(p, s, out, o.full_detail ? std::vector<bool>(n, true) : full_detail_ids(j, n));
  j["reasons_summary"] = reason_counts(designs);
  j["designs"] = std::move(designs);
  return j;
}

namespace {

std::string summary_lines(const nlohmann::json& r, const nlohmann::json& run) {
  std::ostringstream s;
  s.precision(6);
  // The wall time is run metadata: from the run record, else from a file that still holds it.
  const nlohmann::json& tm = run.is_object() && run.contains("timing") ? run.at("timing") : r.value("timing", nlohmann::json());
  s << "problem " << r.at("problem").at("name").get<std::string>() << ": " << r.at("designs").size()
    << " designs evaluated (" << r.at("search").at("method").get<std::string>();
  if (tm.is_object() && tm.contains("wall_s")) s << ", " << tm.at("wall_s").get<double>() << " s";
  s << ")\n";
  for (const auto& st : r.at("stages")) {
    s << "  stage " << st.at("name").get<std::string>() << ": ";
    if (st.at("selected").is_null()) {
      s << "no admissible design\n";
      continue;
    }
    const auto& d = r.at("designs").at(st.at("selected").get<std::size_t>());
    s << "selected " << design_text(d.at("design")) << ", optimal set of " << st.at("optimal_set").size() << "\n";
  }
  if (r.at("selected").is_null()) {
    s << "no admissible design\n";
    return s.str();
  }
  const auto& sel = r.at("selected");
  s << "selected: " << design_text(sel.at("design")) << "  A_w = " << sel.at("A_w").get<double>() << " ± "
    << sel.at("A_w_error").get<double>() << " m·rad, min f_J = " << sel.at("min_fJ") << "\n";
  s << "optimal set (" << r.at("optimal_set").size() << "):";
  for (const auto& id : r.at("optimal_set")) s << " [" << design_text(r.at("designs").at(id.get<std::size_t>()).at("design")) << "]";
  s << "\n";
  if (!r.at("runner_up").is_null()) {
    const auto& ru = r.at("runner_up");
    s << "runner-up: " << design_text(ru.at("design")) << "  A_w = " << ru.at("A_w").get<double>();
    const nlohmann::json m = ru.value("margin_of_selected", nlohmann::json::object());
    if (m.contains("A_w")) s << " (selected ahead by " << m.at("A_w") << " m·rad)";  // when A_w is a criterion
    s << "\n";
  }
  if (!r.at("reference").is_null()) {
    const auto& ref = r.at("reference");
    s << ref.at("label").get<std::string>() << ": " << design_text(ref.at("design")) << "  A_w = "
      << ref.at("A_w").get<double>() << ", in optimal set: " << (ref.at("in_optimal_set").get<bool>() ? "yes" : "no")
      << ", selected: " << (ref.at("is_selected").get<bool>() ? "yes" : "no") << "\n";
  }
  return s.str();
}

}  // namespace

std::string results_summary(const nlohmann::json& r, const nlohmann::json& run) {
  std::string s = verdict(r) + "\n\n" + summary_lines(r, run);
  if (r.contains("reasons_summary") && !r.at("reasons_summary").empty()) {
    s += "why designs are out (designs per rule):\n";
    for (const auto& row : r.at("reasons_summary"))
      s += "  " + std::to_string(row.value("designs", 0)) + " × " + row.value("rule", std::string("?")) + "\n";
  }
  return s;
}


nlohmann::json load_results(const std::string& file) {
  const nlohmann::json j = read_json_file(file);
  if (!j.is_object() || !j.contains("format"))
    throw InputError(input_error_message(file, "/format", j.is_object() ? nlohmann::json(nlohmann::json::value_t::discarded) : j,
                                         "not a springopt results file (no \"format\": \"" + std::string(kResultsFormat) + "\")"));
  if (j.at("format") != kResultsFormat && j.at("format") != kResultsFormatV1)
    throw InputError(input_error_message(file, "/format", j.at("format"),
                                         "unsupported results format (this springopt reads \"" + std::string(kResultsFormat) + "\" and \"" +
                                             kResultsFormatV1 + "\")"));
  validate_results(j, file);
  check_compact_rows(j, file);
  return j;
}

namespace {

// What merge takes from a part's rows: the evaluations of its members (stage 0, in order)
// with their ids, and the design of each compact row (null for a full row), by id.
struct PartRows {
  std::vector<Evaluation> members;
  std::vector<std::size_t> ids;
  std::vector<nlohmann::json> compact_design;
};

PartRows part_rows(const nlohmann::json& part) {
  PartRows r;
  for (std::size_t id : part.at("stages").at(0).at("members").get<std::vector<std::size_t>>())
    r.members.push_back(evaluation_from_json(part.at("designs").at(id))), r.ids.push_back(id);
  for (const nlohmann::json& row : part.at("designs"))
    r.compact_design.push_back(is_compact(row) ? row.at("design") : nlohmann::json());
  return r;
}

// merge_results over the parts without their "designs" (`parts`) and their rows (`rows`).
nlohmann::json merge_parts(const std::vector<nlohmann::json>& parts, std::vector<PartRows> rows,
                           const std::vector<std::string>& files) {
  if (parts.empty()) throw InputError("merge: no partial results given");
  const nlohmann::json& first = parts.front();
  const int count = first.at("search").at("shard").at("count");
  SearchOutcome screened;  // the parts' screening, summed (results_json writes it)
  for (const nlohmann::json& part : parts)
    if (part.at("search").contains("screen")) {
      screened.screened = true;
      screened.screened_out += part.at("search").at("screen").at("designs_screened_out").get<std::size_t>();
    }
  std::vector<int> slot(static_cast<std::size_t>(count), -1);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const nlohmann::json& sh = parts[i].at("search").at("shard");
    if (parts[i].at("problem").at("document") != first.at("problem").at("document"))
      throw InputError(files[i] + ": /problem/document: differs from " + files[0] + "'s: the parts come from different problems");
    if (sh.at("count") != count)
      throw InputError(input_error_message(files[i], "/search/shard/count", sh.at("count"),
                                           "differs from " + files[0] + "'s " + std::to_string(count)));
    const int k = sh.at("index");
    if (k < 0 || k >= count || slot[k] >= 0)
      throw InputError(input_error_message(files[i], "/search/shard/index", sh.at("index"),
                                           k >= 0 && k < count ? "shard given twice (also " + files[slot[k]] + ")" : "out of range"));
    if (parts[i].at("search").at("method") != "enumerate")
      throw InputError(input_error_message(files[i], "/search/method", parts[i].at("search").at("method"), "only enumerations are sharded"));
    slot[k] = static_cast<int>(i);
  }
  for (int k = 0; k < count; ++k)
    if (slot[k] < 0) throw InputError("merge: shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
  // The problem as the parts ran it, with catalogues resolved as they were.
  SearchSpec spec;
  const Problem p = merge_problem(parts, files, &spec);
  // Shard k holds designs k, k + N, k + 2N, … of the space, in order: interleave them back.
  std::size_t total = 0;
  for (const PartRows& r : rows) total += r.members.size();
  SearchOutcome out = std::move(screened);
  std::vector<PartRow> source;  // where each merged design comes from
  for (std::size_t i = 0; i < total; ++i) {
    const std::size_t k = i % count, at = i / count;
    PartRows& r = rows[static_cast<std::size_t>(slot[k])];
    if (at >= r.members.size()) throw InputError(files[slot[k]] + ": holds fewer designs than its shard of the space");
    out.evaluations.push_back(std::move(r.members[at]));
    source.push_back({static_cast<std::size_t>(slot[k]), r.ids[at]});
  }
  std::vector<std::size_t> all(total);
  for (std::size_t i = 0; i < total; ++i) all[i] = i;
  out.stages.push_back({"all", all, {}});
  rank_and_select(spec, all, &out);
  const auto ref = report_reference(p, spec, &out);
  RunOptions detail;  // full detail for every design when the parts were written so
  detail.full_detail = part_detail(parts, files) == "full";
  nlohmann::json j = results_json(p, spec, out, ref, detail);
  std::vector<std::vector<nlohmann::json>> compact(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) compact[i] = std::move(rows[i].compact_design);
  require_full_detail(j, compact, files, source);  // a design needed in full that a part kept compact
  // Every path as the parts recorded it (merge_problem resolved them to absolute paths and
  // checked that every part records the same inputs): the bytes of the one-process run.
  j["problem"]["file"] = first.at("problem").at("file");
  j["problem"]["folder"] = first.at("problem").at("folder");
  j["inputs"] = first.at("inputs");
  j["search"]["source"] = first.at("search").at("source");
  return j;
}

}  // namespace

nlohmann::json merge_results(const std::vector<nlohmann::json>& parts, const std::vector<std::string>& files) {
  std::vector<PartRows> rows;
  for (const nlohmann::json& part : parts) rows.push_back(part_rows(part));
  return merge_parts(parts, std::move(rows), files);
}

nlohmann::json merge_result_files(const std::vector<std::string>& files) {
  std::vector<nlohmann::json> heads;
  std::vector<PartRows> rows;
  for (const std::string& f : files) {  // one part's tree at a time
    nlohmann::json part = load_results(f);
    rows.push_back(part_rows(part));
    part.erase("designs");
    heads.push_back(std::move(part));
  }
  return merge_parts(heads, std::move(rows), files);
}

}  // namespace springopt
