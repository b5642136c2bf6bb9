"""The shape of the code: imports run one way (no cycles, counting imports inside functions too), and only the
CLI talks to the terminal or exits."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "pipetool"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PKG.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in PKG.rglob("*.py")}


def _resolve(mod: str, is_pkg: bool, level: int, target: str | None) -> str:
    base = mod.split(".") if is_pkg else mod.split(".")[:-1]
    base = base[:len(base) - (level - 1)] if level > 1 else base
    return ".".join(base + ([target] if target else []))


def import_graph() -> dict[str, set[str]]:
    mods = _modules()
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for mod, path in mods.items():
        is_pkg = path.name == "__init__.py"
        for node in ast.walk(ast.parse(path.read_text())):
            names: list[str] = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = _resolve(mod, is_pkg, node.level, node.module) if node.level else (node.module or "")
                names = [base] + [f"{base}.{a.name}" for a in node.names]
            for name in names:
                # the deepest pipetool module the name refers to
                while name and name not in mods:
                    name = name.rpartition(".")[0]
                if name.startswith("pipetool") and name != mod:
                    # importing a.b.c also imports a.b's and a's __init__, which are leaves here
                    graph[mod].add(name)
    return graph


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in sorted(graph[n]):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def test_the_import_graph_has_no_cycle():
    graph = import_graph()
    assert "pipetool.router" in graph["pipetool.batch"]  # the graph sees imports inside functions
    assert _cycle(graph) is None, " -> ".join(_cycle(graph))


def test_the_cycle_finder_finds_one():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]


def test_the_scorer_and_the_environment_never_import_the_router():
    graph = import_graph()
    for mod in ("pipetool.scoring", "pipetool.rl.env", "pipetool.problem", "pipetool.objective"):
        assert "pipetool.router" not in graph[mod], mod


def test_only_the_cli_prints_or_exits():
    offenders = []
    for mod, path in _modules().items():
        if mod in ("pipetool.cli", "pipetool.__main__"):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("print", "exit"):
                offenders.append(f"{mod}:{node.lineno} {node.func.id}()")
            if isinstance(node, ast.Raise) and node.exc is not None:
                exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
                name = exc.attr if isinstance(exc, ast.Attribute) else getattr(exc, "id", "")
                if name in ("SystemExit", "Exit"):
                    offenders.append(f"{mod}:{node.lineno} raise {name}")
            if isinstance(node, ast.Attribute) and node.attr == "exit" and getattr(node.value, "id", "") == "sys":
                offenders.append(f"{mod}:{node.lineno} sys.exit")
    assert offenders == []


def test_method_names_live_in_one_registry():
    """No module but the registry spells out the list of methods."""
    from pipetool.methods import METHOD_NAMES

    for mod, path in _modules().items():
        if mod == "pipetool.methods":
            continue
        text = path.read_text()
        for a in METHOD_NAMES:
            for b in METHOD_NAMES:
                if a != b:
                    assert f'("{a}", "{b}"' not in text, f"{mod} lists the methods"


def test_every_registered_method_is_a_solver_of_one_problem():
    """One interface: each method of the registry routes the same PipeProblem and returns a RouteResult whose
    cost is the objective's for its cells; only the exact ones say they are exact."""
    from pipetool.generate import generate_room
    from pipetool.methods import METHODS, make_solver
    from pipetool.objective import PRESETS, int_route_cost
    from pipetool.problem import RouteResult, SceneProblems

    w = PRESETS["length+elbow+install"]
    problem = SceneProblems(generate_room(3, 9)).problem(0)
    costs = {}
    for name, entry in METHODS.items():
        solver = make_solver(name, **({} if entry.exact else {"weights": w}))
        assert solver.name == name and solver.exact == entry.exact
        r = solver.solve(problem, w)
        assert isinstance(r, RouteResult) and r.cells is not None
        assert r.cost == int_route_cost(w, r.cells, problem.start, problem.end, problem.d)
        costs[name] = r.cost
    assert costs["astar"] == costs["dijkstra"] <= costs["drl"]


def test_the_learned_router_sees_the_structure_d_not_the_pipes_before_it():
    from pipetool.generate import GenConfig, generate_room
    from pipetool.methods import make_solver
    from pipetool.objective import PRESETS
    from pipetool.occupancy import routing_order
    from pipetool.problem import SceneProblems
    from pipetool.rl.env import RoutingTask

    scene = generate_room(5, 2, GenConfig(pipes=3))
    problems = SceneProblems(scene)
    first, second = routing_order(scene.pipes)[:2]
    laid = make_solver("astar").solve(problems.problem(first), PRESETS["length"]).cells
    placed = problems.problem(second, [(laid, problems.fps[first])])
    alone = problems.problem(second)
    assert (placed.usable != alone.usable).any()  # the first pipe is in the way ...
    task = RoutingTask(placed)
    assert (task.d == alone.d).all() and (task.d == problems.d[second]).all()  # ... but not in d


def test_every_picture_and_page_the_docs_show_is_in_the_repository():
    """A file under renders/ that the README or a doc links to is committed (not only on this machine): a clean
    clone shows it."""
    import re
    import subprocess

    root = PKG.parent
    try:
        tracked = set(subprocess.run(["git", "ls-files", "renders"], cwd=root, capture_output=True, text=True,
                                     check=True).stdout.split())
    except (OSError, subprocess.CalledProcessError):
        import pytest

        pytest.skip("not a git checkout")
    linked = set()
    for doc in [root / "README.md", *sorted((root / "docs").glob("*.md"))]:
        linked |= set(re.findall(r"\]\((?:\.\./)?(renders/[\w.-]+)\)", doc.read_text()))  # links and pictures
    assert linked and linked <= tracked, sorted(linked - tracked)


def test_the_cli_and_the_big_steps_stay_split():
    """Issue 30: the CLI only parses, calls and prints, so no function of cli.py is above radon's grade C
    (cyclomatic complexity 20); render.py's and scene.py's functions are split along their steps the same way."""
    cc = pytest.importorskip("radon.complexity", reason="radon is a dev dependency (make installs it)")
    too_complex = []
    for name in ("cli.py", "render.py", "scene.py"):
        for block in cc.cc_visit((PKG / name).read_text()):
            for f in [block, *getattr(block, "methods", [])]:
                if f.complexity > 20:
                    too_complex.append(f"{name}:{f.lineno} {f.name} ({f.complexity})")
    assert not too_complex, too_complex


def test_the_complexity_check_sees_a_branchy_function():
    cc = pytest.importorskip("radon.complexity", reason="radon is a dev dependency (make installs it)")
    src = "def f(x):\n" + "".join(f"    if x == {i}:\n        return {i}\n" for i in range(25))
    assert cc.cc_visit(src)[0].complexity > 20
