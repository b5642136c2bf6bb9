"""The documentation site (MkDocs, `make docs`): it builds in strict mode, where any warning (a broken link, a
page missing from the nav) fails it, and its command reference is what the CLI says today."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_the_command_reference_is_generated_from_the_cli():
    sys.path.insert(0, str(ROOT / "docs" / "hooks"))
    try:
        from commands import reference
    finally:
        sys.path.pop(0)
    assert (ROOT / "docs" / "commands.md").read_text() == reference(), "run `make docs` to regenerate it"


def test_the_site_builds_without_a_warning(tmp_path):
    pytest.importorskip("mkdocs", reason="mkdocs is in the dev extra (make test installs it)")
    r = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(ROOT / "mkdocs.yml"),
                        "-d", str(tmp_path / "site")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "WARNING" not in r.stderr, r.stderr
    site = tmp_path / "site"
    assert (site / "index.html").exists() and (site / "commands.html").exists()
    assert "pipetool route" in (site / "commands.html").read_text()
    home = (site / "index.html").read_text()
    assert 'href="formats.html"' in home and 'href="docs/' not in home  # the README's links, rewritten
    assert (site / "renders" / "figure3.png").exists()


def _doc_commands():
    import re
    import shlex

    for doc in sorted((ROOT / "docs").glob("*.md")) + [ROOT / "README.md"]:
        if doc.name == "commands.md":
            continue
        for block in re.findall(r"```[a-z]*\n(.*?)```", doc.read_text(), re.S):
            for line in block.replace("\\\n", " ").splitlines():
                line = line.removeprefix("$ ").strip()
                if line.startswith("pipetool "):
                    yield doc.name, shlex.split(line.split("  #")[0].split(" # ")[0])[1:]


def _shell_blocks():
    """Each shell block (a fence with no language) of docs/, with its page and the reason it is not run, if the
    line before it gives one (`<!-- not run: ... -->`)."""
    for doc in sorted((ROOT / "docs").glob("*.md")):
        if doc.name == "commands.md":
            continue
        lines, fence = doc.read_text().splitlines(), None
        for n, line in enumerate(lines):
            if fence is None and line.startswith("```"):
                fence = (n, line[3:].strip())
            elif fence is not None and line.startswith("```"):
                start, lang = fence
                fence = None
                if not lang:
                    before = lines[start - 1] if start else ""
                    why = before[len("<!-- not run: "):-len(" -->")] if before.startswith("<!-- not run: ") else None
                    yield doc.name, why, "\n".join(lines[start + 1:n])


def test_the_docs_shell_blocks_run_as_shown(cli, tmp_path, monkeypatch):
    """Every shell block of the docs runs here as written, in a fresh folder holding the repository's examples/,
    each line exiting 0 and writing the files its --out names; a block that cannot (minutes of training, Ray on
    several machines, the shared office model) says so and why on the line before it, naming what tests it."""
    import shlex
    import shutil

    shutil.copytree(ROOT / "examples", tmp_path / "examples")
    monkeypatch.chdir(tmp_path)
    ran, not_run = 0, []
    for doc, why, block in _shell_blocks():
        if why is not None:
            assert "test" in why or "make " in why, (doc, why)  # says what runs it instead
            not_run.append(doc)
            continue
        for line in block.replace("\\\n", " ").splitlines():
            if not line.strip():
                continue
            args = shlex.split(line.split("  #")[0])
            assert args[0] == "pipetool", (doc, line)
            r = cli(*args[1:])
            assert r.exit_code == 0, (doc, line, r.stderr)
            if "--out" in args:
                assert (tmp_path / args[args.index("--out") + 1]).exists(), (doc, line)
            ran += 1
    assert ran >= 3 and len(not_run) <= 4, (ran, not_run)


def test_every_command_line_in_the_docs_parses_against_todays_cli():
    """Each `pipetool ...` line of a shell block in the README and docs/ names a command and options that exist,
    with values they accept (parsed by the CLI itself, not run: some need a model, Ray or hours)."""
    import typer

    from pipetool.cli import app

    root = typer.main.get_command(app)
    seen = 0
    for doc, args in _doc_commands():
        args = args[1:] if args[0] == "--debug" else args
        cmd, rest = root.commands.get(args[0]), args[1:]
        assert cmd is not None, (doc, args)
        if hasattr(cmd, "commands"):
            cmd, rest = cmd.commands[rest[0]], rest[1:]
        cmd.make_context(args[0], list(rest))  # raises on an unknown option or a bad value
        seen += 1
    assert seen >= 15


def test_every_key_score_prints_is_documented_with_its_unit(cli, write_yaml, tmp_path):
    import json
    import re

    from conftest import tiny_scene

    text = (ROOT / "docs" / "formats.md").read_text()
    part = text[text.index("### What `score` prints"):]
    documented = set(re.findall(r"^\| `([a-z_]+)` \|", part, re.M))
    doc = tiny_scene(room=[1.0, 0.6, 0.5], obstacles=[])
    doc["pipes"] = [{"id": "d", "start": [0.0, 0.15, 0.35], "end": [1.0, 0.15, 0.15], "system": "drainage"},
                    {"id": "n", "start": [0.0, 0.45, 0.25], "ends": [[1.0, 0.45, 0.25], [0.5, 0.6, 0.25]]}]
    out = tmp_path / "l.layout.yaml"
    assert cli("route", write_yaml(doc), "--out", out).exit_code == 0
    r = cli("score", out, "--json")
    assert r.exit_code == 0, r.output
    data = json.loads(r.stdout)
    printed = {k for row in data["routes"] + data["aggregate"] for k in row}
    assert "tees" in printed and "min_gradient" in printed  # the optional keys are exercised too
    assert printed <= documented, printed - documented


def _documented(heading: str, until: str | None = None) -> set[str]:
    """The keys formats.md documents under `heading`: each table's first column, and those its prose names."""
    import re

    text = (ROOT / "docs" / "formats.md").read_text()
    part = text[text.index(heading):]
    part = part[:part.index(until)] if until else part
    prose = "\n".join(line for line in part.splitlines() if not line.startswith("|"))
    return set(re.findall(r"^\| `([a-z_]+)` \|", part, re.M)) | set(re.findall(r"`([a-z_]+)`", prose))


def test_every_key_bom_and_clash_print_is_documented_with_its_unit(cli, write_yaml, tmp_path):
    import json

    from conftest import tiny_scene
    from pipetool.ifc.clash import Clash

    documented = _documented("### What `bom` and `clash` print")
    scene = write_yaml(tiny_scene())
    lay = tmp_path / "t.layout.yaml"
    assert cli("route", scene, "--out", lay).exit_code == 0
    r = cli("bom", lay, "--json")
    assert r.exit_code == 0, r.stderr
    doc = json.loads(r.stdout)
    printed = set(doc) | set(doc["layouts"][0]) | set(doc["total"]) | set(doc["layouts"][0]["lines"][0])
    clash = Clash("p1", "p1 segment 1", "g1", "g2", "IfcWall", "w", 0.01, (0.0, 0.0, 0.0)).as_dict()
    source = (ROOT / "pipetool" / "cli.py").read_text()
    top = source[source.index('json.dumps({"layout": str(layout), "model"'):]
    top = top[:top.index("indent=2")]
    printed |= set(clash) | {k for k in ("layout", "model", "tolerance_m", "pieces", "elements", "clashes")
                             if f'"{k}"' in top}
    assert len(printed) > 20 and printed <= documented, sorted(printed - documented)
