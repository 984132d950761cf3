"""The type stub (springopt.pyi) names what the module has, and the docstrings carry units."""
import ast
import os
from pathlib import Path

STUB = Path(os.environ.get("SPRINGOPT_SOURCE_DIR", Path(__file__).resolve().parents[2])) / "python" / "springopt.pyi"


def stub_names():
    tree = ast.parse(STUB.read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        elif isinstance(node, ast.Assign):
            top.update(t.id for t in node.targets)
        if isinstance(node, ast.ClassDef):
            names = set()
            for b in node.body:
                if isinstance(b, ast.FunctionDef):
                    names.add(b.name)
                elif isinstance(b, ast.AnnAssign):
                    names.add(b.target.id)
            members[node.name] = names
    return top, members


def test_stub_and_module_name_the_same_things(springopt):
    top, members = stub_names()
    public = {n for n in dir(springopt) if not n.startswith("_")}
    assert public - top == set(), "in the module, not in the stub"
    assert {n for n in top if not n.startswith("_")} - public - {"DesignLike"} == set(), "in the stub, not in the module"
    assert springopt.__version__ and springopt.REASONS[0] == "feasible"
    for cls, names in members.items():
        if issubclass(getattr(springopt, cls), BaseException):
            continue  # InputError: its members are ValueError's
        have = {n for n in dir(getattr(springopt, cls)) if not n.startswith("_")}
        assert names - have - {"__init__", "__getattr__", "__bool__"} == set(), cls
        # A new figure (src/figures.cpp) is a new Evaluation attribute: add it to python/springopt.pyi.
        assert have - names == set(), f"springopt.{cls} has these, python/springopt.pyi does not"


def test_docstrings_give_units_and_equations(springopt):
    assert "[m rad]" in springopt.evaluate.__doc__ and "eqs." in springopt.evaluate.__doc__
    assert "[m]" in springopt.Design.R.__doc__
    assert "[m*rad]" in springopt.Evaluation.A_w.__doc__
