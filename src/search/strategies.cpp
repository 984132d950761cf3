// The table of strategies (internal.hpp): one row per method, with the spaces it searches,
// the check of its settings and its run. run_search reads it; so do the problem parser (which
// space goes with which method) and the results writer (through the method's name).
#include "internal.hpp"
#include "springopt/enum_names.hpp"
#include "springopt/valid.hpp"

namespace springopt::search_detail {

// ---- The strategies, one file each: run_NAME(const SearchSpec&, Archive&) proposes designs,
// adds them to the archive and returns the candidates of the final selection, recording its
// stage(s), its record and its stop in the outcome.

/// Every design of the space (product series or stock list), this shard's share only.
std::vector<std::size_t> run_enumerate(const SearchSpec& s, Archive& a);
/// The paper's staged search: each stage varies some parameters over the series and takes
/// the others from the previous stage's selection (docs/SEARCH.md, "Staged").
std::vector<std::size_t> run_staged(const SearchSpec& s, Archive& a);
/// The continuous search (docs/SEARCH.md, "NLopt"): per material a global then a local
/// phase, then the snapped catalogue neighbours are evaluated exactly; each material's
/// record goes to outcome().record (NloptRecord).
std::vector<std::size_t> run_nlopt(const SearchSpec& s, Archive& a);
/// Seeded NSGA-II over a product or stock space (docs/SEARCH.md, "NSGA-II"): the
/// variables are the space's (DesignSpace::decode), so every child is a catalogue design;
/// its history goes to outcome().record (Nsga2Record).
std::vector<std::size_t> run_nsga2(const SearchSpec& s, Archive& a);

namespace {

template <class Settings>
void check_settings(const SearchSpec& s) {
  require_valid(s.settings<Settings>(), "run_search", (std::string(io::name_of(io::kMethods, s.method())) + " settings").c_str());
}

}  // namespace

const std::vector<Strategy>& strategies() {
  static const std::vector<Strategy> table = {
      {Method::enumerate, {SpaceKind::product, SpaceKind::stock}, check_settings<EnumerateSettings>, run_enumerate},
      {Method::staged, {SpaceKind::product}, check_settings<StagedSettings>, run_staged},
      {Method::nlopt, {SpaceKind::continuous}, check_settings<NloptSpec>, run_nlopt},
      {Method::nsga2, {SpaceKind::product, SpaceKind::stock}, check_settings<Nsga2Spec>, run_nsga2},
  };
  return table;
}

const Strategy& strategy_of(Method m) {
  for (const Strategy& s : strategies())
    if (s.method == m) return s;
  throw std::logic_error("strategy_of: a method without a row in the table of strategies");
}

std::string strategies_for(SpaceKind k) {
  std::string list;
  for (const Strategy& s : strategies())
    for (SpaceKind sk : s.spaces)
      if (sk == k) list += (list.empty() ? "\"" : " or \"") + std::string(io::name_of(io::kMethods, s.method)) + "\"";
  return list;
}

std::string space_names(const std::vector<SpaceKind>& kinds) {
  std::string list;
  for (SpaceKind k : kinds) list += (list.empty() ? "" : " or ") + std::string(io::name_of(io::kSpaceKinds, k));
  return list;
}

}  // namespace springopt::search_detail

namespace springopt {

StrategySettings default_settings(Method m) {
  switch (m) {
    case Method::staged: return StagedSettings{};
    case Method::nlopt: return NloptSpec{};
    case Method::nsga2: return Nsga2Spec{};
    case Method::enumerate: break;
  }
  return EnumerateSettings{};
}

}  // namespace springopt
