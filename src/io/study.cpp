// The JSON side of the study's modules (io/study.hpp): NSGA-II's settings and record, the
// front rule's parse-time checks and the "front" object, and the reasons' Exclusion.
#include <cmath>

#include "springopt/figures.hpp"
#include "springopt/io/study.hpp"
#include "springopt/io/values.hpp"

namespace springopt {

void parse_nsga2(const JsonObject& so, SearchSpec* s) {
  if (!so.has("nsga2")) return;
  if (s->method != Method::nsga2) so.fail("nsga2", "only a search with \"method\": \"nsga2\" has NSGA-II settings");
  const JsonObject o = so.object("nsga2");
  o.allow_only({"population", "max_evaluations", "max_generations", "seed", "cr", "eta_c", "m", "eta_m"});
  Nsga2Spec& n = s->nsga2;
  n.population = o.integer("population", n.population);
  if (n.population < 8 || n.population > 4096 || n.population % 4) o.fail("population", "must be a multiple of 4 in [8, 4096]");
  n.max_evaluations = o.integer("max_evaluations", n.max_evaluations);
  if (n.max_evaluations < 1 || n.max_evaluations > 10000000) o.fail("max_evaluations", "must be in [1, 10000000]");
  n.max_generations = o.integer("max_generations", n.max_generations);
  if (n.max_generations < 1 || n.max_generations > 1000000) o.fail("max_generations", "must be in [1, 1000000]");
  const int seed = o.integer("seed", static_cast<int>(n.seed));
  if (seed < 0) o.fail("seed", "must be >= 0");
  n.seed = static_cast<unsigned>(seed);
  n.cr = o.number("cr", n.cr);
  if (!(n.cr >= 0.0 && n.cr < 1.0)) o.fail("cr", "must be in [0, 1)");
  n.eta_c = o.number("eta_c", n.eta_c);
  if (!(n.eta_c >= 1.0 && n.eta_c < 100.0)) o.fail("eta_c", "must be in [1, 100)");
  n.m = o.number("m", n.m);
  if (!(n.m >= 0.0 && n.m <= 1.0)) o.fail("m", "must be in [0, 1]");
  n.eta_m = o.number("eta_m", n.eta_m);
  if (!(n.eta_m >= 1.0 && n.eta_m < 100.0)) o.fail("eta_m", "must be in [1, 100)");
}

nlohmann::json nsga2_json(const SearchSpec& s, const SearchOutcome& out) {
  nlohmann::json h = nlohmann::json::array();
  for (const auto& [u, c] : out.nsga2_history) h.push_back({u, c});
  return {{"population", s.nsga2.population}, {"seed", s.nsga2.seed},
          {"max_evaluations", s.nsga2.max_evaluations}, {"max_generations", s.nsga2.max_generations},
          {"generations", out.nsga2_history.empty() ? 0 : out.nsga2_history.size() - 1},
          {"unique_evaluations", out.nsga2_history.empty() ? 0 : out.nsga2_history.back().first},
          {"fitness_calls", out.nsga2_history.empty() ? 0 : out.nsga2_history.back().second},
          {"history", h},
          {"counted", "unique_evaluations: designs evaluated by the model (each once, cached by design key); "
                      "fitness_calls: what NSGA-II asked for, repeats included"}};
}

void check_front_rule(const SearchSpec& s, const JsonObject& sel) {
  if (s.selection.kind == SelectionRule::Kind::lexicographic) return;
  if (s.method == Method::staged) sel.fail("rule", "a front rule needs one final set; staged searches select lexicographically");
  if (s.selection.epsilon_front)
    for (const Objective& o : s.objectives)
      if (!(o.figure->error != nullptr))
        sel.fail("front", "\"epsilon\" needs an error estimate for every objective; " + o.figure.name() +
                              " has none (docs/FIGURES.md)");
}

nlohmann::json front_json(const SearchSpec& s, const SearchOutcome& out) {
  using nlohmann::json;
  const FrontSummary f = front_summary(s, out);
  auto num_or_null = [](double v) { return std::isfinite(v) ? json(v) : json(); };
  json j;
  j["objectives"] = json::array();
  for (const Objective& o : s.objectives) j["objectives"].push_back({{"figure", o.figure.name()}, {"sense", o.maximise ? "max" : "min"}});
  j["of"] = f.of;
  j["members"] = f.members;
  json dominated = json::array();
  for (const auto& [m, i] : f.dominated_by) dominated.push_back({{"member", m}, {"dominated_by", i}});
  j["dominated_by_designs_outside_it"] = dominated;
  if (!f.members.empty()) {
    j["knee"] = f.knee ? json(*f.knee) : json();
    if (!f.knee) j["knee_note"] = f.knee_note;
    j["compromise"] = *f.compromise;
  } else {
    j["knee"] = nullptr;
    j["compromise"] = nullptr;
  }
  if (f.hypervolume) {
    const FrontSummary::Hypervolume& h = *f.hypervolume;
    j["hypervolume"] = {{"value", h.value},
                        {"reference", h.reference},
                        {"reference_source", h.declared ? "declared in /objectives/*/reference"
                                                        : "derived: the front's nadir moved by 10 % of its range"},
                        {"algorithm", h.algorithm}};
  } else {
    j["hypervolume"] = nullptr;
  }
  if (f.epsilon_front) {
    j["epsilon_front"] = *f.epsilon_front;
  } else {
    j["epsilon_front"] = nullptr;
    j["epsilon_front_note"] = f.epsilon_front_note;
  }
  json corr = json::array();
  for (const FrontSummary::Correlation& c : f.rank_correlations)
    corr.push_back({{"a", c.a}, {"b", c.b}, {"designs", c.designs}, {"spearman", num_or_null(c.spearman)},
                    {"kendall_tau_b", num_or_null(c.kendall_tau_b)}});
  j["rank_correlations"] = corr;
  return j;
}

nlohmann::json to_json(const Exclusion& x) {
  nlohmann::json j = {{"kind", x.kind},       {"name", x.name},         {"value", number_or_null(x.value)},
                      {"limit", number_or_null(x.limit)}, {"relation", x.relation}, {"status", x.status},
                      {"rule", x.rule},       {"source", x.source}};
  if (!x.unit.empty()) j["unit"] = x.unit;
  return j;
}

nlohmann::json to_json(const std::vector<Exclusion>& xs) {
  return json_array_of(xs);
}

}  // namespace springopt
