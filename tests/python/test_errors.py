"""Errors raise springopt.InputError (a ValueError) with the CLI's message."""
import pytest

from conftest import PAPER, PAPER_DESIGN, cli_error, write_problem


def test_input_error_is_a_value_error(springopt):
    assert issubclass(springopt.InputError, ValueError)


def test_missing_problem_file(springopt, tmp_path):
    missing = str(tmp_path / "nope.json")
    with pytest.raises(springopt.InputError) as e:
        springopt.load_problem(missing)
    assert str(e.value) == cli_error("evaluate", missing)


def test_bad_design_text_and_bad_design_values(springopt, paper):
    for text in ("n=0,material=4,R=0.015,r=0.0015", "n=10,material=99,R=0.015,r=0.0015",
                 "n=10,material=4,R=0.015", "n=10,material=4,R=15,r=0.0015"):
        with pytest.raises(springopt.InputError) as e:
            springopt.evaluate(paper, text)
        assert str(e.value) == cli_error("evaluate", PAPER, "--design", text), text
    with pytest.raises(springopt.InputError) as e:
        springopt.evaluate(paper, springopt.Design(10, 4, 0.0015, 0.015))  # r > R
    assert "must be < R" in str(e.value)


def test_pose_and_map_arguments(springopt, paper):
    with pytest.raises(springopt.InputError) as e:
        springopt.pose(paper, PAPER_DESIGN, -0.01, 0.0)
    assert str(e.value) == cli_error("pose", PAPER, "--design", PAPER_DESIGN, "--y", "-0.01", "--theta", "0")
    with pytest.raises(springopt.InputError) as e:
        springopt.pose(paper, PAPER_DESIGN, 0.06, 2.0)
    assert str(e.value) == cli_error("pose", PAPER, "--design", PAPER_DESIGN, "--y", "0.06", "--theta", "2.0")
    with pytest.raises(springopt.InputError) as e:
        springopt.map(paper, PAPER_DESIGN, 0, 10)
    assert str(e.value) == cli_error("map", PAPER, "--design", PAPER_DESIGN, "--ny", "0")


def test_a_changed_field_that_breaks_a_rule_is_refused_with_the_parsers_message(springopt, tmp_path):
    base = write_problem(tmp_path, lambda doc: None, "base.json")
    bad = write_problem(tmp_path, lambda doc: doc["limits"].update(T_min=500.0), "bad.json")
    p = springopt.load_problem(base)
    p.limits.T_min = 500.0  # above T_max = 300
    with pytest.raises(springopt.InputError) as e:
        springopt.evaluate(p, PAPER_DESIGN)
    assert str(e.value) == cli_error("evaluate", bad, "--design", PAPER_DESIGN).replace(bad, base)
    p.limits.T_min = 1.0  # repaired: evaluates again
    assert springopt.evaluate(p, PAPER_DESIGN).A_w > 0
    with pytest.raises(springopt.InputError):
        p.model.spring.dx_form = "sideways"


def test_problem_without_a_design(springopt, tmp_path):
    f = write_problem(tmp_path, lambda doc: doc.pop("design"))
    p = springopt.load_problem(f)
    with pytest.raises(springopt.InputError) as e:
        springopt.evaluate(p)
    assert str(e.value) == cli_error("evaluate", f)
