#include "springopt/search.hpp"
#include "springopt/screen.hpp"
#include "springopt/valid.hpp"

#include <nlopt.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "springopt/bounds.hpp"
#include "springopt/front_selection.hpp"
#include "springopt/json_util.hpp"
#include "springopt/nsga2_search.hpp"
#include "springopt/pareto.hpp"
#include "springopt/reasons.hpp"

namespace springopt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


std::string base_dir_of(const Problem& p) {
  if (p.file.empty() || p.file == "<memory>") return ".";
  const std::filesystem::path parent = std::filesystem::path(p.file).parent_path();
  return parent.empty() ? "." : parent.string();
}

std::string resolve(const std::string& base, const std::string& file) {
  const std::filesystem::path f(file);
  return f.is_absolute() ? file : (std::filesystem::path(base) / f).string();
}

void check_figure(const JsonObject& o, const char* key, const std::string& name) {
  const auto& all = figure_names();
  if (std::find(all.begin(), all.end(), name) != all.end()) return;
  std::string list;
  for (const auto& f : all) list += (list.empty() ? "" : ", ") + f;
  o.fail(key, "unknown figure (figures: " + list + ")");
}

Series parse_series_ref(const JsonObject& o, const char* key, const std::string& base,
                        std::string* source) {
  const nlohmann::json& v = o.at(key);
  if (v.is_string()) {
    *source = resolve(base, v.get<std::string>());
    try {
      return load_series(*source);
    } catch (const InputError& e) {
      if (!std::filesystem::is_regular_file(*source))
        o.fail(key, "cannot open series file " + *source);
      throw;
    }
  }
  *source = "inline";
  return parse_series(v, o.where(), o.path_of(key));
}

std::vector<double> bounds_of(const JsonObject& o, const char* key) {
  const nlohmann::json& v = o.at(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    o.fail(key, "must be [lower, upper], two numbers");
  const double lo = v[0].get<double>(), hi = v[1].get<double>();
  if (!(lo > 0.0) || !(hi > lo)) o.fail(key, "must satisfy 0 < lower < upper");
  return {lo, hi};
}

Stage parse_stage(const JsonObject& o) {
  o.allow_only({"name", "vary", "fixed"});
  Stage st;
  st.name = o.string("name");
  const nlohmann::json& vary = o.at("vary");
  static const std::set<std::string> params = {"n", "material", "R", "r"};
  if (!vary.is_array() || vary.empty()) o.fail("vary", "must be a non-empty array of parameter names (n, material, R, r)");
  for (const auto& v : vary) {
    if (!v.is_string() || !params.count(v.get<std::string>()))
      o.fail("vary", "each entry must be one of \"n\", \"material\", \"R\", \"r\"");
    if (std::count(st.vary.begin(), st.vary.end(), v.get<std::string>()))
      o.fail("vary", "lists " + v.get<std::string>() + " twice");
    st.vary.push_back(v.get<std::string>());
  }
  if (o.has("fixed")) {
    const JsonObject f = o.object("fixed");
    for (const char* k : {"n", "material", "R", "r"}) {
      if (!f.has(k)) continue;
      if (std::count(st.vary.begin(), st.vary.end(), k)) f.fail(k, "is also in /vary");
      st.fixed[k] = (std::string(k) == "n" || std::string(k) == "material") ? f.integer(k) : f.positive(k);
    }
    f.allow_only({"n", "material", "R", "r"});
  }
  return st;
}

double param(const Design& d, const std::string& k) {
  if (k == "n") return d.n;
  if (k == "material") return d.material;
  if (k == "R") return d.R;
  return d.r;
}

}  // namespace

std::string design_key(const Design& d) {
  std::ostringstream s;
  s.precision(17);
  s << d.n << '|' << d.material << '|' << d.R << '|' << d.r << '|' << (d.H0 ? *d.H0 : -1.0) << '|' << d.part;
  return s.str();
}

