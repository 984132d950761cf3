// The pose-level data of one design that the report's design figures draw (docs/REPORT.md,
// "The figures"): its workspace map over a (θ, y) grid of the problem's domain, with the
// reason, the spring index f, the joint index f_J and the cable tensions at every node, and
// its cable tensions along y at one θ. A results file does not hold these (it holds the
// figures of the adaptive workspace analysis), so they are computed from the problem by
// design_maps(), a pure function of its arguments, and handed to write_report (report.hpp),
// which draws them and never runs the model itself.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "springopt/evaluate.hpp"
#include "springopt/parallel.hpp"
#include "springopt/problem.hpp"
#include "springopt/search.hpp"
#include "springopt/workspace.hpp"

namespace springopt {

/// The grids of design_maps(). The defaults give the paper's resolution.
struct DesignMapOptions {
  int ny = 120;                   ///< y cells of the map, in [2, 2000] (nodes: ny + 1)
  int ntheta = 148;               ///< θ cells of the map, in [2, 2000] (nodes: ntheta + 1)
  /// θ of the tension curve [rad], finite (paper: −36°); outside the problem's θ range the
  /// middle of the range is used instead, and a note says so.
  double tension_theta = -0.628;
  int tension_samples = 601;      ///< y samples of the tension curve, in [11, 100000]
  int threads = 0;                ///< threads for the map, ≥ 0 (0 = all cores)
  /// Progress of the map: task "workspace map of WHO", one item a θ-chunk (parallel.hpp).
  /// Empty: none. The library never prints; the CLI draws it.
  ProgressFn progress;
  /// True when every field is in its range; else false with "FIELD: RULE (value V)" in *why.
  bool valid(std::string* why = nullptr) const;
};

/// One node of a workspace map.
struct MapNode {
  double theta = 0.0;  ///< [rad]
  double y = 0.0;      ///< [m]
  Reason reason = Reason::outside_range;  ///< the first feasibility rule the pose violates
  /// Spring stiffness index f of K at the pose, feasible or not (eq. 14) [SI]; NaN if undefined.
  double f = std::numeric_limits<double>::quiet_NaN();
  /// Joint stiffness index f_J of K_J (eqs. 20–23) [SI]; NaN unless the pose is feasible.
  double fJ = std::numeric_limits<double>::quiet_NaN();
  /// Cable tensions [N]; NaN at a singular pose.
  double T1 = std::numeric_limits<double>::quiet_NaN(), T2 = std::numeric_limits<double>::quiet_NaN();
};

/// One sample of the tension curve (the pose (y, DesignMaps::tension_theta)).
struct TensionSample {
  double y = 0.0;  ///< [m]
  double T1 = std::numeric_limits<double>::quiet_NaN(), T2 = std::numeric_limits<double>::quiet_NaN();  ///< [N]
  Reason reason = Reason::outside_range;
};

/// The map and tension curve of one design in one problem.
struct DesignMaps {
  /// False when the design does not fit the problem (make_spring refused it): then only
  /// `notes` (which say why), `limits`, `ny` and `ntheta` are set.
  bool drawn = false;
  Spring spring;        ///< the spring as the problem makes it (its E, G and H0 [Pa, Pa, m])
  Limits limits;        ///< the problem's domain and limits the grid covers
  int ny = 0, ntheta = 0;
  /// (ntheta + 1) × (ny + 1) nodes: θ_i = θ_min + (θ_max − θ_min)·i/ntheta, y likewise;
  /// y fastest, so node (i, j) is map[i·(ny + 1) + j].
  std::vector<MapNode> map;
  /// θ of the tension curve [rad]: the requested one, or the middle of the θ range when
  /// the requested one is outside it (then `tension_theta_moved`).
  double tension_theta = std::numeric_limits<double>::quiet_NaN();
  bool tension_theta_moved = false;
  /// tension_samples heights y_k = y_min + (y_max − y_min)·k/(samples − 1).
  std::vector<TensionSample> tensions;
  /// What a reader of the figures must know: the design does not fit, the problem's
  /// material data differ from the recorded spring, the tension θ was moved.
  std::vector<std::string> notes;
  double map_s = 0.0;   ///< wall time of the map [s]
};

/// The map and tension curve of the design of `recorded` (an evaluation read from a
/// results file) in problem `p`, on the grids of `o`. `who` names the design in notes and
/// in the progress task (e.g. "design #43 (selected design)"); `where` names it in the
/// InputError of make_spring that a note quotes. Deterministic: the same for any thread
/// count. Throws std::invalid_argument when `o` is not valid().
DesignMaps design_maps(const Problem& p, const Evaluation& recorded, const DesignMapOptions& o, const std::string& who,
                       const std::string& where);

/// The data of the report's design figures (write_report, report.hpp): the maps of the
/// selected design and of the reference (when it is another design), computed in the
/// problem named by `problem_source`; no problem (nullopt): no design figures.
struct DesignFigureData {
  std::optional<std::string> problem_source;
  /// Why there is no problem, or how the one used differs from the recorded one (the
  /// report shows them first among its notes).
  std::vector<std::string> problem_notes;
  int ny = 0, ntheta = 0;  ///< the map grid the maps were asked for (DesignMapOptions)
  std::optional<DesignMaps> selected, reference;
  /// The maps the review page shows when a design is clicked (review_maps), by design id.
  std::vector<std::pair<std::size_t, DesignMaps>> review;
};

/// The review page's maps (review.html, docs/REPORT.md "The review page"): every design of
/// `out` when it holds at most `max_designs` evaluations, else the front, the optimal set,
/// the selected design and the runner-up; each on the grid of `o` coarsened to at most
/// 40 × 48 cells (a click shows where the design is feasible and why not, not the area),
/// with the shortest tension curve and no progress. Throws std::invalid_argument when `o`
/// is not valid().
std::vector<std::pair<std::size_t, DesignMaps>> review_maps(const Problem& p, const SearchOutcome& out,
                                                            const DesignMapOptions& o, std::size_t max_designs = 2000);

}  // namespace springopt
