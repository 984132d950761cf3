// The report's design figures (figures.hpp): the workspace map and the tension curve of
// the selected (or reference) design, as design_maps (design_maps.hpp) computed them.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "figures.hpp"
#include "style.hpp"

namespace springopt::report_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// What the four design figures share: the design, its maps, the texts that name it, the
// map's data file with its counts and ranges, and the frame of the three figures drawn from
// that file (θ on x, degrees on x2).
struct DesignFrame {
  DesignFrame(const Results& r, const DesignMaps& m, const DesignContext& c) : results(r), dm(m), dc(c) {}
  const Results& results;
  const DesignMaps& dm;
  const DesignContext& dc;
  std::string who, design_line, grid_line, mapfile, mapdata, range, degrees;
  double dth = 0.0, dyy = 0.0;
  std::map<Reason, std::size_t> counts;
  double fmin = kNaN, fmax = kNaN, fpos = kNaN, jmin = kNaN, jmax = kNaN;
  std::size_t fzero = 0, nodes = 0;
  double grid_area = 0.0;
  Fig map_figure(const std::string& stem, const std::string& meta_title, const std::string& title) const {
    Fig f;
    f.meta.stem = dc.role + "-" + stem;
    f.meta.section = "design";
    f.meta.data_files = {mapfile};
    f.extra_top = 2.6;
    f.meta.title = meta_title;
    f.title = title;
    f.subtitles = {design_line, grid_line};
    return f;
  }
};

// The map's data file (shared by three figures), its counts by reason and its ranges of f and f_J.
void map_data(DesignFrame* frp) {
  DesignFrame& fr = *frp;
  const Row& row = *fr.dc.row;
  const Spring& s = fr.dm.spring;
  const std::string& who = fr.who;
  const int ny = fr.dm.ny, nt = fr.dm.ntheta;
  const std::vector<MapNode>& map = fr.dm.map;
  std::map<Reason, std::size_t>& counts = fr.counts;
  double &fmin = fr.fmin, &fmax = fr.fmax, &fpos = fr.fpos, &jmin = fr.jmin, &jmax = fr.jmax;
  std::size_t& fzero = fr.fzero;
  // The map's data file (shared by three figures).
  std::ostringstream d;
  d << "# workspace map of " << who << ", " << design_text(row) << ": " << (nt + 1) << " theta x "
    << (ny + 1) << " y nodes, y fastest; one block per theta\n"
    << "# columns: theta[rad] y[m] dy=y-H0[m] reason_code red green blue f[SI] fJ[SI, NaN if infeasible] T1[N] T2[N]\n"
    << "# reason codes:";
  for (const ReasonStyle& rs : kReasons) d << " " << static_cast<int>(rs.reason) << "=" << to_string(rs.reason);
  d << "\n";
  for (std::size_t i = 0; i < map.size(); ++i) {
    const MapNode& m = map[i];
    if (i && i % static_cast<std::size_t>(ny + 1) == 0) d << "\n";
    const ReasonStyle& rs = style_of(m.reason);
    ++counts[m.reason];
    const double f = m.f;
    const double fj = m.fJ;
    if (std::isfinite(f)) {
      fmin = std::isnan(fmin) ? f : std::min(fmin, f);
      if (f > 0) fpos = std::isnan(fpos) ? f : std::min(fpos, f);
      else ++fzero;
      fmax = std::isnan(fmax) ? f : std::max(fmax, f);
    }
    if (std::isfinite(fj)) {
      jmin = std::isnan(jmin) ? fj : std::min(jmin, fj);
      jmax = std::isnan(jmax) ? fj : std::max(jmax, fj);
    }
    d << dat(m.theta) << ' ' << dat(m.y) << ' ' << dat(m.y - s.H0) << ' ' << static_cast<int>(m.reason) << ' '
      << rs.r << ' ' << rs.g << ' ' << rs.b << ' ' << dat(f) << ' ' << dat(fj) << ' ' << dat(m.T1) << ' '
      << dat(m.T2) << '\n';
  }
  fr.mapdata = d.str();
  fr.nodes = map.size();
  const Limits& lim = fr.dm.limits;
  const double domain = (lim.theta_max - lim.theta_min) * (lim.y_max - lim.y_min);
  fr.grid_area = domain * static_cast<double>(counts[Reason::feasible]) / static_cast<double>(fr.nodes);
}