namespace {

// How far a design is from passing a check constraint, for the continuous search: 0 when it
// passes; for a failed check with a value and a limit, the relative distance |value − limit|/|limit|
// (at least 1e-3, so that a fail is never within COBYLA's tolerance); 1 when not evaluable.
// A graded violation lets the optimiser move towards designs that pass (a 0/1 step gives it
// no direction).
double check_violation(const FigureConstraint& c, const Evaluation& e) {
  SearchSpec one;
  one.constraints = {c};
  double v = 0.0;
  for (const Exclusion& x : exclusions(one, e)) {
    const bool graded = x.status == "fail" && std::isfinite(x.value) && std::isfinite(x.limit) && x.limit != 0.0;
    v = std::max(v, graded ? std::max(1e-3, std::abs(x.value - x.limit) / std::abs(x.limit)) : 1.0);
  }
  return v;
}

// Admissible = no reason to be out (reasons.hpp: one definition for both).
bool admissible(const SearchSpec& s, const Evaluation& e) { return exclusions(s, e).empty(); }

class Progress {
 public:
  Progress(bool on, std::size_t total) : on_(on && ::isatty(STDERR_FILENO)), total_(total) {}
  void tick(std::size_t done) {
    if (!on_) return;
    std::lock_guard<std::mutex> lock(m_);
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int width = 40;
    const int fill = total_ ? static_cast<int>(width * done / total_) : width;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu designs %.1f s", std::string(fill, '#').c_str(),
                 std::string(width - fill, ' ').c_str(), done, total_,
                 std::chrono::duration<double>(now - start_).count());
    if (done == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  bool on_;
  std::size_t total_;
  std::mutex m_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

int thread_count(int requested, std::size_t work) {
  int t = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  t = std::max(1, t);
  return static_cast<int>(std::min<std::size_t>(t, std::max<std::size_t>(work, 1)));
}

// Adds the designs not yet evaluated; returns the indices of all of `designs` in out.
std::vector<std::size_t> add_designs(const Problem& p, const std::vector<Design>& designs, int threads,
                                     bool progress, SearchOutcome* out, std::map<std::string, std::size_t>* seen,
                                     const std::function<bool()>& cancel = {}) {
  std::vector<Design> fresh;
  std::set<std::string> fresh_keys;
  for (const Design& d : designs) {
    const std::string key = design_key(d);
    if (!seen->count(key) && fresh_keys.insert(key).second) fresh.push_back(d);
  }
  std::vector<Evaluation> evs = evaluate_designs(p, fresh, threads, progress, cancel);
  for (Evaluation& e : evs) {
    (*seen)[design_key(e.design)] = out->evaluations.size();
    out->evaluations.push_back(std::move(e));
  }
  std::vector<std::size_t> idx;
  for (const Design& d : designs) idx.push_back(seen->at(design_key(d)));
  return idx;
}

// add_designs for an enumeration with screening (screen.hpp); the reference design, if
// enumerated, is always refined.
std::vector<std::size_t> add_screened(const Problem& p, const SearchSpec& s, const std::vector<Design>& designs,
                                      int threads, const RunOptions& o, SearchOutcome* out,
                                      std::map<std::string, std::size_t>* seen) {
  std::vector<Design> fresh;
  std::vector<bool> keep;
  for (const Design& d : designs) {
    const std::string key = design_key(d);
    if (seen->count(key)) continue;
    (*seen)[key] = out->evaluations.size() + fresh.size();
    fresh.push_back(d);
    keep.push_back(s.reference && design_key(*s.reference) == key);
  }
  ScreenReport report;
  std::vector<Evaluation> evs = evaluate_screened(p, s, fresh, keep, threads, o.progress, o.cancel, &report);
  for (Evaluation& e : evs) out->evaluations.push_back(std::move(e));
  out->screened = true;
  out->screened_out += report.designs - report.refined;
  std::vector<std::size_t> idx;
  for (const Design& d : designs) idx.push_back(seen->at(design_key(d)));
  return idx;
}

// select() names designs by candidate position ("design 3"); rename them to evaluation ids.
std::string relabel_designs(const std::string& text, const std::vector<std::size_t>& ids) {
  static const std::regex word("design (\\d+)");
  std::string out;
  auto it = std::sregex_iterator(text.begin(), text.end(), word);
  std::size_t last = 0;
  for (; it != std::sregex_iterator(); ++it) {
    out += text.substr(last, it->position() - last);
    const std::size_t k = std::stoul((*it)[1].str());
    out += "design " + std::to_string(k < ids.size() ? ids[k] : k);
    last = it->position() + it->length();
  }
  return out + text.substr(last);
}

std::vector<std::size_t> admissible_of(const SearchOutcome& out, const std::vector<std::size_t>& idx) {
  std::vector<std::size_t> a;
  for (std::size_t i : idx)
    if (out.admissible[i]) a.push_back(i);
  return a;
}

StageOutcome make_stage(const SearchSpec& s, const SearchOutcome& out, const std::string& name,
                        const std::vector<std::size_t>& members) {
  StageOutcome st;
  st.name = name;
  st.members = members;
  const std::vector<std::size_t> cand = admissible_of(out, members);
  if (!cand.empty() && s.selection.kind != SelectionRule::Kind::lexicographic) {
    st.selection = select_on_front(s, out.evaluations, cand);  // front rules: front_selection.hpp
  } else if (!cand.empty()) {
    st.selection = select_evaluations(s.selection, out.evaluations, cand);
  } else {
    st.selection.explanation = "no admissible design in this stage";
  }
  return st;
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

// ---- NLopt -------------------------------------------------------------------------------

nlopt::algorithm algorithm_by_name(const std::string& name, const std::string& where) {
  static const std::map<std::string, nlopt::algorithm> known = {
      {"GN_DIRECT", nlopt::GN_DIRECT},       {"GN_DIRECT_L", nlopt::GN_DIRECT_L},
      {"GN_CRS2_LM", nlopt::GN_CRS2_LM},     {"GN_ISRES", nlopt::GN_ISRES},
      {"GN_ESCH", nlopt::GN_ESCH},           {"LN_COBYLA", nlopt::LN_COBYLA},
      {"LN_BOBYQA", nlopt::LN_BOBYQA},       {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD},
      {"LN_SBPLX", nlopt::LN_SBPLX}};
  auto it = known.find(name);
  if (it == known.end()) throw InputError(where + ": unknown NLopt algorithm \"" + name + "\"");
  return it->second;
}

const char* result_name(int r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    case nlopt::FAILURE: return "FAILURE";
    case nlopt::INVALID_ARGS: return "INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP: return "FORCED_STOP";
  }
  return "UNKNOWN";
}

// The continuous objective at (n, R, r): the primary objective with n relaxed to a real
// by linear interpolation between the neighbouring whole numbers of coils, and the
// constraints as penalties (for the global phase) or returned separately (local phase).
struct ContinuousModel {
  const Problem& p;
  const SearchSpec& s;
  int material;
  int calls = 0;

  Evaluation at(int n, double R, double r) {
    Design d;
    d.n = n;
    d.material = material;
    d.R = R;
    d.r = r;
    return evaluate_design(p, d, "nlopt");
  }
  // Returns (objective to maximise, worst constraint violation ≥ 0).
  std::pair<double, double> operator()(const std::vector<double>& x) {
    ++calls;
    // A local method fed extreme values may propose a non-finite point: score it as the
    // worst point rather than casting NaN to int (which reads as n = INT_MIN).
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) return {-kWorst, kWorst};
    const double n = std::clamp(x[0], s.continuous.n_lo, s.continuous.n_hi);
    const int lo = static_cast<int>(std::floor(n));
    const double t = n - lo;
    const Evaluation a = at(lo, x[1], x[2]);
    const Evaluation b = t > 0.0 ? at(lo + 1, x[1], x[2]) : a;
    const Objective& obj = s.objectives.front();
    // sign · figure, interpolated in n ("larger is better" for sign = +1, "smaller" for
    // −1); an undefined figure (NaN) is the worst value for either sign, and finite, so
    // that the optimisers' arithmetic stays finite.
    auto lerp = [&](const std::string& f, double sign) {
      const double fa = figure(a, f), fb = figure(b, f);
      return (1.0 - t) * (std::isnan(fa) ? -kWorst : sign * fa) + t * (std::isnan(fb) ? -kWorst : sign * fb);
    };
    const double v = lerp(obj.figure, obj.maximise ? 1.0 : -1.0);
    double viol = 0.0;
    for (const FigureConstraint& c : s.constraints) {
      if (!c.check.empty()) {  // a maker's check: violation 1 where it fails, interpolated in n
        const double fa = check_violation(c, a), fb = check_violation(c, b);
        viol = std::max(viol, (1.0 - t) * fa + t * fb);
        continue;
      }
      // value − F for ">=", F − value for "<=": sign · value − sign · F.
      const double sign = c.at_least ? 1.0 : -1.0;
      const double g = sign * c.value - lerp(c.figure, sign);
      viol = std::max(viol, g / std::max(std::abs(c.value), 1e-300));
    }
    return {v, viol};
  }
  static constexpr double kWorst = 1e30;  ///< |score| of an undefined figure
};

struct CallbackState {
  ContinuousModel* model;
  nlopt::opt* opt;
  std::exception_ptr error;
  bool penalise;
  double scale;
};

// NLopt swallows exceptions thrown in callbacks (docs/STYLE.md, rule 10): keep it, stop, rethrow.
double nlopt_objective(unsigned, const double* x, double*, void* data) {
  auto* st = static_cast<CallbackState*>(data);
  try {
    const auto [v, viol] = (*st->model)(std::vector<double>(x, x + 3));
    return st->penalise ? v - st->scale * viol : v;
  } catch (...) {
    st->error = std::current_exception();
    st->opt->force_stop();
    return 0.0;
  }
}

double nlopt_constraint(unsigned, const double* x, double*, void* data) {
  auto* st = static_cast<CallbackState*>(data);
  try {
    return (*st->model)(std::vector<double>(x, x + 3)).second;
  } catch (...) {
    st->error = std::current_exception();
    st->opt->force_stop();
    return 0.0;
  }
}

// Runs one NLopt phase. The callbacks keep the first exception and force a stop; it is
// rethrown here as it was (docs/STYLE.md, rule 10). A round-off stop keeps the best point found.
nlopt::result optimize_keeping_errors(nlopt::opt& opt, CallbackState& st, std::vector<double>* x, double* best) {
  nlopt::result r = nlopt::FAILURE;
  try {
    r = opt.optimize(*x, *best);
  } catch (const nlopt::forced_stop&) {
    r = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::exception&) {
    if (!st.error) throw;
  }
  if (st.error) std::rethrow_exception(st.error);
  return r;
}

// Nearest series values below and above x (one value if x is a series value or out of range).
std::vector<double> bracket(std::vector<double> values, double x) {
  std::sort(values.begin(), values.end());
  auto hi = std::lower_bound(values.begin(), values.end(), x);
  std::vector<double> out;
  if (hi != values.end()) out.push_back(*hi);
  if (hi != values.begin() && (hi == values.end() || *hi != x)) out.push_back(*(hi - 1));
  return out;
}

void run_nlopt(const Problem& p, const SearchSpec& s, const RunOptions& o, SearchOutcome* out,
               std::map<std::string, std::size_t>* seen, std::vector<std::size_t>* candidates) {
  const ContinuousSpace& cs = s.continuous;
  for (int material : cs.materials) {
    ContinuousModel model{p, s, material};
    NloptOutcome no;
    no.material = material;
    no.global_algorithm = s.nlopt.global;
    no.local_algorithm = s.nlopt.local;
    const std::vector<double> lb = {cs.n_lo, cs.R_lo, cs.r_lo}, ub = {cs.n_hi, cs.R_hi, cs.r_hi};
    std::vector<double> x = {0.5 * (lb[0] + ub[0]), 0.5 * (lb[1] + ub[1]), 0.5 * (lb[2] + ub[2])};
    double best = 0.0;
    {
      nlopt::opt g(algorithm_by_name(s.nlopt.global, p.file + ": /search/nlopt/global"), 3);
      CallbackState st{&model, &g, nullptr, true, 0.0};
      // Penalty scale: a 100 % constraint violation costs the whole objective range seen.
      st.scale = std::abs(model(x).first) + 1e-300;
      g.set_lower_bounds(lb);
      g.set_upper_bounds(ub);
      g.set_max_objective(nlopt_objective, &st);
      g.set_maxeval(s.nlopt.max_evals_global);
      const nlopt::result r = optimize_keeping_errors(g, st, &x, &best);
      no.global_result = r;
      no.global_result_name = result_name(r);
    }
    {
      nlopt::opt l(algorithm_by_name(s.nlopt.local, p.file + ": /search/nlopt/local"), 3);
      const bool cobyla = s.nlopt.local == "LN_COBYLA";
      CallbackState st{&model, &l, nullptr, !cobyla, std::abs(best) + 1e-300};
      l.set_lower_bounds(lb);
      l.set_upper_bounds(ub);
      l.set_max_objective(nlopt_objective, &st);
      if (cobyla && !s.constraints.empty()) l.add_inequality_constraint(nlopt_constraint, &st, 1e-6);
      l.set_maxeval(s.nlopt.max_evals_local);
      l.set_xtol_rel(s.nlopt.xtol_rel);
      const nlopt::result r = optimize_keeping_errors(l, st, &x, &best);
      no.local_result = r;
      no.local_result_name = result_name(r);
    }
    no.evaluations = model.calls;
    no.n = x[0];
    no.R = x[1];
    no.r = x[2];
    no.objective = best;
    // Snap: every combination of the nearest catalogue values around the optimum.
    std::vector<Design> snap;
    for (double n : bracket(std::vector<double>(cs.snap.n.begin(), cs.snap.n.end()), x[0]))
      for (double R : bracket(cs.snap.R, x[1]))
        for (double r : bracket(cs.snap.r, x[2])) {
          Design d;
          d.n = static_cast<int>(n);
          d.material = material;
          d.R = R;
          d.r = r;
          if (r < R) snap.push_back(d);
        }
    no.snapped = add_designs(p, snap, o.threads > 0 ? o.threads : s.threads, o.progress, out, seen, o.cancel);
    candidates->insert(candidates->end(), no.snapped.begin(), no.snapped.end());
    out->nlopt.push_back(no);
  }
}

}  // namespace

// ---- Selection over evaluations -------------------------------------------------------------

SelectionResult select_evaluations(const SelectionRule& rule, const std::vector<Evaluation>& evs,
                                   const std::vector<std::size_t>& candidates) {
  std::vector<std::vector<double>> values, errors;
  std::vector<std::vector<std::array<double, 2>>> intervals;
  for (const Criterion& c : rule.criteria) {
    std::vector<double> v, e;
    std::vector<std::array<double, 2>> iv;
    for (std::size_t i : candidates) {
      v.push_back(figure(evs[i], c.figure));
      e.push_back(figure_error(evs[i], c.figure));
      if (c.tie.kind == TieRule::Kind::tolerance) iv.push_back(figure_interval(evs[i], c.figure));
    }
    values.push_back(v);
    errors.push_back(e);
    intervals.push_back(iv);
  }
  SelectionResult r = select(rule, values, errors, intervals);
  // Map candidate positions back to evaluation indices.
  for (auto& set : r.tied_sets)
    for (auto& i : set) i = candidates[i];
  for (auto& i : r.optimal_set) i = candidates[i];
  for (auto& i : r.ranking) i = candidates[i];
  r.selected = candidates[r.selected];
  if (r.runner_up) r.runner_up = candidates[*r.runner_up];
  r.explanation = relabel_designs(r.explanation, candidates);
  return r;
}

bool ties_on(const Criterion& c, const Evaluation& a, const Evaluation& b) {
  const double x = figure(a, c.figure), y = figure(b, c.figure);
  if (c.tie.kind == TieRule::Kind::tolerance) {
    if (std::isnan(x) || std::isnan(y)) return std::isnan(x) && std::isnan(y);
    const auto ia = figure_interval(a, c.figure), ib = figure_interval(b, c.figure);
    return x == y || overlaps(ia[0], ia[1], ib[0], ib[1]);
  }
  return ties(c.tie, x, y, figure_error(a, c.figure), figure_error(b, c.figure));
}

// ---- Specification -------------------------------------------------------------------------

SearchSpec parse_search(const Problem& p) {
  const std::string where = p.file;
  const std::string base = base_dir_of(p);
  const JsonObject root(p.raw, where, "");
  SearchSpec s;
  const JsonObject so = root.object("search");
  so.allow_only({"space", "method", "stages", "nlopt", "nsga2", "threads"});
  const JsonObject sp = so.object("space");
  const std::string kind = sp.choice("kind", {"product", "stock", "continuous"}, "");
  if (kind.empty()) sp.fail("kind", "required: \"product\", \"stock\" or \"continuous\"");
  if (kind == "product") {
    sp.allow_only({"kind", "series"});
    s.kind = SpaceKind::product;
    s.series = parse_series_ref(sp, "series", base, &s.space_source);
    const std::vector<Design> all = expand(s.series);
    check_materials(all, p.materials, s.space_source == "inline" ? where + ": /search/space/series" : s.space_source);
  } else if (kind == "stock") {
    sp.allow_only({"kind", "file", "columns", "delimiter", "decimal", "max_errors", "rate_tolerance"});
    s.kind = SpaceKind::stock;
    s.space_source = resolve(base, sp.string("file"));
    if (!std::filesystem::is_regular_file(s.space_source))
      sp.fail("file", "cannot open stock list " + s.space_source);
    StockListOptions options = parse_stock_options(sp, base);
    options.materials = &p.materials;
    s.stock = load_stock_list(s.space_source, options);
    check_materials(designs_of(s.stock), p.materials, s.space_source);
  } else {
    sp.allow_only({"kind", "materials", "n", "R", "r", "snap_series"});
    s.kind = SpaceKind::continuous;
    const nlohmann::json& mats = sp.at("materials");
    if (!mats.is_array() || mats.empty()) sp.fail("materials", "must be a non-empty array of material ids");
    for (const auto& m : mats) {
      if (!m.is_number_integer() || !find_material(p.materials, m.get<int>()))
        sp.fail("materials", "each entry must be a known material id");
      s.continuous.materials.push_back(m.get<int>());
    }
    const auto n = bounds_of(sp, "n"), R = bounds_of(sp, "R"), r = bounds_of(sp, "r");
    if (n[0] < 1.0) sp.fail("n", "lower bound must be >= 1 coil");
    if (r[1] >= R[0]) sp.fail("r", "upper bound must be below the lower bound of R (wire radius < coil radius)");
    // Every corner of the box must be a spring the bounds admit (bounds.hpp).
    for (double nn : n)
      for (double RR : R)
        for (double rr : r)
          if (const auto v = bounds::spring_violation(nn, RR, rr, p.free_height))
            sp.fail(v.key.c_str(), "the corner n = " + std::to_string(nn) + ", R = " + std::to_string(RR) + ", r = " +
                                       std::to_string(rr) + " breaks a bound: " + v.key + " " + v.rule);
    s.continuous.n_lo = n[0], s.continuous.n_hi = n[1];
    s.continuous.R_lo = R[0], s.continuous.R_hi = R[1];
    s.continuous.r_lo = r[0], s.continuous.r_hi = r[1];
    s.continuous.snap = parse_series_ref(sp, "snap_series", base, &s.space_source);
  }
  const std::string method = so.choice("method", {"enumerate", "staged", "nlopt", "nsga2"}, "enumerate");
  s.method = method == "staged" ? Method::staged : method == "nlopt" ? Method::nlopt
           : method == "nsga2" ? Method::nsga2 : Method::enumerate;
  parse_nsga2(so, &s);  // nsga2_search.hpp
  if ((s.method == Method::nlopt) != (s.kind == SpaceKind::continuous))
    so.fail("method", "\"nlopt\" goes with a continuous space, and a continuous space needs \"nlopt\"");
  if (s.method == Method::staged) {
    if (s.kind != SpaceKind::product) so.fail("method", "\"staged\" needs a product space (the series gives each stage's values)");
    const nlohmann::json& stages = so.at("stages");
    if (!stages.is_array() || stages.empty()) so.fail("stages", "must be a non-empty array of stages");
    for (std::size_t i = 0; i < stages.size(); ++i)
      s.stages.push_back(parse_stage(JsonObject(stages[i], where, "/search/stages/" + std::to_string(i))));
  } else if (so.has("stages")) {
    so.fail("stages", "only a \"staged\" search has stages");
  }
  if (so.has("nlopt")) {
    const JsonObject no = so.object("nlopt");
    no.allow_only({"global", "local", "max_evals_global", "max_evals_local", "xtol_rel"});
    s.nlopt.global = no.string("global", s.nlopt.global);
    s.nlopt.local = no.string("local", s.nlopt.local);
    algorithm_by_name(s.nlopt.global, where + ": /search/nlopt/global");
    algorithm_by_name(s.nlopt.local, where + ": /search/nlopt/local");
    if (s.nlopt.global.rfind("GN_", 0) != 0) no.fail("global", "must be a global derivative-free method (GN_...)");
    if (s.nlopt.local.rfind("LN_", 0) != 0) no.fail("local", "must be a local derivative-free method (LN_...)");
    s.nlopt.max_evals_global = no.integer("max_evals_global", s.nlopt.max_evals_global);
    s.nlopt.max_evals_local = no.integer("max_evals_local", s.nlopt.max_evals_local);
    if (s.nlopt.max_evals_global < 1 || s.nlopt.max_evals_global > 100000) no.fail("max_evals_global", "must be in [1, 100000]");
    if (s.nlopt.max_evals_local < 1 || s.nlopt.max_evals_local > 100000) no.fail("max_evals_local", "must be in [1, 100000]");
    s.nlopt.xtol_rel = no.positive("xtol_rel", s.nlopt.xtol_rel);
  }
  s.threads = so.integer("threads", 0);
  if (s.threads < 0 || s.threads > 1024) so.fail("threads", "must be in [0, 1024] (0 = all cores)");

  // Objectives for the Pareto front (default: A_w and min_fJ, both maximised).
  if (root.has("objectives")) {
    const nlohmann::json& arr = root.at("objectives");
    if (!arr.is_array() || arr.empty()) root.fail("objectives", "must be a non-empty array");
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const JsonObject o(arr[i], where, "/objectives/" + std::to_string(i));
      o.allow_only({"figure", "sense", "reference"});
      Objective ob;
      ob.figure = o.string("figure");
      check_figure(o, "figure", ob.figure);
      ob.maximise = o.choice("sense", {"max", "min"}, "max") == "max";
      if (o.has("reference")) ob.reference = o.number("reference");
      s.objectives.push_back(ob);
    }
  } else {
    s.objectives = {{"A_w", true, std::nullopt}, {"min_fJ", true, std::nullopt}};
  }
  if (root.has("constraints")) {
    const nlohmann::json& arr = root.at("constraints");
    if (!arr.is_array()) root.fail("constraints", "must be an array");
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const JsonObject o(arr[i], where, "/constraints/" + std::to_string(i));
      FigureConstraint c;
      c.source = o.path();
      if (o.has("check")) {
        o.allow_only({"check"});
        c.check = o.string("check");
        const auto& names = check_names();
        if (c.check != "all" && std::find(names.begin(), names.end(), c.check) == names.end()) {
          std::string list = "all";
          for (const auto& n : names) list += ", " + n;
          o.fail("check", "unknown check (checks: " + list + ")");
        }
        s.constraints.push_back(c);
        continue;
      }
      o.allow_only({"figure", "op", "value", "check"});
      c.figure = o.string("figure");
      check_figure(o, "figure", c.figure);
      const std::string op = o.choice("op", {">=", "<="}, "");
      if (op.empty()) o.fail("op", "required: \">=\" or \"<=\"");
      c.at_least = op == ">=";
      c.value = o.number("value");
      s.constraints.push_back(c);
    }
  }
  // The maker's checks that decide whether a spring works at all (unless /checks switches
  // them off): appended after the problem's own constraints.
  for (const FigureConstraint& c : default_constraints(p.checks.default_constraints, s.constraints))
    s.constraints.push_back(c);
  if (root.has("selection")) {
    s.selection = parse_selection(root.at("selection"), where, "/selection");
    for (std::size_t i = 0; i < s.selection.criteria.size(); ++i) {
      const JsonObject c(root.at("selection").at("criteria")[i], where, "/selection/criteria/" + std::to_string(i));
      check_figure(c, "figure", s.selection.criteria[i].figure);
      if (s.selection.criteria[i].tie.kind == TieRule::Kind::tolerance && !p.tolerances)
        c.object("tie").fail("kind", "a \"tolerance\" tie needs the problem's /tolerances block (docs/TOLERANCES.md)");
      if (s.selection.criteria[i].tie.kind == TieRule::Kind::error_estimate &&
          !figure_has_error(s.selection.criteria[i].figure))
        JsonObject(c.at("tie"), where, c.path_of("tie")).fail("kind", "\"error_estimate\" needs a figure with an error estimate; " +
                   s.selection.criteria[i].figure + " has none (docs/FIGURES.md)");
    }
    check_front_rule(s, JsonObject(root.at("selection"), where, "/selection"));
  } else {  // the paper's rule: larger workspace first, larger min f_J second
    s.selection.criteria = {{"A_w", true, {TieRule::Kind::error_estimate, 0.0}},
                            {"min_fJ", true, {TieRule::Kind::none, 0.0}}};
  }
  if (root.has("reference")) {
    const JsonObject r = root.object("reference");
    r.allow_only({"label", "design"});
    s.reference_label = r.string("label", "reference");
    s.reference = parse_design_object(r.object("design"), p);
  }
  return s;
}

