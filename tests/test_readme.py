"""The README's Quickstart runs as shown: every `$ pipetool ...` line of its blocks, in order, in an empty
folder, exits 0 and prints the lines the README shows (all but those with times, which vary)."""

from __future__ import annotations

import glob
import re
import shlex
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def _quickstart() -> list[tuple[list[str], list[str]]]:
    """The Quickstart's steps in order: ("write", [name, text]) for a ```yaml block whose first line is
    `# NAME` (a file the reader writes), and (args, the lines shown after it) for each `$ pipetool` line."""
    text = README.read_text()
    part = text[text.index("## Quickstart"):]
    part = part[:part.index("\n## ", 5)]
    steps = []
    for kind, block in re.findall(r"```(yaml)?\n(.*?)```", part, re.S):
        if kind:
            first, _, body = block.partition("\n")
            steps.append((["write", first.removeprefix("# ").strip()], [body]))
            continue
        for line in block.splitlines():
            if line.startswith("$ pipetool "):
                steps.append((shlex.split(line[2:])[1:], []))
            elif steps:
                steps[-1][1].append(line)
    return steps


def _timeless(line: str) -> bool:
    return not re.search(r"\d m?s\b|[┃│┏┡└]", line) and line.strip() != ""


def test_the_quickstart_runs_as_the_readme_shows(cli, tmp_path, monkeypatch):
    steps = _quickstart()
    assert [s[0][0] for s in steps] == ["write", "route", "score", "render", "render", "export", "bom", "gen",
                                        "route", "score"]
    monkeypatch.chdir(tmp_path)
    for args, shown in steps:
        if args[0] == "write":  # the scene the reader writes by hand
            (tmp_path / args[1]).write_text(shown[0])
            continue
        args = [x for a in args for x in (sorted(glob.glob(a)) if "*" in a else [a])]  # as the shell would
        r = cli(*args)
        assert r.exit_code == 0, (args, r.output)
        printed = {line.strip() for line in r.output.splitlines()}
        for line in filter(_timeless, shown):
            assert line.strip() in printed, (args, line, r.output)


def test_the_readme_stays_short():
    """Issue 30: at most 250 lines; the rest is in docs/."""
    assert len(README.read_text().splitlines()) <= 250
