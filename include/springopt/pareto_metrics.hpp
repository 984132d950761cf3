// Measures and choices on a Pareto front (docs/SELECTION.md, "Front rules"): exact
// hypervolume in 1, 2 and 3 objectives, ε-dominance that uses each figure's error
// estimate, and the knee and compromise points. Same conventions as pareto.hpp: every
// objective is MAXIMISED; ragged input, dimension 0 or NaN throws std::invalid_argument.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace springopt {

/// Hypervolume of the region dominated by `pts` and dominating the reference point `ref`
/// (maximisation: the union of the boxes [ref, p]). Points not strictly above `ref` in every
/// objective add nothing. Exact: 1-D the best value, 2-D a sort-and-sweep O(N log N), 3-D
/// HSO slicing (While et al. 2006: slices along the third objective, each an exact 2-D
/// sweep) O(N² log N). Throws std::invalid_argument for 4 or more objectives, a size
/// mismatch, a NaN or an infinite coordinate of `ref`.
double hypervolume(const std::vector<std::vector<double>>& pts, const std::vector<double>& ref);

/// ε-dominance with per-objective tolerances tol[k] = err_a[k] + err_b[k] (≥ 0): `a`
/// dominates `b` when it is not worse beyond the tolerance in any objective,
/// a[k] ≥ b[k] − tol[k], and better beyond it in at least one, a[k] > b[k] + tol[k]. Two
/// designs closer than their errors in every objective are not ordered; with zero errors
/// this is ordinary dominance. Antisymmetric (a ≻ b excludes b ≻ a).
bool eps_dominates(const std::vector<double>& a, const std::vector<double>& b,
                   const std::vector<double>& err_a, const std::vector<double>& err_b);

/// Indices (ascending) of the points no other point ε-dominates. errs[i] holds the error
/// estimates of pts[i] (same shape, ≥ 0). O(M N²).
std::vector<std::size_t> eps_non_dominated(const std::vector<std::vector<double>>& pts,
                                           const std::vector<std::vector<double>>& errs);

/// Objectives normalised over `front`: 1 at the front's best value, 0 at its worst; an
/// objective with zero range is 0 for every point.
std::vector<std::vector<double>> normalise_front(const std::vector<std::vector<double>>& front);

/// Knee: the point with the largest sum of normalised objectives, i.e. the farthest from
/// the hyperplane through the extremes in 2-D (the line joining the two ends of the front).
/// Score = that sum. Ties: the lower index. Front must be non-empty.
std::vector<double> knee_scores(const std::vector<std::vector<double>>& front);
/// The knee of `front`, if it has one: the index of the point with the largest knee score,
/// provided that point is not an extreme of the front (best in some objective among points
/// with that objective's range non-zero) and its score beats every extreme's by more than
/// rounding (1e-12; the scores are sums of at most a few numbers in [0, 1]). A front that is
/// straight, or bends away from the ideal point (concave), has no knee: its best knee scores
/// are its ends. Empty → none.
std::optional<std::size_t> knee_point(const std::vector<std::vector<double>>& front);
/// Compromise: the point nearest (Euclidean) to the ideal point (1, …, 1) of the normalised
/// objectives. Score = −distance (larger is better). Ties: the lower index.
std::vector<double> compromise_scores(const std::vector<std::vector<double>>& front);

/// Spearman's ρ (Pearson on mid-ranks) and Kendall's τ_b of two samples of equal size ≥ 2;
/// NaN when a sample is constant.
double spearman(const std::vector<double>& a, const std::vector<double>& b);
double kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace springopt
