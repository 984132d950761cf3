// The validity rules of the search's option structs (the `valid` members declared in
// search.hpp: each strategy's settings and RunOptions), the ranges the problem parser
// enforces (docs/PROBLEM-FORMAT.md, docs/SEARCH.md). run_search refuses an invalid one
// through the table of strategies (strategies.cpp).
#include <string>

#include "../valid_rules.hpp"
#include "springopt/search.hpp"

namespace springopt {
using valid_detail::Rules;

bool NloptSpec::valid(std::string* why) const {
  Rules c(why);
  c.that(!global.empty(), "global", 0, "must name an NLopt algorithm")
      .that(!local.empty(), "local", 0, "must name an NLopt algorithm")
      .in("max_evals_global", max_evals_global, 1, 1e7)
      .in("max_evals_local", max_evals_local, 1, 1e7)
      .that(xtol_rel > 0.0 && xtol_rel < 1.0, "xtol_rel", xtol_rel, "must be in (0, 1)");
  return c.ok();
}

bool EnumerateSettings::valid(std::string*) const { return true; }

bool StagedSettings::valid(std::string* why) const {
  Rules c(why);
  c.that(!stages.empty(), "stages", 0, "must hold at least one stage");
  for (const Stage& st : stages) c.that(!st.vary.empty(), "stages", 0, "each stage must vary at least one variable");
  return c.ok();
}

bool Nsga2Spec::valid(std::string* why) const {
  Rules c(why);
  c.that(population >= 8 && population <= 4096 && population % 4 == 0, "population", population,
         "must be a multiple of 4 in [8, 4096]")
      .in("max_evaluations", max_evaluations, 1, 1e7)
      .that(max_evaluations >= population, "max_evaluations", max_evaluations,
            "must be at least population (the initial population is evaluated whole)")
      .in("max_generations", max_generations, 1, 1e6)
      .that(cr >= 0.0 && cr < 1.0, "cr", cr, "must be in [0, 1)")
      .that(eta_c >= 1.0 && eta_c < 100.0, "eta_c", eta_c, "must be in [1, 100)")
      .in("m", m, 0.0, 1.0)
      .that(eta_m >= 1.0 && eta_m < 100.0, "eta_m", eta_m, "must be in [1, 100)");
  return c.ok();
}

bool RunOptions::valid(std::string* why) const {
  Rules c(why);
  c.in("threads", threads, 0, 1024).in("shard_count", shard_count, 1, 1e6).that(
      shard_index >= 0 && shard_index < shard_count, "shard_index", shard_index, "must be in [0, shard_count)");
  return c.ok();
}

}  // namespace springopt
