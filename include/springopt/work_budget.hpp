// Bounded work for every valid input (issue 30; docs/PERFORMANCE.md, "Work budget").
//
// One workspace analysis costs, for each pose it evaluates, one compliance term per
// active coil and quadrature node (the closed form counts one node) and the pose's own
// kinematics and tensions: its unit of work is a coil-node evaluation, and a pose costs
// ceil(n) × nodes + kPoseOverhead of them. Nearly every pose is a grid pose of a θ
// section (ny + 1 of them a section: the paper's design at the defaults evaluates 9,305
// poses in 373 sections, 25 a section), so the work of an analysis is declared as
//     sections × (ny + 1) × (ceil(n) × nodes + kPoseOverhead)
// and kept within kWorkLimit by a section budget (WorkspaceOptions::max_sections, the
// smaller of the problem's and the limit's). Options whose first pass alone (6·ntheta + 2
// sections) would exceed the limit are refused before any work.
#pragma once

#include <cstdint>
#include <string>

#include "springopt/spring.hpp"
#include "springopt/workspace.hpp"

namespace springopt {

/// The most coil-node evaluations at grid poses that one analysis may declare: 2.5e8, about
/// 30 CPU-seconds at the rates measured on this project's 2-core machine (a Gauss-Legendre
/// node 0.12 µs: 200 nodes, n = 10, 9,304 poses in 2.24 s; a closed-form pose at n = 10,
/// 0.47 µs: 1,544,915 poses in 0.72 s). A paper's design declares 725 a section, so its
/// budget (345,000 sections) is far above the 373 it uses.
constexpr double kWorkLimit = 2.5e8;
/// A pose's own cost in coil-node evaluations: 0.47 µs / 0.12 µs, less the 10 coils of
/// the measurement, rounded up.
constexpr double kPoseOverhead = 4.0;

/// The most memory a `map` may hold (its rows and its CSV text): 1 GiB.
constexpr double kMapMemoryLimit = 1073741824.0;
/// The bytes a map pose takes: its MapRow and about 120 bytes of CSV text.
double map_cell_bytes();

/// Coil-node evaluations of one pose: ceil(n) × (quadrature_nodes for gauss_legendre, else 1)
/// + kPoseOverhead.
double work_per_pose(const SpringOptions& s, double n);

/// The section budget of one analysis: the most sections whose declared work fits
/// kWorkLimit, or the options' max_sections if that is smaller (and not 0).
std::int64_t section_budget(const SpringOptions& s, const WorkspaceOptions& w, double n);

/// "" if the first pass fits the limit (section_budget >= 6·ntheta + 2), else the rule:
/// "the analysis would declare W coil-node evaluations in its first pass alone (...), more
/// than the limit 2.5e8 (...)".
std::string work_rule(const SpringOptions& s, const WorkspaceOptions& w, double n);

/// "" if a map of ny × ntheta cells ((ny + 1)(ntheta + 1) poses) fits kMapMemoryLimit, else the rule.
std::string map_rule(long long ny, long long ntheta);

}  // namespace springopt
