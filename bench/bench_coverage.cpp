// Coverage of the A_w error estimate (issue 13, docs/PERFORMANCE.md "Error estimates").
// Not a Google Benchmark: for every design of a product problem it runs analyse_workspace
// at each tolerance and at a converged reference, and reports per tolerance
//   coverage  = share of designs with |A_w − A_w_ref| <= A_w_error,
//   worst and median of |A_w − A_w_ref| / A_w_error,
//   poses per design (median, max) and thread CPU time per design (median, max, max/median).
// The reference is the same engine at a much tighter setting (options below); its own error
// is checked against a second, independent reference setting (different initial θ panels and
// y grid) and reported.
//
// Run (from the repository root, after building with -DSPRINGOPT_BUILD_BENCH=ON):
//   nice build/bench_coverage [problems/zhang2020-full.json] [--threads 2]
//        [--tols 1e-3,1e-4,1e-5,1e-6,1e-7,1e-8] [--csv per-design.csv] [--only n,material,R,r]
//        [--grid-everywhere]
// --grid-everywhere: the runs under test scan every section on the y grid
// (WorkspaceOptions::predicted_sections = false); the references always do.
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "springopt/io/load.hpp"
#include "springopt/catalogue.hpp"
#include "springopt/problem.hpp"
#include "springopt/search.hpp"
#include "springopt/workspace.hpp"

using namespace springopt;

