// The per-coil spring model against the beam finite elements (tests/fe/, issue 12): the
// tables of docs/MODEL.md §3.5. Built with the tests (target fe_compare):
//   build/fe_compare            pose table (n × R/r × θ) and θ = 0 closed forms
//   build/fe_compare --areas    also A_w with the FE compliance (slow: minutes)
//   build/fe_compare --interp   only the check of the areas' quadratic interpolation in y
// FE values are Richardson extrapolations of 32 and 64 elements per coil; the error
// column is |D64 − D32|/3, the estimate of the error of D64 (the extrapolation is better).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fe/helix_fe.hpp"
#include "oracle/helix_energy.hpp"
#include "oracle/workspace.hpp"
#include "paper_fixture.hpp"
#include "springopt/joint.hpp"
#include "springopt/workspace.hpp"

using namespace springopt;

namespace {

// Heights per section at which the area path samples the FE compliance (--interp shows
// the interpolation error for 3 to 9).
constexpr int kHeights = 7;

struct FeD {
  Eigen::Matrix3d D, err;
};

FeD fe_compliance(const Spring& s, double y, double theta, double Ox, double Oy) {
  const fe::Wire w{static_cast<double>(s.n), s.R, s.r, s.E, s.G};
  const Eigen::Matrix3d a = fe::planar_compliance(w, y, theta, Ox, Oy, 32);
  const Eigen::Matrix3d b = fe::planar_compliance(w, y, theta, Ox, Oy, 64);
  return {(4.0 * b - a) / 3.0, (b - a).cwiseAbs() / 3.0};
}

double rel(double model, double ref) { return (model - ref) / std::abs(ref); }

void pose_table() {
  const Joint j = springopt::testing::paper_joint();
  const oracle::Joint oj{j.geometry.a, j.geometry.b, j.geometry.d, j.cable.E_c, j.cable.A_c, j.cable.l_cw};
  std::printf("Model against FE at y = 0.06 m, material No. 4, R = 0.015 m (relative error of the model, %%).\n\n");
  std::printf("| n | R/r | θ [rad] | D_yy | D_xx | D_θθ | K_p,yy | T_1 | T_2 | f_J | FE error (D_yy) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : {5, 10, 25})
    for (double ratio : {5.0, 10.0, 20.0})
      for (double th : {0.0, -0.45, -0.9}) {
        const Spring s = springopt::testing::paper_spring(n, 4, 0.015, 0.015 / ratio);
        const Pose p{0.06, th};
        const double x = platform_x(j.geometry, p);
        const FeD F = fe_compliance(s, p.y, th, x, p.y);
        const Mat3 M = compliance(s, p, Vec2(x, p.y));
        const PoseMechanics pm = evaluate_pose(j, s, {}, p);
        const oracle::Helix h{static_cast<double>(s.n), s.R, s.r, s.E, s.G, s.H0};
        const oracle::PoseFigures fo = oracle::pose_figures_from(h, oj, p.y, th, {F.D, F.err});
        std::printf("| %d | %g | %g | %+.2f | %+.2f | %+.2f | %+.2f | %+.2f | %+.2f | %+.3f | %.1e |\n", n, ratio, th,
                    100 * rel(M(0, 0), F.D(0, 0)), 100 * rel(M(1, 1), F.D(1, 1)), 100 * rel(M(2, 2), F.D(2, 2)),
                    100 * rel(pm.Kp(0, 0), fo.Kp.value(0, 0)), 100 * rel(pm.T(0), fo.T.value(0)),
                    100 * rel(pm.T(1), fo.T.value(1)), 100 * rel(pm.joint.f, fo.fJ), F.err(0, 0) / F.D(0, 0));
      }
  std::printf("\nStraight spring (θ = 0, L = 0.06 m): FE against the exact helix axial compliance and the\n"
              "Haringx column (relative difference, %%), and the model against both.\n\n");
  std::printf("| n | R/r | FE D_yy vs exact helix | model D_yy vs exact | Haringx D_xx vs FE | Haringx D_θθ vs FE |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int n : {5, 10, 25})
    for (double ratio : {5.0, 10.0, 20.0}) {
      const Spring s = springopt::testing::paper_spring(n, 4, 0.015, 0.015 / ratio);
      const double L = 0.06;
      const FeD F = fe_compliance(s, L, 0.0, 0.0, L);
      const fe::Wire w{static_cast<double>(s.n), s.R, s.r, s.E, s.G};
      const double exact = fe::helix_axial_compliance(w, L);
      const Mat3 H = haringx_compliance(s, L);
      const Mat3 M = compliance(s, {L, 0.0}, Vec2(0.0, L));
      std::printf("| %d | %g | %+.4f | %+.2f | %+.2f | %+.2f |\n", n, ratio, 100 * rel(F.D(0, 0), exact),
                  100 * rel(M(0, 0), exact), 100 * rel(H(1, 1), F.D(1, 1)), 100 * rel(H(2, 2), F.D(2, 2)));
    }
}

// The area path samples D at three heights per section and interpolates quadratically in y
// (exact for the per-coil model, not for the FE): the largest relative deviation of the
// interpolated FE D from the FE D itself at intermediate heights, entry by entry relative
// to √(D_ii D_jj).
void interpolation_check(const Spring& s, int heights) {
  const Joint j = springopt::testing::paper_joint();
  const Limits l = springopt::testing::paper_limits();
  const double mid = 0.5 * (l.y_min + l.y_max), half = 0.5 * (l.y_max - l.y_min), pi = std::acos(-1.0);
  double worst = 0.0;
  for (double th : {-0.3, -0.6, -0.9}) {
    std::vector<double> ys;
    std::vector<FeD> at;
    for (int a = 0; a < heights; ++a) {
      ys.push_back(mid - half * std::cos(pi * a / (heights - 1)));
      at.push_back(fe_compliance(s, ys[a], th, platform_x(j.geometry, {ys[a], th}), ys[a]));
    }
    for (double y : {0.037, 0.045, 0.075, 0.09}) {
      Eigen::Matrix3d interp = Eigen::Matrix3d::Zero();
      for (int a = 0; a < heights; ++a) {
        double w = 1.0;
        for (int b = 0; b < heights; ++b)
          if (b != a) w *= (y - ys[b]) / (ys[a] - ys[b]);
        interp += w * at[a].D;
      }
      const Eigen::Matrix3d direct = fe_compliance(s, y, th, platform_x(j.geometry, {y, th}), y).D;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          worst = std::max(worst, std::abs(interp(a, b) - direct(a, b)) / std::sqrt(direct(a, a) * direct(b, b)));
    }
  }
  std::printf("interpolation of the FE D in y from %d heights, n = %g: largest deviation %.1e (relative)\n", heights,
              s.n, worst);
}

void area(const char* label, const Spring& s) {
  const Joint j = springopt::testing::paper_joint();
  const Limits l = springopt::testing::paper_limits();
  const oracle::Joint oj{j.geometry.a, j.geometry.b, j.geometry.d, j.cable.E_c, j.cable.A_c, j.cable.l_cw};
  const oracle::Limits ol{l.T_min, l.T_max, l.l_min, l.x_min, l.x_max, l.theta_min, l.theta_max, l.y_min, l.y_max};
  const oracle::Helix h{static_cast<double>(s.n), s.R, s.r, s.E, s.G, s.H0};
  auto fe_fn = [&](double y, double th, double Ox, double Oy) {
    const FeD F = fe_compliance(s, y, th, Ox, Oy);
    return oracle::Bounded<oracle::M3>{F.D, F.err};
  };
  const oracle::WorkspaceFigures o = oracle::workspace(h, oj, ol, fe_fn, 1e-7, 200, kHeights);
  const WorkspaceResult m = analyse_workspace(j, s, l, {}, {});
  std::printf("| %s | %.7f | %.7f | %+.2f %% | %.4g | %.4g | %d |\n", label, m.A_w, o.A_w,
              100 * (m.A_w - o.A_w) / o.A_w, m.min_fJ, o.min_fJ, o.sections);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--interp") == 0) {
    for (int h : {3, 5, 7, 9}) interpolation_check(springopt::testing::paper_choice(), h);
    return 0;
  }
  pose_table();
  if (argc > 1 && std::strcmp(argv[1], "--areas") == 0) {
    std::printf("\n");
    interpolation_check(springopt::testing::paper_choice(), kHeights);
    std::printf("\nA_w with the FE compliance (oracle path, QAG 1e-7) against the model's.\n\n");
    std::printf("| design | A_w model | A_w FE | model error | min f_J model | min f_J FE | sections |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    area("paper: n=10 No.4 R=0.015 r=0.0015", springopt::testing::paper_choice());
    area("staged choice: n=13 No.6 R=0.015 r=0.00125", springopt::testing::paper_spring(13, 6, 0.015, 0.00125));
    area("full product: n=25 No.4 R=0.015 r=0.00175", springopt::testing::paper_spring(25, 4, 0.015, 0.00175));
    area("runner-up: n=16 No.4 R=0.015 r=0.0015", springopt::testing::paper_spring(16, 4, 0.015, 0.0015));
  }
  return 0;
}