// ---- Running -------------------------------------------------------------------------------

std::vector<Evaluation> evaluate_designs(const Problem& p, const std::vector<Design>& designs, int threads,
                                         bool progress) {
  return evaluate_designs(p, designs, threads, progress, {});
}

std::vector<Evaluation> evaluate_designs(const Problem& p, const std::vector<Design>& designs, int threads,
                                         bool progress, const std::function<bool()>& cancel) {
  for (std::size_t i = 0; i < designs.size(); ++i)  // validate all before any work
    make_spring(p, designs[i], "design " + std::to_string(i) + (designs[i].part.empty() ? "" : " (part " + designs[i].part + ")"));
  std::vector<Evaluation> out(designs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  Progress bar(progress, designs.size());
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= designs.size() || failed) return;
      try {
        if (cancel && cancel()) throw Cancelled();
        out[i] = evaluate_design(p, designs[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      bar.tick(++done);
    }
  };
  const int n = thread_count(threads, designs.size());
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

bool meets_constraints(const SearchSpec& s, const Evaluation& e) { return admissible(s, e); }

void update_admissible(const SearchSpec& s, SearchOutcome* out) {
  out->admissible.resize(out->evaluations.size());
  for (std::size_t i = 0; i < out->evaluations.size(); ++i) out->admissible[i] = admissible(s, out->evaluations[i]);
}

void rank_and_select(const SearchSpec& s, const std::vector<std::size_t>& candidates, SearchOutcome* out) {
  const std::size_t N = out->evaluations.size();
  out->admissible.assign(N, false);
  for (std::size_t i = 0; i < N; ++i) out->admissible[i] = admissible(s, out->evaluations[i]);
  // Pareto over the admissible designs; an undefined figure (NaN) counts as the worst.
  std::vector<std::size_t> adm;
  std::vector<std::vector<double>> pts;
  for (std::size_t i = 0; i < N; ++i) {
    if (!out->admissible[i]) continue;
    std::vector<double> v;
    for (const Objective& ob : s.objectives) {
      const double f = figure(out->evaluations[i], ob.figure);
      v.push_back(std::isnan(f) ? -std::numeric_limits<double>::infinity() : (ob.maximise ? f : -f));
    }
    adm.push_back(i);
    pts.push_back(v);
  }
  out->pareto_front.clear();
  out->pareto_rank.assign(N, -1);
  out->crowding.assign(N, kNaN);
  if (!adm.empty()) {
    for (std::size_t k : non_dominated_front(pts)) out->pareto_front.push_back(adm[k]);
    const std::vector<int> ranks = non_dominated_ranks(pts);
    int max_rank = 0;
    for (std::size_t k = 0; k < adm.size(); ++k) {
      out->pareto_rank[adm[k]] = ranks[k];
      max_rank = std::max(max_rank, ranks[k]);
    }
    for (int r = 0; r <= max_rank; ++r) {
      std::vector<std::size_t> members;
      std::vector<std::vector<double>> front;
      for (std::size_t k = 0; k < adm.size(); ++k)
        if (ranks[k] == r) members.push_back(adm[k]), front.push_back(pts[k]);
      const std::vector<double> cd = crowding_distance(front);
      for (std::size_t k = 0; k < members.size(); ++k) out->crowding[members[k]] = cd[k];
    }
  }
  const StageOutcome fin = make_stage(s, *out, "final", candidates);
  out->optimal_set = fin.selection.optimal_set;
  out->selected.reset();
  out->runner_up.reset();
  if (fin.selection.selected != SelectionResult::npos) out->selected = fin.selection.selected;
  out->runner_up = fin.selection.runner_up;
  out->explanation = fin.selection.explanation;
  // Re-derive each stage's selection with the final admissibility.
  for (StageOutcome& st : out->stages) st = make_stage(s, *out, st.name, st.members);
}

SearchOutcome run_search(const Problem& p, const SearchSpec& s, const RunOptions& o) {
  require_valid(o, "run_search", "run options");
  require_valid(p.joint, "run_search", "joint");
  require_valid(p.limits, "run_search", "limits");
  require_valid(p.model.spring, "run_search", "spring options");
  require_valid(p.model.workspace, "run_search", "workspace options");
  if (o.screen && s.method != Method::enumerate)
    throw std::invalid_argument("run_search: run options: screen: applies to the enumerate method only");
  if (s.method == Method::nsga2) require_valid(s.nsga2, "run_search", "NSGA-II settings");
  if (s.method == Method::nlopt) require_valid(s.nlopt, "run_search", "NLopt settings");
  const auto t0 = std::chrono::steady_clock::now();
  SearchOutcome out;
  std::map<std::string, std::size_t> seen;
  const int threads = o.threads > 0 ? o.threads : s.threads;
  out.threads = thread_count(threads, 1u << 20);
  std::vector<std::size_t> candidates;
  auto shard = [&](std::vector<Design> all) {
    if (o.shard_count <= 1) return all;
    std::vector<Design> part;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (static_cast<int>(i % o.shard_count) == o.shard_index) part.push_back(all[i]);
    return part;
  };
  if (s.method == Method::enumerate) {
    const std::vector<Design> all = shard(s.kind == SpaceKind::stock ? designs_of(s.stock) : expand(s.series));
    candidates = o.screen ? add_screened(p, s, all, threads, o, &out, &seen)
                          : add_designs(p, all, threads, o.progress, &out, &seen, o.cancel);
    out.stages.push_back({"all", candidates, {}});
  } else if (s.method == Method::staged) {
    std::optional<Design> prev;
    for (const Stage& st : s.stages) {
      const std::vector<std::size_t> idx = add_designs(p, stage_designs(s, st, prev, p), threads, o.progress, &out, &seen, o.cancel);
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
  } else if (s.method == Method::nsga2) {
    candidates = run_nsga2(s, o, &out, [&](const std::vector<Design>& ds) {
      return add_designs(p, ds, threads, false, &out, &seen, o.cancel);
    });
    out.stages.push_back({"nsga2", candidates, {}});
  } else {
    run_nlopt(p, s, o, &out, &seen, &candidates);
    out.stages.push_back({"snapped", candidates, {}});
  }
  rank_and_select(s, candidates, &out);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace springopt
