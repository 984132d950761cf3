#!/usr/bin/env python3
"""Python module overhead (docs/PYTHON.md): a Python evaluate call against the C++ call it
wraps, and a Python map against the CLI's map. Medians of repeated runs (the machine is
shared); CPU times beside wall times.

    PYTHONPATH=build/python python3 bench/python_overhead.py [--cli build/springopt] [--reps 15]

The C++ time of an evaluation is Evaluation.timing_s: evaluate_design's own wall time,
measured inside the same call, so the difference to the Python call's wall time is what
the binding adds (problem check, design conversion, GIL release, result object)."""
import argparse
import os
import resource
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import springopt

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "problems" / "zhang2020.json")
DESIGN = "n=10,material=4,R=0.015,r=0.0015"


def med(xs):
    return statistics.median(xs)


def bench_evaluate(p, reps):
    d = springopt.Design(10, 4, 0.015, 0.0015)
    springopt.evaluate(p, d)  # warm caches
    wall, inner, with_dict = [], [], []
    for _ in range(reps):
        t0 = time.perf_counter()
        e = springopt.evaluate(p, d)
        wall.append(time.perf_counter() - t0)
        inner.append(e.timing_s)
        t0 = time.perf_counter()
        e.to_dict()
        with_dict.append(time.perf_counter() - t0)
    over = [w - i for w, i in zip(wall, inner)]
    print(f"evaluate (paper's design), {reps} calls:")
    print(f"  Python call wall       median {med(wall) * 1e3:9.3f} ms")
    print(f"  C++ evaluate_design    median {med(inner) * 1e3:9.3f} ms  (Evaluation.timing_s)")
    print(f"  overhead per call      median {med(over) * 1e6:9.1f} us  ({med(over) / med(inner) * 100:.3f} % of the C++ call)")
    print(f"  to_dict() (CLI JSON)   median {med(with_dict) * 1e6:9.1f} us")
    # A cheap call shows the fixed cost alone: pose() is one pose evaluation.
    ts = []
    for _ in range(200):
        t0 = time.perf_counter()
        springopt.pose(p, d, 0.06, -0.6)
        ts.append(time.perf_counter() - t0)
    print(f"  pose() call wall       median {med(ts) * 1e6:9.1f} us  (one pose + its JSON; bench_evaluator gives the C++ pose)")


def cli_run(cli, args):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run([cli, *args], check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def bench_map(p, cli, reps, ny, nt):
    d = springopt.Design(10, 4, 0.015, 0.0015)
    py_wall, py_cpu, cli_wall, cli_cpu = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "map.csv")
        for _ in range(reps):
            c0, t0 = time.process_time(), time.perf_counter()
            springopt.map(p, d, ny, nt)
            py_wall.append(time.perf_counter() - t0)
            py_cpu.append(time.process_time() - c0)
            w, c = cli_run(cli, ["map", PAPER, "--design", DESIGN, "--ny", str(ny), "--ntheta", str(nt), "--out", out])
            cli_wall.append(w)
            cli_cpu.append(c)
    floor = [cli_run(cli, ["--version"]) for _ in range(reps)]
    n = (ny + 1) * (nt + 1)
    print(f"map {ny} x {nt} ({n} poses), {reps} runs each, alternating:")
    print(f"  Python map()   wall median {med(py_wall) * 1e3:9.2f} ms, CPU {med(py_cpu) * 1e3:9.2f} ms")
    print(f"  CLI map --out  wall median {med(cli_wall) * 1e3:9.2f} ms, CPU {med(cli_cpu) * 1e3:9.2f} ms"
          "  (process start, problem load, CSV text)")
    print(f"  CLI --version  wall median {med([f[0] for f in floor]) * 1e3:9.2f} ms, CPU {med([f[1] for f in floor]) * 1e3:9.2f} ms"
          "  (process start alone)")
    print(f"  ratio CLI / Python: wall {med(cli_wall) / med(py_wall):.2f}, CPU {med(cli_cpu) / med(py_cpu):.2f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=str(ROOT / "build" / "springopt"))
    ap.add_argument("--reps", type=int, default=15)
    a = ap.parse_args()
    p = springopt.load_problem(PAPER)
    print(f"springopt {springopt.__version__}, load average {os.getloadavg()[0]:.2f}")
    bench_evaluate(p, a.reps)
    bench_map(p, a.cli, max(5, a.reps // 3), 60, 74)
    bench_map(p, a.cli, max(5, a.reps // 3), 400, 400)


if __name__ == "__main__":
    main()