namespace {

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Run {
  WorkspaceResult w;
  double cpu_s = 0.0;
};

Run run(const Problem& p, const Spring& s, const WorkspaceOptions& wo) {
  const double t0 = thread_cpu_s();
  Run r;
  r.w = analyse_workspace(p.joint, s, p.limits, p.model.spring, wo);
  r.cpu_s = thread_cpu_s() - t0;
  return r;
}

// Runs fn(i) for i in [0, n) on `threads` threads.
template <class F>
void parallel_for(std::size_t n, int threads, F fn) {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (std::size_t i; (i = next++) < n;) fn(i);
    });
  for (auto& th : pool) th.join();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[k];
}

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = "problems/zhang2020-full.json", csv;
  int threads = 2;
  std::vector<double> tols{1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  std::vector<double> only;
  bool predict = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--threads") threads = std::stoi(next());
    else if (a == "--tols") tols = parse_list(next());
    else if (a == "--csv") csv = next();
    else if (a == "--only") only = parse_list(next());
    else if (a == "--grid-everywhere") predict = false;
    else file = a;
  }
  const Problem p = load_problem(file);
  const SearchSpec spec = parse_search(p);
  std::vector<Design> all = expand(spec.series), designs;
  std::vector<Spring> springs;
  for (const Design& d : all) {
    if (only.size() == 4 && !(d.n == only[0] && d.material == static_cast<int>(only[1]) && d.R == only[2] && d.r == only[3]))
      continue;
    try {
      springs.push_back(make_spring(p, d));
      designs.push_back(d);
    } catch (const std::exception&) {  // r >= R and similar: not a design
    }
  }
  const std::size_t N = designs.size();
  const WorkspaceOptions base = p.model.workspace;
  // Reference: 4x the initial θ panels, 2x the y grid, tolerance 1e-10, depth 20.
  // Check reference: 3x the panels, 3x the y grid (no shared section positions except the ends).
  WorkspaceOptions ref = base, chk = base;
  ref.ntheta = 4 * base.ntheta, ref.ny = 2 * base.ny, ref.area_rel_tol = 1e-10, ref.max_depth = 20;
  chk.ntheta = 3 * base.ntheta, chk.ny = 3 * base.ny, chk.area_rel_tol = 1e-10, chk.max_depth = 20;
  // Both scan every section on the y grid: a structure that predicted sections miss (an
  // island between sections of one structure) is then an error the coverage counts.
  ref.predicted_sections = chk.predicted_sections = false;
  std::vector<Run> R(N), C(N);
  std::vector<std::vector<Run>> T(tols.size(), std::vector<Run>(N));
  std::fprintf(stderr, "%zu designs, %d threads\n", N, threads);
  parallel_for(N, threads, [&](std::size_t i) {
    R[i] = run(p, springs[i], ref);
    C[i] = run(p, springs[i], chk);
    for (std::size_t t = 0; t < tols.size(); ++t) {
      WorkspaceOptions wo = base;
      wo.area_rel_tol = tols[t];
      wo.predicted_sections = predict;
      T[t][i] = run(p, springs[i], wo);
    }
  });
  // The reference's own error.
  double ref_rel = 0.0, ref_abs = 0.0, ref_est = 0.0, ref_cpu_max = 0.0;
  std::vector<double> ref_cpu;
  for (std::size_t i = 0; i < N; ++i) {
    const double d = std::abs(R[i].w.A_w - C[i].w.A_w);
    ref_abs = std::max(ref_abs, d);
    if (R[i].w.A_w > 0) ref_rel = std::max(ref_rel, d / R[i].w.A_w);
    ref_est = std::max(ref_est, R[i].w.A_w_error);
    ref_cpu.push_back(R[i].cpu_s);
    ref_cpu_max = std::max(ref_cpu_max, R[i].cpu_s);
  }
  std::printf("problem %s, %zu designs; base ny=%d ntheta=%d max_depth=%d; %s\n", file.c_str(), N, base.ny,
              base.ntheta, base.max_depth, predict ? "predicted sections" : "the y grid in every section");
  std::printf("reference: ny=%d ntheta=%d tol=%g depth=%d; check: ny=%d ntheta=%d\n", ref.ny, ref.ntheta,
              ref.area_rel_tol, ref.max_depth, chk.ny, chk.ntheta);
  std::printf("reference vs check: max |diff| %.2e m rad (max relative %.2e); max reference estimate %.2e;"
              " reference CPU per design median %.3f s, max %.3f s\n",
              ref_abs, ref_rel, ref_est, quantile(ref_cpu, 0.5), ref_cpu_max);
  std::printf("\n| tol | coverage | misses | worst err/est | median err/est | max rel. error | poses median | poses max |"
              " CPU/design median [ms] | max [ms] | max/median | stopped by floor / depth / budget |"
              " sections: predicted / failed / all |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t t = 0; t < tols.size(); ++t) {
    std::size_t covered = 0, n_floor = 0, n_depth = 0, n_budget = 0;
    long long n_pred = 0, n_failed = 0, n_sec = 0;
    std::vector<double> ratio, poses, cpu;
    double worst = 0.0, max_rel = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const WorkspaceResult& w = T[t][i].w;
      const double err = std::abs(w.A_w - R[i].w.A_w);
      if (err <= w.A_w_error) ++covered;
      const double q = w.A_w_error > 0 ? err / w.A_w_error : (err > 0 ? INFINITY : 0.0);
      ratio.push_back(q);
      worst = std::max(worst, q);
      if (R[i].w.A_w > 0) max_rel = std::max(max_rel, err / R[i].w.A_w);
      poses.push_back(static_cast<double>(w.poses_evaluated));
      cpu.push_back(T[t][i].cpu_s);
      n_floor += w.panels_at_floor > 0;
      n_depth += w.panels_at_depth > 0;
      n_budget += w.panels_at_budget > 0;
      n_pred += w.sections_predicted, n_failed += w.predictions_failed, n_sec += w.sections_evaluated;
    }
    const double cmed = quantile(cpu, 0.5), cmax = *std::max_element(cpu.begin(), cpu.end());
    std::printf("| %g | %.2f %% | %zu | %.3g | %.3g | %.2e | %.0f | %.0f | %.2f | %.1f | %.1f | %zu / %zu / %zu | %lld / %lld / %lld |\n", tols[t],
                100.0 * covered / N, N - covered, worst, quantile(ratio, 0.5), max_rel, quantile(poses, 0.5),
                *std::max_element(poses.begin(), poses.end()), 1e3 * cmed, 1e3 * cmax, cmax / cmed, n_floor, n_depth,
                n_budget, n_pred, n_failed, n_sec);
  }
  if (!csv.empty()) {
    FILE* f = std::fopen(csv.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "cannot write %s\n", csv.c_str());
      return 2;
    }
    std::fprintf(f, "n,material,R,r,A_w_ref,A_w_ref_error,A_w_check,tol,A_w,A_w_error,error,poses,cpu_s,floor,depth,budget\n");
    for (std::size_t t = 0; t < tols.size(); ++t)
      for (std::size_t i = 0; i < N; ++i) {
        const WorkspaceResult& w = T[t][i].w;
        std::fprintf(f, "%g,%d,%g,%g,%.15g,%.3g,%.15g,%g,%.15g,%.3g,%.3g,%lld,%.4f,%lld,%lld,%lld\n", designs[i].n,
                     designs[i].material, designs[i].R, designs[i].r, R[i].w.A_w, R[i].w.A_w_error, C[i].w.A_w, tols[t],
                     w.A_w, w.A_w_error, std::abs(w.A_w - R[i].w.A_w), static_cast<long long>(w.poses_evaluated),
                     T[t][i].cpu_s, static_cast<long long>(w.panels_at_floor), static_cast<long long>(w.panels_at_depth),
                     static_cast<long long>(w.panels_at_budget));
      }
    std::fclose(f);
  }
  return 0;
}
