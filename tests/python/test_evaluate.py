"""evaluate, pose and map against the CLI's output for the same inputs, the figures
against closed forms, and the numpy arrays' shapes, dtypes and ownership."""
import csv
import io
import json
import math

import numpy as np
import pytest

from conftest import PAPER, PAPER_DESIGN, cli_json, run_cli, without_timings, write_problem


def test_evaluate_is_the_clis_evaluate_json(springopt, paper):
    # Catches: a binding that drops or renames a key, converts a number lossily, or
    # evaluates with other model options than the problem's.
    py = springopt.evaluate(paper, PAPER_DESIGN).to_dict()
    cli = cli_json("evaluate", PAPER, "--design", PAPER_DESIGN)
    assert py["timing_s"] > 0
    assert without_timings(py) == without_timings(cli)


def test_figures_are_attributes_and_agree_with_closed_forms(springopt, paper):
    e = springopt.evaluate(paper, springopt.Design(10, 4, 0.015, 0.0015))
    d = e.to_dict()
    assert e.A_w == d["A_w"] and e.min_fJ == d["min_fJ"] and e.A_xy == d["A_xy"]
    figs = e.figures()
    assert figs.keys() == d["figures"].keys()
    for k, v in d["figures"].items():  # JSON writes NaN as null
        assert (math.isnan(figs[k]) and v is None) or figs[k] == v == getattr(e, k), k
    # Independent value: the axial rate G d^4 / (8 D^3 n) with D = 2R, d = 2r, from the
    # catalogue's G (a binding that passed R for D, or swapped R and r, fails it).
    m4 = next(m for m in paper.materials if m.id == 4)
    assert e.rate_model == pytest.approx(m4.G * 0.003**4 / (8 * 0.03**3 * 10), rel=1e-12)
    assert 0 < e.A_w < (0.095 - 0.035) * 1.48  # inside the (y, theta) domain's area
    assert e.design.n == 10 and e.design.material == 4
    assert str(e.design) == PAPER_DESIGN


def test_without_a_design_the_problems_design_is_used(springopt, paper):
    assert springopt.evaluate(paper).A_w == springopt.evaluate(paper, paper.design).A_w


def test_pose_is_the_clis_pose_json(springopt, paper):
    py = springopt.pose(paper, PAPER_DESIGN, 0.06, -0.6)
    cli = cli_json("pose", PAPER, "--design", PAPER_DESIGN, "--y", "0.06", "--theta", "-0.6")
    assert py.to_dict() == cli
    assert py.fJ == cli["fJ"] and py.reason == cli["reason"]
    assert py.Kp.shape == (3, 3) and py.Kp.dtype == np.float64
    np.testing.assert_array_equal(py.Kp, np.array(cli["Kp"]))
    np.testing.assert_array_equal(py.KJ, np.array(cli["KJ"]))
    np.testing.assert_array_equal(py.T, np.array(cli["T"]))


def read_csv_map(text):
    rows = list(csv.DictReader(io.StringIO(text)))
    return rows


def test_map_agrees_with_the_clis_csv_row_by_row(springopt, paper):
    # Catches: a transposed grid (y must be fastest), a wrong reason code table, a column
    # filled from the wrong field (T1/T2, f/fJ).
    ny, nt = 12, 9
    m = springopt.map(paper, PAPER_DESIGN, ny, nt)
    rows = read_csv_map(run_cli("map", PAPER, "--design", PAPER_DESIGN, "--ny", str(ny), "--ntheta", str(nt))[0])
    assert len(rows) == (ny + 1) * (nt + 1)
    for key in ("y", "theta", "x", "T1", "T2", "f", "fJ"):
        a = m[key]
        assert a.shape == (nt + 1, ny + 1) and a.dtype == np.float64, key
        cli = np.array([float(r[key]) for r in rows]).reshape(nt + 1, ny + 1)
        np.testing.assert_allclose(a, cli, rtol=1e-9, atol=1e-300, equal_nan=True, err_msg=key)  # CSV has 10 digits
    assert m["feasible"].dtype == np.bool_ and m["reason"].dtype == np.uint8
    assert m["feasible"].ravel().tolist() == [r["feasible"] == "1" for r in rows]
    assert [springopt.REASONS[c] for c in m["reason"].ravel()] == [r["reason"] for r in rows]
    # y fastest: constant theta along a row, constant y down a column.
    assert np.all(m["theta"] == m["theta"][:, :1]) and np.all(m["y"] == m["y"][:1, :])
    assert m["feasible"].any() and not m["feasible"].all()


def test_map_arrays_view_cpp_buffers_without_a_copy(springopt, paper):
    m = springopt.map(paper, PAPER_DESIGN, 8, 6)
    for key, a in m.items():
        assert not a.flags.owndata and a.base is not None, key  # a view of the owner below
        assert a.flags.c_contiguous, key
    # The buffers stay alive with the arrays alone (the owner is the arrays' base).
    y = m["y"]
    del m
    assert y.shape == (7, 9) and np.isfinite(y).all()


def test_changed_fields_are_what_the_cli_computes_for_the_changed_file(springopt, tmp_path):
    # Catches: a field write that does not reach the computation, or reaches another field.
    def edit(doc):
        doc["limits"]["T_max"] = 120.0
        doc["spring"]["free_height"] = 0.1
        doc["model"]["workspace"] = {"ny": 16}
    edited = write_problem(tmp_path, edit)
    base = write_problem(tmp_path, lambda doc: None, "base.json")
    p = springopt.load_problem(base)
    before = springopt.evaluate(p, PAPER_DESIGN).A_w
    p.limits.T_max = 120.0
    p.free_height = 0.1
    p.model.workspace.ny = 16
    py = springopt.evaluate(p, PAPER_DESIGN).to_dict()
    cli = cli_json("evaluate", edited, "--design", PAPER_DESIGN)
    assert py["A_w"] != before
    py["problem"] = cli["problem"]  # the file names differ, nothing else may
    assert without_timings(py) == without_timings(cli)
    assert p.to_dict()["limits"]["T_max"] == 120.0


def test_materials_cannot_be_appended_to_silently(paper):
    # Issue 30: p.materials.append(...) changed a fresh copy and did nothing; a tuple raises.
    assert isinstance(paper.materials, tuple)
    with pytest.raises(AttributeError):
        paper.materials.append(paper.materials[0])
