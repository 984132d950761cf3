// run_search: the strategies (enumerate, staged, NSGA-II, NLopt) over the shared archive
// of evaluations, then the Pareto ranks and the selection (select.cpp).
#include <algorithm>
#include <chrono>
#include <optional>

#include "internal.hpp"
#include "springopt/nsga2_search.hpp"
#include "springopt/valid.hpp"

namespace springopt {
namespace search_detail {
namespace {

double param(const Design& d, const std::string& k) {
  if (k == "n") return d.n;
  if (k == "material") return d.material;
  if (k == "R") return d.R;
  return d.r;
}

std::vector<Design> stage_designs(const SearchSpec& s, const Stage& st, const std::optional<Design>& prev,
                                  const Problem& p) {
  auto value_of = [&](const std::string& k) -> double {
    auto it = st.fixed.find(k);
    if (it != st.fixed.end()) return it->second;
    if (!prev) throw InputError(p.file + ": /search/stages: stage \"" + st.name + "\" neither varies nor fixes " + k +
                                " and has no previous stage to take it from");
    return param(*prev, k);
  };
  auto list = [&](const std::string& k) -> std::vector<double> {
    if (std::count(st.vary.begin(), st.vary.end(), k)) {
      if (k == "n") return std::vector<double>(s.series.n.begin(), s.series.n.end());
      if (k == "material") return std::vector<double>(s.series.material.begin(), s.series.material.end());
      return k == "R" ? s.series.R : s.series.r;
    }
    return {value_of(k)};
  };
  std::vector<Design> out;
  for (double n : list("n"))
    for (double m : list("material"))
      for (double R : list("R"))
        for (double r : list("r")) {
          Design d;
          d.n = static_cast<int>(n);
          d.material = static_cast<int>(m);
          d.R = R;
          d.r = r;
          out.push_back(d);
        }
  return out;
}

}  // namespace

std::vector<std::size_t> run_enumerate(const SearchSpec& s, Archive& a) {
  const RunOptions& o = a.options();
  std::vector<Design> all = s.kind == SpaceKind::stock ? designs_of(s.stock) : expand(s.series);
  if (o.shard_count > 1) {  // this shard's share: index % shard_count == shard_index
    std::vector<Design> part;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (static_cast<int>(i % o.shard_count) == o.shard_index) part.push_back(all[i]);
    all = std::move(part);
  }
  const std::vector<std::size_t> candidates = a.add(all);
  a.outcome().stages.push_back({"all", candidates, {}});
  return candidates;
}

std::vector<std::size_t> run_staged(const SearchSpec& s, Archive& a) {
  const Problem& p = a.problem();
  SearchOutcome& out = a.outcome();
  std::optional<Design> prev;
  std::vector<std::size_t> candidates;
  for (const Stage& st : s.stages) {
    const std::vector<std::size_t> idx = a.add(stage_designs(s, st, prev, p));
    out.admissible.assign(out.evaluations.size(), false);
    for (std::size_t i = 0; i < out.evaluations.size(); ++i) out.admissible[i] = admissible(s, out.evaluations[i]);
    const StageOutcome so = make_stage(s, out, st.name, idx);
    const bool last = &st == &s.stages.back();
    if (so.selection.selected == SelectionResult::npos && !last)
      throw InputError(p.file + ": /search/stages: stage \"" + st.name + "\" has no admissible design, so the next stage has no design to start from");
    if (so.selection.selected != SelectionResult::npos) prev = out.evaluations[so.selection.selected].design;
    out.stages.push_back(so);
    candidates = idx;
  }
  return candidates;
}

}  // namespace search_detail

SearchOutcome run_search(const Problem& p, const SearchSpec& s, const RunOptions& o) {
  using namespace search_detail;
  require_valid(o, "run_search", "run options");
  require_valid(p.joint, "run_search", "joint");
  require_valid(p.limits, "run_search", "limits");
  require_valid(p.model.spring, "run_search", "spring options");
  require_valid(p.model.workspace, "run_search", "workspace options");
  if (s.method == Method::nsga2) require_valid(s.nsga2, "run_search", "NSGA-II settings");
  if (s.method == Method::nlopt) require_valid(s.nlopt, "run_search", "NLopt settings");
  const auto t0 = std::chrono::steady_clock::now();
  SearchOutcome out;
  const int threads = o.threads > 0 ? o.threads : s.threads;
  out.threads = thread_count(threads, 1u << 20);
  Archive archive(p, o, threads, &out);
  std::vector<std::size_t> candidates;
  switch (s.method) {
    case Method::enumerate: candidates = run_enumerate(s, archive); break;
    case Method::staged: candidates = run_staged(s, archive); break;
    case Method::nsga2:
      candidates = run_nsga2(s, o, &out, [&](const std::vector<Design>& ds) { return archive.add(ds, false); });
      out.stages.push_back({"nsga2", candidates, {}});
      break;
    case Method::nlopt:
      candidates = run_nlopt(s, archive);
      out.stages.push_back({"snapped", candidates, {}});
      break;
  }
  rank_and_select(s, candidates, &out);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace springopt
