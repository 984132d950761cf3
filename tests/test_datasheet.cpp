// The spring data sheet (datasheet.hpp) against hand calculations for the paper's design
// (n = 10, No. 4: G = 40.2 GPa, rho = 8800 kg/m^3; R = 15 mm, r = 1.5 mm; H0 = 105 mm;
// closed and ground ends, 2 end coils).
#include <gtest/gtest.h>

#include <cmath>

#include "springopt/datasheet.hpp"
#include "springopt/io/values.hpp"

using namespace springopt;

namespace {
const std::string kProblems = std::string(SPRINGOPT_SOURCE_DIR) + "/problems";
}

TEST(Datasheet, PaperDesignAgainstHandCalculations) {
  Problem p = load_problem(kProblems + "/zhang2020.json");
  p.model.workspace = WorkspaceOptions{8, 4, 0.01, 3};
  const Evaluation e = evaluate_design(p, *p.design);
  const Datasheet s = datasheet(p, e);
  EXPECT_NEAR(s.d_mm, 3.0, 1e-12);
  EXPECT_NEAR(s.D_mm, 30.0, 1e-12);
  EXPECT_NEAR(s.OD_mm, 33.0, 1e-12);  // 2R + 2r
  EXPECT_NEAR(s.ID_mm, 27.0, 1e-12);  // 2R − 2r
  EXPECT_EQ(s.n_active, 10.0);
  EXPECT_EQ(s.n_total, 12.0);         // n + 2 end coils
  EXPECT_NEAR(s.L0_mm, 105.0, 1e-12);
  EXPECT_NEAR(s.Lc_mm, 36.0, 1e-12);  // closed and ground: n_t d = 12 × 3 mm
  // S_a = (0.0015 D²/d + 0.1 d) n = (0.0015·900/3 + 0.3)·10 = 7.5 mm.
  EXPECT_NEAR(s.Ln_mm, 43.5, 1e-12);
  // G d⁴/(8 D³ n) = 40.2e3 N/mm² · 81 mm⁴ / (8 · 27000 mm³ · 10) = 1.5075 N/mm.
  EXPECT_NEAR(s.rate_N_per_mm, 1.5075, 1e-12);
  EXPECT_NEAR(s.Fc_N, 1.5075 * (105.0 - 36.0), 1e-9);
  // ρ π r² 2π R n_t = 8800 · π · 1.5e-3² · 2π · 0.015 · 12 kg.
  EXPECT_NEAR(s.mass_g, 1e3 * 8800 * M_PI * 2.25e-6 * 2 * M_PI * 0.015 * 12, 1e-9);
  // The extreme lengths are the workspace's (y from 35 to 95 mm, straight at both ends).
  EXPECT_NEAR(s.L2_mm, 35.0, 1e-9);
  EXPECT_NEAR(s.F2_N, 1.5075 * 70.0, 1e-9);
  EXPECT_GT(s.L1_mm, s.L2_mm);
  EXPECT_LE(s.L1_mm, 95.0 * 1.0001 / std::sin(1.0001) + 1.0);  // bounded by the domain
  EXPECT_NEAR(s.F1_N, 1.5075 * (105.0 - s.L1_mm), 1e-9);
  EXPECT_EQ(s.tolerance_grade, 2);
  // Utilisations are the checks' value/limit.
  for (const CheckResult& c : e.checks)
    if (c.name == "solid_stress") EXPECT_NEAR(s.solid_stress_utilisation, c.value / c.limit, 1e-15);
  // JSON: whole coil counts as integers, the force line through the declared points.
  const nlohmann::json j = to_json(s);
  EXPECT_TRUE(j.at("n_active").is_number_integer());
  ASSERT_EQ(j.at("force_deflection").size(), 5u);
  EXPECT_EQ(j.at("force_deflection")[0].at("point"), "L0");
  EXPECT_EQ(j.at("force_deflection")[0].at("force_N").get<double>(), 0.0);
  EXPECT_EQ(j.at("force_deflection")[4].at("point"), "Lc");
  EXPECT_NEAR(j.at("force_deflection")[4].at("force_N").get<double>(), 1.5075 * 69.0, 1e-9);
  EXPECT_FALSE(datasheet_rows(s).empty());
}
