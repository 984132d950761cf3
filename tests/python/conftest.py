"""pytest fixtures for the Python module's tests (ctest Python.Pytest.*; docs/PYTHON.md).

The module under test is the one built in build/python (PYTHONPATH), the CLI the one built
beside it (SPRINGOPT_CLI): every test compares the module with the CLI's own output for the
same inputs, so the CLI is the oracle of the binding (not of the physics)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("SPRINGOPT_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SPRINGOPT_CLI", str(SOURCE / "build" / "springopt"))
PAPER = str(SOURCE / "problems" / "zhang2020.json")
PAPER_DESIGN = "n=10,material=4,R=0.015,r=0.0015"


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: runs a whole study (ctest label slow)")


def run_cli(*args, expect_rc=0):
    """Runs the built CLI; returns (stdout, stderr); fails unless it exits with expect_rc."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)
    assert p.returncode == expect_rc, f"{args}: exit {p.returncode}\n{p.stderr}"
    return p.stdout, p.stderr


def cli_json(*args):
    return json.loads(run_cli(*args)[0])


def cli_error(command, *args):
    """The message of a CLI error (exit 2), without the 'springopt CMD: error: ' prefix."""
    _, err = run_cli(command, *args, expect_rc=2)
    prefix = f"springopt {command}: error: "
    assert err.startswith(prefix), err
    return err[len(prefix):].rstrip("\n")


def without_timings(j):
    """A results or evaluation document without its wall-clock times (docs/RESULTS-FORMAT.md)."""
    if isinstance(j, dict):
        return {k: without_timings(v) for k, v in j.items() if k not in ("timing_s", "timing")}
    if isinstance(j, list):
        return [without_timings(v) for v in j]
    return j


@pytest.fixture(scope="session")
def springopt():
    import springopt as so
    return so


@pytest.fixture()
def paper(springopt):
    return springopt.load_problem(PAPER)


def write_problem(tmp_path, edit, name="edited.json"):
    """A copy of the paper's problem with `edit(doc)` applied, its catalogues made absolute."""
    doc = json.loads(Path(PAPER).read_text())
    base = Path(PAPER).parent
    doc["materials"]["catalog"] = str((base / doc["materials"]["catalog"]).resolve())
    doc["checks"]["tensile_catalog"] = str((base / doc["checks"]["tensile_catalog"]).resolve())
    doc["search"]["space"]["series"] = str((base / doc["search"]["space"]["series"]).resolve())
    edit(doc)
    f = tmp_path / name
    f.write_text(json.dumps(doc, indent=1))
    return str(f)
