#include "springopt/work_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace springopt {

namespace {
// A number in 6 significant digits for the messages (text.hpp's g6 is a layer above physics).
std::string g6(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}
}  // namespace

double map_cell_bytes() { return static_cast<double>(sizeof(MapRow)) + 120.0; }

double work_per_pose(const SpringOptions& s, double n) {
  const double nodes = s.integral == CoilIntegral::gauss_legendre ? s.quadrature_nodes : 1.0;
  return std::ceil(std::max(n, 1.0)) * nodes + kPoseOverhead;
}

std::int64_t section_budget(const SpringOptions& s, const WorkspaceOptions& w, double n) {
  const double per_section = (w.ny + 1.0) * work_per_pose(s, n);
  const double fit = std::floor(kWorkLimit / per_section);
  const std::int64_t by_limit = fit >= 1e15 ? std::int64_t(1e15) : static_cast<std::int64_t>(fit);
  return w.max_sections > 0 ? std::min(w.max_sections, by_limit) : by_limit;
}

std::string work_rule(const SpringOptions& s, const WorkspaceOptions& w, double n) {
  const double first = 6.0 * w.ntheta + 2.0;
  if (static_cast<double>(section_budget(s, w, n)) >= first) return "";
  const double work = first * (w.ny + 1.0) * work_per_pose(s, n);
  const bool gauss = s.integral == CoilIntegral::gauss_legendre;
  return "the workspace analysis would declare " + g6(work) + " coil-node evaluations in its first pass alone ((6 ntheta + 2) = " +
         g6(first) + " sections x (ny + 1) = " + std::to_string(w.ny + 1) + " poses x (ceil(n) = " + g6(std::ceil(n)) + " coils" +
         (gauss ? " x " + std::to_string(s.quadrature_nodes) + " quadrature nodes" : std::string()) + " + " + g6(kPoseOverhead) +
         " for the pose)), more than the limit " +
         g6(kWorkLimit) + " (docs/PERFORMANCE.md, \"Work budget\"): lower " +
         (gauss ? "quadrature_nodes, " : "") + "ny or ntheta";
}

std::string map_rule(long long ny, long long ntheta) {
  const double rows = (ny + 1.0) * (ntheta + 1.0);  // the grid's nodes, ends included
  const double bytes = rows * map_cell_bytes();
  if (bytes <= kMapMemoryLimit) return "";
  return std::to_string(ny) + " x " + std::to_string(ntheta) + " cells (" + g6(rows) + " grid poses) would hold about " + g6(bytes / 1e9) + " GB (" +
         g6(map_cell_bytes()) + " bytes a pose), more than the limit of 1 GiB (docs/PERFORMANCE.md, \"Work budget\"): "
         "lower --ny or --ntheta";
}

}  // namespace springopt
