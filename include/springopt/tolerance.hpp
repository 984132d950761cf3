// Manufacturing tolerances as a model input (docs/TOLERANCES.md): the tolerance box of a
// spring (EN 15800 grade for D, L0 and the rate; wire diameter after EN 10270) and the
// interval of each objective figure (A_w, A_xy, min_fJ) over that box.
//
// Units: SI at the interface (m, Pa); the tables are in mm as the standards print them.
#pragma once

#include <array>
#include <string>
#include <vector>


#include "springopt/joint.hpp"
#include "springopt/spring.hpp"
#include "springopt/workspace.hpp"

namespace springopt {

/// The tables of a tolerances catalogue (catalogs/tolerances-en15800.json), in mm.
struct ToleranceTables {
  struct DRow { double lo, hi; bool confirmed; std::array<std::array<double, 3>, 3> grade; };  ///< grade[g-1][w column]
  struct L0Row { double lo, hi; std::array<double, 2> grade2; };
  struct WireRow { double lo, hi, tol; };
  std::vector<std::array<double, 2>> d_w_columns;   ///< spring-index bands of the D table
  std::vector<DRow> d_rows;
  std::vector<std::array<double, 2>> l0_w_columns;
  std::vector<L0Row> l0_rows;
  double l0_beyond_fraction = 0.015;                 ///< above the last L0 row: this · L0
  std::array<double, 3> quality_factor{0.63, 1.0, 1.6};
  double rate_grade2 = 0.015;                        ///< relative rate deviation at grade 2
  std::vector<WireRow> wire_rows;
  std::string source;                                ///< the catalogue file
};

enum class ToleranceMethod {
  sensitivity,  ///< 1 + 2·4 evaluations: each parameter at its two ends, the others nominal
  corners       ///< 1 + 2⁴ evaluations: every corner of the box (brute force)
};

/// The problem file's "tolerances" block: {"grade": 1|2|3, "method": "sensitivity" |
/// "corners" (default "sensitivity"), "catalog": FILE (default the EN 15800 catalogue)}.
struct ToleranceSpec {
  int grade = 2;
  ToleranceMethod method = ToleranceMethod::sensitivity;
  ToleranceTables tables;
  /// True when every field is within its documented range (docs/PROBLEM-FORMAT.md); else
  /// false with the first broken rule, "FIELD: RULE (value V)", in *why (if non-null).
  bool valid(std::string* why = nullptr) const;
};


/// Half-widths of one spring's tolerance box: ±dD on D = 2R, ±dd on d = 2r, ±dL0 on the
/// free height H0 [m], and ±rate (relative) on every stiffness of the spring (E and G
/// scaled together by 1 ± rate). `extrapolated` names each table read outside its range
/// (the nearest row or column is used then).
struct ToleranceBox {
  double dD = 0, dd = 0, dL0 = 0, rate = 0;
  std::string extrapolated;
};

/// The box of spring `s` at `grade` (1, 2 or 3; std::invalid_argument otherwise).
ToleranceBox tolerance_box(const ToleranceTables& t, int grade, const Spring& s);

/// The spring at box coordinates u ∈ [−1, 1]⁴ (D, d, L0, rate): R + u₀·dD/2, r + u₁·dd/2,
/// H0 + u₂·dL0, E and G times (1 + u₃·rate).
Spring perturbed(const Spring& s, const ToleranceBox& b, const std::array<double, 4>& u);

/// Least and greatest value of one figure over the box, with the summed error estimates of
/// the evaluations it comes from.
struct FigureInterval {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
  double error = 0.0;
};

struct ToleranceResult {
  int grade = 2;
  ToleranceMethod method = ToleranceMethod::sensitivity;
  ToleranceBox box;
  int evaluations = 0;  ///< workspace analyses besides the nominal one
  FigureInterval A_w, A_xy, min_fJ;
};

/// The intervals of A_w, A_xy and min_fJ of spring `s` over its box, by `method`:
/// - sensitivity: f0 + Σᵢ min(0, f(+eᵢ) − f0, f(−eᵢ) − f0) … f0 + Σᵢ max(…); exact for
///   figures that are sums of one-parameter functions, and first-order otherwise (the
///   neglected cross terms are checked against `corners` in tests/test_tolerance.cpp);
/// - corners: min and max over the nominal and the 16 corners.
/// `nominal` is the workspace of `s` itself (not recomputed). An undefined figure (NaN
/// min_fJ of an empty workspace) gives a NaN interval.
ToleranceResult tolerance_intervals(const Joint& j, const Limits& lim, const SpringOptions& sopt,
                                    const WorkspaceOptions& wopt, const Spring& s,
                                    const WorkspaceResult& nominal, const ToleranceSpec& spec);


}  // namespace springopt
