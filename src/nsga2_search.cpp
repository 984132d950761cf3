#include "springopt/nsga2_search.hpp"
#include "springopt/valid.hpp"

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/default_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <cmath>
#include <map>
#include <memory>

#include "springopt/front_selection.hpp"

namespace springopt {
namespace {

constexpr double kWorst = 1e30;  ///< fitness of an inadmissible design or an undefined figure

// What the pagmo problem shares across its copies (pagmo copies problems freely).
struct Shared {
  const SearchSpec* spec = nullptr;
  const SearchOutcome* out = nullptr;
  std::function<std::vector<std::size_t>(const std::vector<Design>&)> add;
  std::vector<std::size_t> asked;               ///< unique, first-asked order
  std::map<std::size_t, bool> asked_set;
  int calls = 0;
};

Design design_at(const SearchSpec& s, const double* x) {
  auto idx = [](double v, std::size_t size) {
    const long k = std::lround(v);
    return static_cast<std::size_t>(std::clamp<long>(k, 0, static_cast<long>(size) - 1));
  };
  if (s.kind == SpaceKind::stock) return designs_of({s.stock[idx(x[0], s.stock.size())]}).front();
  Design d;
  d.n = s.series.n[idx(x[0], s.series.n.size())];
  d.material = s.series.material[idx(x[1], s.series.material.size())];
  d.R = s.series.R[idx(x[2], s.series.R.size())];
  d.r = s.series.r[idx(x[3], s.series.r.size())];
  return d;
}

// pagmo minimises: fitness = −(oriented objectives); inadmissible or undefined → kWorst.
pagmo::vector_double fitness_of(const SearchSpec& s, const SearchOutcome& out, std::size_t id) {
  pagmo::vector_double f(s.objectives.size(), kWorst);
  if (!out.admissible.empty() && id < out.admissible.size() && !out.admissible[id]) return f;
  const std::vector<double> v = objective_vector(s, out.evaluations[id]);
  for (std::size_t k = 0; k < v.size(); ++k)
    if (std::isfinite(v[k])) f[k] = -v[k];
  return f;
}

struct CatalogueProblem {
  std::shared_ptr<Shared> sh;
  std::size_t dim() const { return sh->spec->kind == SpaceKind::stock ? 1 : 4; }
  pagmo::vector_double::size_type get_nobj() const { return sh->spec->objectives.size(); }
  pagmo::vector_double::size_type get_nix() const { return dim(); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const SearchSpec& s = *sh->spec;
    if (s.kind == SpaceKind::stock) return {{0.0}, {static_cast<double>(s.stock.size() - 1)}};
    return {{0, 0, 0, 0},
            {double(s.series.n.size() - 1), double(s.series.material.size() - 1), double(s.series.R.size() - 1),
             double(s.series.r.size() - 1)}};
  }
  // A batch: the new designs are evaluated together (in parallel, through `add`).
  pagmo::vector_double batch(const pagmo::vector_double& dvs) const {
    const SearchSpec& s = *sh->spec;
    const std::size_t d = dim(), n = dvs.size() / d;
    std::vector<Design> ds;
    for (std::size_t i = 0; i < n; ++i) ds.push_back(design_at(s, dvs.data() + i * d));
    const std::vector<std::size_t> ids = sh->add(ds);
    sh->calls += static_cast<int>(n);
    pagmo::vector_double f;
    for (std::size_t id : ids) {
      if (!sh->asked_set.count(id)) sh->asked_set[id] = true, sh->asked.push_back(id);
      const pagmo::vector_double fi = fitness_of(s, *sh->out, id);
      f.insert(f.end(), fi.begin(), fi.end());
    }
    return f;
  }
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return batch(x); }
};

struct CatalogueBfe {
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    return p.extract<CatalogueProblem>()->batch(dvs);
  }
};

}  // namespace

std::vector<std::size_t> run_nsga2(const SearchSpec& s, const RunOptions& o, SearchOutcome* out,
                                   const std::function<std::vector<std::size_t>(const std::vector<Design>&)>& add) {
  require_valid(s.nsga2, "run_nsga2", "NSGA-II settings");
  require_valid(o, "run_nsga2", "run options");
  auto sh = std::make_shared<Shared>();
  sh->spec = &s;
  sh->out = out;
  // Admissibility of the new designs is needed for their fitness: rank_and_select sets it
  // for all at the end; here it is computed as they arrive.
  sh->add = [&, out](const std::vector<Design>& ds) {
    std::vector<std::size_t> ids = add(ds);
    update_admissible(s, out);
    return ids;
  };
  pagmo::problem prob{CatalogueProblem{sh}};
  const pagmo::bfe bfe{CatalogueBfe{}};
  pagmo::population pop{prob, bfe, static_cast<pagmo::population::size_type>(s.nsga2.population), s.nsga2.seed};
  pagmo::nsga2 algo(1u, s.nsga2.cr, s.nsga2.eta_c, s.nsga2.m, s.nsga2.eta_m, s.nsga2.seed);
  algo.set_bfe(bfe);
  // pop holds its own copy of the problem, which shares `sh`.
  out->nsga2_history.push_back({static_cast<int>(out->evaluations.size()), sh->calls});
  // A generation evaluates at most `population` new designs: stop before it could pass the budget.
  for (int g = 0; g < s.nsga2.max_generations &&
                  static_cast<int>(out->evaluations.size()) + s.nsga2.population <= s.nsga2.max_evaluations; ++g) {
    pop = algo.evolve(pop);
    out->nsga2_history.push_back({static_cast<int>(out->evaluations.size()), sh->calls});
  }
  return sh->asked;
}

}  // namespace springopt
