#include "springopt/manufacturing.hpp"
#include "springopt/valid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "manufacturing_detail.hpp"

namespace springopt {
namespace {

using namespace manufacturing_detail;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// EN 15800, Table 1 (cold-coiled compression springs): limits of the standard's scope.
constexpr double kIndexMin = 4.0, kIndexMax = 20.0;
constexpr double kWireMin = 0.07e-3, kWireMax = 16e-3;      // [m]
constexpr double kMeanMin = 0.63e-3, kMeanMax = 200e-3;     // [m]
constexpr double kFreeLengthMax = 630e-3;                   // [m]
constexpr double kCoilsMin = 2.0;

// EN 13906-1, 10.2 and 10.1.1: permissible shear stress as a fraction of R_m.
constexpr double kStaticFraction = 0.5;
constexpr double kSolidFraction = 0.56;

}  // namespace

// ---- Formulas --------------------------------------------------------------------------

double bergstraesser_factor(double w) { return w > 0.75 ? (w + 0.5) / (w - 0.75) : kNaN; }

double solid_length(const Spring& s, const MakerOptions& o) {
  const double nt = s.n + o.end_coils, d = 2.0 * s.r;
  return o.end_type == EndType::closed_ground ? nt * d : (nt + 1.5) * d;
}

double minimum_gap_sum(const Spring& s) {
  const double d = 2.0 * s.r, D = 2.0 * s.R;
  return (0.0015 * D * D / d + 0.1 * d) * s.n;
}

double buckling_deflection(const Spring& s, double nu) {
  const double ratio = s.G / s.E, D = 2.0 * s.R;
  const double slender = kPi * D / (nu * s.H0);
  const double arg = 1.0 - (1.0 - ratio) / (0.5 + ratio) * slender * slender;
  if (arg < 0.0) return kInf;
  return s.H0 * 0.5 / (1.0 - ratio) * (1.0 - std::sqrt(arg));
}

double natural_frequency(const Spring& s, double rho) {
  const double d = 2.0 * s.r, D = 2.0 * s.R;
  return d / (2.0 * kPi * s.n * D * D) * std::sqrt(s.G / (2.0 * rho));
}

// ---- The checks ------------------------------------------------------------------------

std::vector<CheckResult> spring_checks(const Spring& s, int material_id, const MakerOptions& o,
                                       const TensileTable& table, const WorkspaceLoads& loads,
                                       std::optional<double> Rm_override) {
  using Status = CheckResult::Status;
  require_valid(o, "spring_checks", "maker's options");
  const double d = 2.0 * s.r, D = 2.0 * s.R, w = D / d, L0 = s.H0, n = s.n;
  std::vector<CheckResult> out;
  out.reserve(check_names().size());  // one of each: no doubling of the vector (a run keeps every design's checks)
  auto add = [&](const char* name, double value, double limit, const char* unit, const char* rel,
                 std::string basis, bool advisory = false) -> CheckResult& {
    CheckResult c;
    c.name = name, c.value = value, c.limit = limit, c.unit = unit, c.relation = rel;
    c.basis = std::move(basis), c.advisory = advisory;
    if (!std::isfinite(value) || std::isnan(limit)) {
      c.status = Status::not_evaluable;
    } else {
      const std::string r = rel;
      const bool ok = r == "<=" ? value <= limit : r == ">=" ? value >= limit : r == "<" ? value < limit : value > limit;
      c.status = ok ? Status::pass : Status::fail;
    }
    out.push_back(std::move(c));
    return out.back();
  };
  auto not_evaluable = [&](const char* name, double value, const char* unit, const char* rel, std::string basis,
                           bool advisory = false) {
    add(name, value, kNaN, unit, rel, std::move(basis), advisory).status = Status::not_evaluable;
  };

  // 1. EN 15800 scope (Table 1).
  const std::string dims = format("w = D/d = %g/%g mm = %.4g", mm(D), mm(d), w);
  add("spring_index_min", w, kIndexMin, "1", ">=", "EN 15800 Table 1: 4 <= w <= 20; " + dims);
  add("spring_index_max", w, kIndexMax, "1", "<=", "EN 15800 Table 1: 4 <= w <= 20; " + dims);
  add("wire_diameter_min", d, kWireMin, "m", ">=", format("EN 15800 Table 1: 0.07 mm <= d <= 16 mm; d = 2r = %g mm", mm(d)));
  add("wire_diameter_max", d, kWireMax, "m", "<=", format("EN 15800 Table 1: 0.07 mm <= d <= 16 mm; d = 2r = %g mm", mm(d)));
  add("mean_diameter_min", D, kMeanMin, "m", ">=", format("EN 15800 Table 1: 0.63 mm <= D <= 200 mm; D = 2R = %g mm", mm(D)));
  add("mean_diameter_max", D, kMeanMax, "m", "<=", format("EN 15800 Table 1: 0.63 mm <= D <= 200 mm; D = 2R = %g mm", mm(D)));
  add("free_length_max", L0, kFreeLengthMax, "m", "<=", format("EN 15800 Table 1: L0 <= 630 mm; L0 = H0 = %g mm", mm(L0)));
  add("active_coils_min", n, kCoilsMin, "1", ">=", format("EN 15800 Table 1: n >= 2; n = %g", s.n));

  // 2./3. Solid length, pitch and the smallest working lengths.
  const double Lc = solid_length(s, o), Sa = minimum_gap_sum(s), Ln = Lc + Sa, nt = n + o.end_coils;
  const std::string lc_text =
      o.end_type == EndType::closed_ground
          ? format("closed and ground ends: L_c = n_t d = (%g + %g) x %g mm = %.4g mm", n, o.end_coils, mm(d), mm(Lc))
          : format("closed ends, not ground: L_c = (n_t + 1.5) d = (%g + 1.5) x %g mm = %.4g mm", nt, mm(d), mm(Lc));
  add("solid_length", Lc, L0, "m", "<", "EN 13906-1 9.10, " + lc_text + format("; must stay below L0 = %g mm", mm(L0)));
  const double allowance = Lc - n * d, pitch = (L0 - allowance) / n;
  add("pitch", pitch, d, "m", ">",
      format("free length: p = (L0 - e)/n = (%g - %.4g)/%g mm = %.4g mm with end allowance e = L_c - n d "
             "(%s), must exceed d = %g mm",
             mm(L0), mm(allowance), s.n, mm(pitch),
             o.end_type == EndType::closed_ground ? "n_end d, closed and ground" : "(n_end + 1.5) d, closed", mm(d)));
  const std::string ln_text =
      format("EN 13906-1 9.9: L_n = L_c + S_a = %.4g + %.4g mm, S_a = (0.0015 D^2/d + 0.1 d) n (static)", mm(Lc), mm(Sa));
  if (loads.samples == 0) {
    not_evaluable("working_length_axial", kNaN, "m", ">=", ln_text + "; no feasible pose in the workspace");
    not_evaluable("working_length_inner", kNaN, "m", ">=", ln_text + "; no feasible pose in the workspace");
  } else {
    add("working_length_axial", loads.min_axial_length, Ln, "m", ">=",
        ln_text + format("; smallest centre-line length s = y theta/sin theta = %.4g mm at y = %.4g mm, theta = %.4g rad",
                         mm(loads.min_axial_length), mm(loads.min_axial_length_pose.y), loads.min_axial_length_pose.theta));
    add("working_length_inner", loads.min_inner_length, Ln, "m", ">=",
        ln_text + format("; smallest inner-side length s - R|theta| = %.4g mm at y = %.4g mm, theta = %.4g rad",
                         mm(loads.min_inner_length), mm(loads.min_inner_length_pose.y), loads.min_inner_length_pose.theta));
  }

  // 4. Buckling of the free column (a warning: the joint's shaft guides the spring).
  const double sK = buckling_deflection(s, o.seat_factor);
  const double smax = loads.samples ? L0 - loads.min_axial_length : kNaN;
  const std::string bk = format("EN 13906-1 9.14, seat factor nu = %g; shaft-guided, a fail is a warning", o.seat_factor);
  if (std::isinf(sK)) {
    // Safe for any deflection, so it passes even without a workspace.
    add("buckling", smax, kInf, "m", "<=", bk + "; root argument < 0: buckling-safe for any deflection", true)
        .status = Status::pass;
  } else if (loads.samples == 0) {
    not_evaluable("buckling", kNaN, "m", "<=", bk + format("; s_K = %.4g mm; no feasible pose", mm(sK)), true);
    out.back().limit = sK;
  } else {
    add("buckling", smax, sK, "m", "<=",
        bk + format("; largest deflection L0 - s_min = %.4g mm against s_K = %.4g mm", mm(smax), mm(sK)), true);
  }

  // 5. Fundamental frequency.
  const TensileEntry* entry = table.find(material_id);
  const std::string fe_text = "EN 13906-1 9.12, both ends fixed: f_e = d/(2 pi n D^2) sqrt(G/(2 rho))";
  if (!entry || !entry->density) {
    not_evaluable("natural_frequency", kNaN, "Hz", ">=",
                  fe_text + format("; no density for material %d in %s", material_id, table.file.c_str()));
  } else {
    const double fe = natural_frequency(s, *entry->density);
    add("natural_frequency", fe, o.min_natural_frequency, "Hz", ">=",
        fe_text + format(" = %.4g Hz with rho = %g kg/m^3", fe, *entry->density) +
            (o.min_natural_frequency > 0.0 ? format("; required >= %g Hz", o.min_natural_frequency)
                                           : std::string("; no excitation frequency declared (limit 0)")));
  }

  // 6. Shear stress against the allowable from R_m(d).
  std::optional<double> Rm;
  bool Rm_is_lower_bound = false;  // then only a pass is certain
  std::string rm_text;
  if (Rm_override) {
    Rm = *Rm_override;
    rm_text = format("R_m = %.4g MPa from the design's stock-list row", mpa(*Rm));
  } else if (!entry) {
    rm_text = format("no tensile-strength entry for material %d in %s", material_id, table.file.c_str());
  } else {
    std::string why;
    const auto ts = tensile_strength(*entry, d, &why);
    const TensileEntry* lower = entry->lower_bound_material_id ? table.find(entry->lower_bound_material_id) : nullptr;
    std::string lwhy;
    const auto lts = !ts && lower ? tensile_strength(*lower, d, &lwhy) : std::nullopt;
    if (ts) {
      Rm = ts->min;
      rm_text = format("R_m,min = %.4g MPa (R_m,max %.4g) at d = %g mm: ", mpa(ts->min), mpa(ts->max), mm(d)) + why;
    } else if (lts) {
      Rm = lts->min;
      Rm_is_lower_bound = true;
      rm_text = why + format("; LOWER BOUND R_m >= %.4g MPa from %s at d = %g mm (", mpa(lts->min), lower->grade.c_str(), mm(d)) +
                entry->lower_bound_reason + "): a pass is certain, a value above the allowable is not_evaluable";
    } else {
      rm_text = why;
    }
  }
  const double k = bergstraesser_factor(w);
  const double unit8 = 8.0 * D / (kPi * d * d * d);  // τ per newton of axial force
  const std::string k_text = format("k = (w + 0.5)/(w - 0.75) = %.5g", k);
  auto stress_check = [&](const char* name, double value, double fraction, std::string basis) {
    basis += "; " + rm_text;
    if (!Rm || !std::isfinite(value) || (Rm_is_lower_bound && !(value <= fraction * *Rm))) {
      not_evaluable(name, value, "Pa", "<=", basis);
    } else {
      add(name, value, fraction * *Rm, "Pa", "<=", basis + format("; allowable %.3g R_m = %.4g MPa", fraction, mpa(fraction * *Rm)));
    }
  };
  if (loads.samples == 0) {
    not_evaluable("shear_stress_en", kNaN, "Pa", "<=", "EN 13906-1 9.5: tau_k = k 8 D F/(pi d^3); no feasible pose");
    not_evaluable("shear_stress_model", kNaN, "Pa", "<=", "per-coil model stress; no feasible pose");
  } else {
    const double F = std::max(loads.max_axial_force, 0.0);
    const double tau = unit8 * F;
    stress_check("shear_stress_en", k * tau, kStaticFraction,
                 format("EN 13906-1 9.5/10.2: tau_k = k 8 D F/(pi d^3), F = largest compression -f_y = %.4g N "
                        "over the workspace, %s; tau_k = %.4g MPa (uncorrected tau = %.4g MPa)",
                        F, k_text.c_str(), mpa(k * tau), mpa(tau)));
    const WireStress& m = loads.max_stress;
    stress_check("shear_stress_model", k * m.tau_eq, kStaticFraction,
                 format("per-coil model, Tresca tau_eq = sqrt(tau_t^2 + (sigma_b/2)^2) = 16|M|/(pi d^3) maximised over "
                        "coils, alpha and %lld feasible poses, times %s: %.4g MPa (uncorrected %.4g MPa: torsion "
                        "%.4g, bending %.4g MPa, coil %d, alpha %.4g rad, y = %.4g mm, theta = %.4g rad)",
                        static_cast<long long>(loads.samples), k_text.c_str(), mpa(k * m.tau_eq), mpa(m.tau_eq),
                        mpa(m.tau_torsion), mpa(m.sigma_bending), m.coil, m.alpha, mm(loads.max_stress_pose.y),
                        loads.max_stress_pose.theta));
  }
  if (Lc >= L0) {
    not_evaluable("solid_stress", kNaN, "Pa", "<=",
                  format("EN 13906-1 10.1.1: the spring has no travel to solid (L_c = %.4g mm >= L0)", mm(Lc)));
  } else {
    const double Fc = axial_rate(s) * (L0 - Lc);
    stress_check("solid_stress", k * unit8 * Fc, kSolidFraction,
                 format("EN 13906-1 10.1.1 (cold coiled): tau_kc = k 8 D F_c/(pi d^3), F_c = R_axial (L0 - L_c) = "
                        "%.4g N of the straight spring, %s; tau_kc = %.4g MPa",
                        Fc, k_text.c_str(), mpa(k * unit8 * Fc)));
  }
  return out;
}

}  // namespace springopt