// 1. The workspace coloured by reason (paper Figure 9).
Fig workspace_figure(DesignFrame& fr) {
  const Row& row = *fr.dc.row;
  const Limits& lim = fr.dm.limits;
  const DesignMaps& dm = fr.dm;
  const int ny = dm.ny, nt = dm.ntheta;
  std::map<Reason, std::size_t>& counts = fr.counts;
  Fig f = fr.map_figure("workspace", "Workspace of " + fr.who + " in the (θ, y) plane, by the reason of each pose",
                     "Workspace in the (θ, y) plane: feasibility of each pose");
  f.files = {{fr.mapfile, fr.mapdata}};
  std::ostringstream b;
  b << "set xlabel 'θ, bending angle [rad]'\nset ylabel 'y, height of the platform centre [m]'\n" << fr.degrees << fr.range
    << "set yrange [" << dat(lim.y_min - fr.dyy / 2) << ":" << dat(lim.y_max + fr.dyy / 2) << "]\n"
    << "set key outside right top Left reverse spacing 1.3 title 'reason (first violated rule)'\n"
    << "set format y '%.3f'\n";
  if (!dm.tension_theta_moved)
    b << "set arrow 1 from " << dat(dm.tension_theta) << ", graph 0 to " << dat(dm.tension_theta)
      << ", graph 1 nohead dt 2 lw 2 lc rgb 'black' front\n";
  b << "plot '" << fr.mapfile << "' using 1:2:5:6:7 with rgbimage notitle";
  for (const ReasonStyle& rs : kReasons) {
    const std::size_t c = counts[rs.reason];
    if (!c) continue;
    b << ", \\\n  keyentry with boxes fs solid 1.0 fc rgb '" << rs.colour << "' title "
      << gq(std::string(rs.text) + ": " + std::to_string(c) + " (" + fmt(100.0 * c / fr.nodes, 3) + " %)") << " noenhanced";
  }
  if (!dm.tension_theta_moved)
    b << ", \\\n  keyentry with lines dt 2 lw 2 lc rgb 'black' title " << gq("θ = " + fmt(dm.tension_theta) + " rad (tension plot)")
      << " noenhanced";
  b << "\n";
  f.body = b.str();
  f.meta.caption = "Every node of a " + std::to_string(nt + 1) + " × " + std::to_string(ny + 1) +
                   " grid over the problem's (θ, y) domain, evaluated by workspace_map and coloured by the first "
                   "feasibility rule it violates (green: feasible; as the paper's Figure 9). Feasible fraction × domain "
                   "area = " + fmt(fr.grid_area, 5) + " m·rad, against the recorded A_w = " + fmt(row.A_w, 6) + " ± " +
                   fmt(row.A_w_error, 2) + " m·rad of the adaptive integration (the grid count is only a coarse check).";
  return f;
}

