// A consumer of an installed springopt (tests/consumer/run.cmake builds it against a tree
// installed into a temporary prefix): evaluates the paper's design and checks its axial
// rate against the closed form G d^4 / (8 D^3 n), D = 2R, d = 2r, written out here; and links
// the report's library (springopt::report) by asking it for a program that does not exist.
#include <cmath>
#include <cstdio>

#include <springopt/io/load.hpp>
#include <springopt/evaluate.hpp>
#include <springopt/figures.hpp>
#include <springopt/report.hpp>
#include <springopt/version.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: consumer PROBLEM.json\n"), 2;
  const springopt::Problem p = springopt::load_problem(argv[1]);
  const springopt::Evaluation e = springopt::evaluate_design(p, springopt::parse_design("n=10,material=4,R=0.015,r=0.0015"));
  const double G = springopt::find_material(p.materials, 4)->G, D = 2 * 0.015, d = 2 * 0.0015, n = 10;
  const double expected = G * std::pow(d, 4) / (8 * std::pow(D, 3) * n), rate = springopt::figure(e, "rate_model");
  std::printf("springopt %s: A_w = %.7g m*rad, rate_model = %.6g N/m, closed form %.6g N/m\n", SPRINGOPT_VERSION,
              e.workspace.A_w, rate, expected);
  const bool report_linked = springopt::find_program("/nonexistent/springopt-consumer-gnuplot").empty();
  return std::abs(rate - expected) <= 1e-12 * expected && e.workspace.A_w > 0 && report_linked ? 0 : 1;
}
