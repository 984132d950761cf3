#!/usr/bin/env python3
"""springopt from Python: the paper's problem, its design, the workspace map, the Pareto
front and a spring picked from a stock list (docs/PYTHON.md).

    PYTHONPATH=build/python python3 examples/python_quickstart.py OUTDIR

Runs headless (matplotlib's Agg backend; Debian: python3-matplotlib) and writes
OUTDIR/workspace_map.png and OUTDIR/pareto_front.png. Cells are marked `# %%`, so an
editor can run it as a notebook."""
# %% Setup
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: no display needed
import matplotlib.pyplot as plt
import numpy as np

import springopt

if len(sys.argv) != 2:
    sys.exit(__doc__)
out = Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
root = Path(__file__).resolve().parents[1]

# %% The paper's problem and its chosen design (n = 10, No. 4, R = 0.015 m, r = 0.0015 m)
problem = springopt.load_problem(str(root / "problems" / "zhang2020.json"))
paper = springopt.Design(n=10, material=4, R=0.015, r=0.0015)
e = springopt.evaluate(problem, paper)
print(f"{paper}: A_w = {e.A_w:.7f} m rad (± {e.A_w_error:.1e}), A_xy = {e.A_xy:.4e} m^2, "
      f"min f_J = {e.min_fJ:.4g} at (y, theta) = {e.min_fJ_pose}")

# %% The workspace map: feasible poses and why the others are not (eqs. 15-17)
m = springopt.map(problem, paper, ny=120, ntheta=148)
fig, ax = plt.subplots(figsize=(7, 4.5))
reasons = np.unique(m["reason"])
cmap = plt.get_cmap("tab10", len(springopt.REASONS))
for code in reasons:
    sel = m["reason"] == code
    ax.scatter(m["theta"][sel], m["y"][sel], s=4, color=cmap(int(code)), label=springopt.REASONS[code])
fJ = np.where(m["feasible"], m["fJ"], np.nan)
cs = ax.contour(m["theta"], m["y"], fJ, levels=6, colors="k", linewidths=0.6)
ax.clabel(cs, fontsize=6, fmt="%.2g")
ax.set(xlabel="theta [rad]", ylabel="y [m]", title=f"Workspace of {paper} (contours: f_J)")
ax.legend(fontsize=7, markerscale=3, loc="lower left")
fig.tight_layout()
fig.savefig(out / "workspace_map.png", dpi=130)

# %% The paper's staged study: every design, the Pareto front of (A_w, min f_J), the selection
study = springopt.run_study(problem)
pts = np.array([(ev.A_w, ev.min_fJ) for ev in study.evaluations])
front = np.array([(ev.A_w, ev.min_fJ) for ev in study.front])
fig, ax = plt.subplots(figsize=(6, 4.5))
ax.scatter(pts[:, 0], pts[:, 1], s=10, color="0.7", label="evaluated")
ax.scatter(front[:, 0], front[:, 1], s=24, color="C3", label="Pareto front (admissible)")
if study.selected is not None:
    ax.scatter([study.selected.A_w], [study.selected.min_fJ], s=90, facecolor="none", edgecolor="k",
               label=f"selected {study.selected.design}")
ax.scatter([e.A_w], [e.min_fJ], marker="x", color="C0", label="the paper's design")
ax.set(xlabel="A_w [m rad]", ylabel="min f_J", title="zhang2020: staged study")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out / "pareto_front.png", dpi=130)
print(study.summary())

# %% A spring from a stock list (catalogs/example-stock.csv, an invented example list)
stock = springopt.run_study(springopt.load_problem(str(root / "problems" / "example-stock.json")))
pick = stock.selected
if pick is None:
    print("no part of the stock list is admissible")
else:
    print(f"stock pick: {pick.design}, A_w = {pick.A_w:.6f} m rad, "
          f"min f_J = {pick.min_fJ:.4g}, price {pick.price} EUR")
print(f"figures in {out}/")