// 2. Cable tensions over y at one θ (paper Figure 6b/d).
Fig tensions_figure(DesignFrame& fr) {
  const Limits& lim = fr.dm.limits;
  const DesignMaps& dm = fr.dm;
  const DesignContext& dc = fr.dc;
  const std::string& who = fr.who;
  const std::string& design_line = fr.design_line;
  const double th = dm.tension_theta;
  const int N = static_cast<int>(dm.tensions.size());
  std::ostringstream td;
  td << "# cable tensions of " << who << " at theta = " << dat(th) << " rad\n"
     << "# index 0 columns: y[m] T1[N] T2[N] feasible reason_code\n";
  double lo = 0.0, hi = lim.T_max;
  bool clipped = false;
  std::vector<std::pair<double, double>> feasible;
  const double step = (lim.y_max - lim.y_min) / (N - 1);
  for (const TensionSample& ts : dm.tensions) {
    const double y = ts.y;
    const bool feas = ts.reason == Reason::feasible;
    td << dat(y) << ' ' << dat(ts.T1) << ' ' << dat(ts.T2) << ' ' << (feas ? 1 : 0) << ' ' << static_cast<int>(ts.reason) << '\n';
    for (double t : {ts.T1, ts.T2})
      if (std::isfinite(t)) {
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
    if (feas) {
      if (!feasible.empty() && std::abs(feasible.back().second - (y - step / 2)) < 1e-9 * step + 1e-15) feasible.back().second = y + step / 2;
      else feasible.emplace_back(y - step / 2, y + step / 2);
    }
  }
  td << "\n\n# index 1: feasible y intervals (sample spacing): y_lo y_hi\n";
  for (auto& [a, b2] : feasible) td << dat(std::max(a, lim.y_min)) << ' ' << dat(std::min(b2, lim.y_max)) << '\n';
  const double ylo = std::max(lo, -0.5 * lim.T_max), yhi = std::min(hi, 1.6 * lim.T_max);
  clipped = ylo > lo || yhi < hi;
  const double pad = 0.05 * (yhi - ylo);
  Fig f;
  f.meta.stem = dc.role + "-tensions";
  f.meta.section = "design";
  const std::string tf = dc.role + "-tensions.dat";
  f.meta.data_files = {tf};
  f.files = {{tf, td.str()}};
  f.meta.title = "Cable tensions of " + who + " over y at θ = " + fmt(th) + " rad";
  f.title = "Cable tensions T_1, T_2 over y at θ = " + fmt(th) + " rad (" + fmt(th * 180 / kPi, 3) + "°)";
  f.subtitles = {design_line, model_line(fr.results.model) + "; " + std::to_string(N) + " samples in y"};
  std::ostringstream b;
  b << "set xlabel 'y, height of the platform centre [m]'\nset ylabel 'cable tension [N]'\n"
    << "set xrange [" << dat(lim.y_min) << ":" << dat(lim.y_max) << "]\n"
    << "set yrange [" << dat(ylo - pad) << ":" << dat(yhi + pad) << "]\n"
    << "set grid lc rgb '#dddddd'\nset format x '%.3f'\nset key below Left reverse maxrows 2 width 3\nset bmargin 7\n"
    << "set style fill transparent solid 0.18 noborder\n"
    << "plot ";
  if (!feasible.empty())
    b << "'" << tf << "' index 1 using (($1+$2)/2):(0):1:2:(" << dat(ylo - pad) << "):(" << dat(yhi + pad)
      << ") with boxxyerror lc rgb '#2ca02c' title 'feasible poses at this θ', \\\n  ";
  b << "'" << tf << "' index 0 using 1:2 with lines lw 2.5 lc rgb '#1f77b4' title 'T_1 (cable 1, A_1 = (−a, 0))', \\\n"
    << "  '' index 0 using 1:3 with lines lw 2.5 lc rgb '#ff7f0e' title 'T_2 (cable 2, A_2 = (a, 0))', \\\n"
    << "  " << dat(lim.T_min) << " with lines dt 2 lw 1.5 lc rgb 'black' title " << gq("T_{min} = " + fmt(lim.T_min) + " N") << ", \\\n"
    << "  " << dat(lim.T_max) << " with lines dt 4 lw 1.5 lc rgb '#d62728' title " << gq("T_{max} = " + fmt(lim.T_max) + " N") << "\n";
  f.body = b.str();
  f.meta.caption = "Tensions T1, T2 [N] of the two cables that balance the spring at θ = " + fmt(th) + " rad, for " +
                   std::to_string(N) + " heights y across the domain (as the paper's Figure 6b/d), with the limits "
                   "T_min and T_max of the problem; shaded: the poses that meet every feasibility rule. Gaps are "
                   "singular poses (tensions undefined)." +
                   (clipped ? " The tension axis is clipped to [−0.5, 1.6] × T_max; the data file has the full values." : "");
  return f;
}

// 3. Spring index f over (θ, Δy) (paper Figure 5).
Fig spring_index_figure(DesignFrame& fr) {
  const Spring& s = fr.dm.spring;
  const Limits& lim = fr.dm.limits;
  const bool logf = std::isfinite(fr.fpos) && fr.fmax / fr.fpos > 20.0;
  Fig f = fr.map_figure("spring-index", "Spring stiffness index f of " + fr.who + " over (θ, Δy)",
                     "Spring stiffness index f over (θ, Δy = y − H_0)");
  std::ostringstream b;
  b << "set xlabel 'θ, bending angle [rad]'\nset ylabel 'Δy = y − H_0, compression [m]'\n" << fr.degrees << fr.range
    << "set yrange [" << dat(lim.y_min - s.H0 - fr.dyy / 2) << ":" << dat(lim.y_max - s.H0 + fr.dyy / 2) << "]\n"
    << kPalette << "set cblabel 'f = k_t · k_r [SI]" << (logf ? ", log scale" : "") << "' offset char 1.5,0\n" << (logf ? "set logscale cb\n" + log_cbtics(fr.fpos, fr.fmax) : "")
    << "set format y '%.3f'\nset format cb '%.4g'\n"
    << "plot '" << fr.mapfile << "' using 1:3:8 with image notitle\n";
  f.body = b.str();
  f.meta.caption = "Homogenised stiffness index f = k_t·k_r of the spring's stiffness K (eq. 14) at every grid node, "
                   "feasible or not, against θ and the compression Δy = y − H0 (as the paper's Figure 5, drawn as a "
                   "heat map). Range " + human(fr.fmin, 4) + " … " + human(fr.fmax, 4) + " (SI units)" +
                   (logf ? "; logarithmic colour scale" + (fr.fzero ? std::string(", on which the ") + std::to_string(fr.fzero) +
                                                                       " node(s) with f = 0 are blank"
                                                                 : std::string())
                         : std::string()) + ".";
  return f;
}

// 4. Joint stiffness index f_J over the workspace.
Fig joint_index_figure(DesignFrame& fr) {
  const Row& row = *fr.dc.row;
  const Limits& lim = fr.dm.limits;
  std::map<Reason, std::size_t>& counts = fr.counts;
  Fig f = fr.map_figure("joint-index", "Joint stiffness index f_J of " + fr.who + " over the workspace",
                     "Joint stiffness index f_J over the feasible workspace");
  const bool logcb = std::isfinite(fr.jmin) && fr.jmin > 0 && fr.jmax / fr.jmin > 20.0;
  std::ostringstream b;
  b << "set xlabel 'θ, bending angle [rad]'\nset ylabel 'y, height of the platform centre [m]'\n" << fr.degrees << fr.range
    << "set yrange [" << dat(lim.y_min - fr.dyy / 2) << ":" << dat(lim.y_max + fr.dyy / 2) << "]\n"
    << kPalette << "set cblabel 'f_J = k_{Jt} · k_{Jr} [SI]" << (logcb ? ", log scale" : "") << "' offset char 1.5,0\n"
    << (logcb ? "set logscale cb\n" + log_cbtics(fr.jmin, fr.jmax) : "") << "set format y '%.3f'\nset format cb '%.3g'\n"
    << "set key below Left reverse\nset bmargin 6\n";
  const bool pose_ok = std::isfinite(row.fJ_theta) && std::isfinite(row.fJ_y);
  if (counts[Reason::feasible] == 0) {
    b << "set label 'no feasible pose on this grid' at graph 0.5, graph 0.5 center front\n";
    b << "plot '" << fr.mapfile << "' using 1:2:($9) with image notitle, 1/0 notitle\n";
  } else {
    if (pose_ok)
      b << "set label 1 '' at " << dat(row.fJ_theta) << "," << dat(row.fJ_y) << " point pt 6 ps 2.5 lw 2.5 lc rgb '" << kSelected << "' front\n";
    b << "plot '" << fr.mapfile << "' using 1:2:9 with image notitle";
    if (pose_ok)
      b << ", \\\n  keyentry with points pt 6 ps 2.5 lw 2.5 lc rgb '" << kSelected << "' title "
        << gq("pose of the recorded min f_J = " + human(row.min_fJ, 6) + " (θ = " + fmt(row.fJ_theta, 4) + " rad, y = " +
              fmt(row.fJ_y, 4) + " m)") << " noenhanced";
    b << "\n";
  }
  f.body = b.str();
  f.meta.caption = "Homogenised joint stiffness index f_J = k_Jt·k_Jr of the Cartesian stiffness K_J (eqs. 20–23) at the "
                   "feasible grid nodes; infeasible poses are left blank. Grid range " + human(fr.jmin, 4) + " … " +
                   human(fr.jmax, 4) + (logcb ? " (logarithmic colour scale)" : "") +
                   "; the ring marks the pose of the recorded min f_J, which the workspace analysis locates on its "
                   "finer boundary samples.";
  return f;
}

}  // namespace

std::vector<Fig> design_figures(const Results& results, const DesignMaps& dm, const DesignContext& dc,
                                std::vector<std::string>* notes) {
  for (const std::string& n : dm.notes) notes->push_back(n);
  if (!dm.drawn) return {};
  const Row& row = *dc.row;
  const Limits& lim = dm.limits;
  const int ny = dm.ny, nt = dm.ntheta;
  DesignFrame fr(results, dm, dc);
  fr.who = "design #" + std::to_string(row.id) + " (" + dc.label + ")";
  fr.design_line = dc.label + " #" + std::to_string(row.id) + ": " + design_text(row) + ", " + material_text(row) + ", H0=" +
                   fmt(dm.spring.H0) + " m";
  fr.grid_line = model_line(results.model) + "; map " + std::to_string(ny) + " × " + std::to_string(nt) + " cells (y × θ)";
  fr.dth = (lim.theta_max - lim.theta_min) / nt;
  fr.dyy = (lim.y_max - lim.y_min) / ny;
  fr.mapfile = dc.role + "-map.dat";
  fr.range = "set xrange [" + dat(lim.theta_min - fr.dth / 2) + ":" + dat(lim.theta_max + fr.dth / 2) + "]\n";
  fr.degrees = "set x2label 'θ [°]'\nset link x2 via x*180/pi inverse x*pi/180\nset x2tics 10\nset xtics nomirror\n";
  map_data(&fr);
  return {workspace_figure(fr), tensions_figure(fr), spring_index_figure(fr), joint_index_figure(fr)};
}

}  // namespace springopt::report_detail
