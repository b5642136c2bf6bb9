"""The README's Quickstart runs as shown: every `$ pipetool ...` line of its blocks, in order, in an empty
folder, exits 0 and prints the lines the README shows (all but those with times, which vary)."""

from __future__ import annotations

import glob
import re
import shlex
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def _quickstart() -> list[tuple[list[str], list[str]]]:
    text = README.read_text()
    part = text[text.index("## Quickstart"):]
    part = part[:part.index("\n## ", 5)]
    steps = []
    for block in re.findall(r"```\n(.*?)```", part, re.S):
        for line in block.splitlines():
            if line.startswith("$ pipetool "):
                steps.append((shlex.split(line[2:])[1:], []))
            elif steps:
                steps[-1][1].append(line)
    return steps


def _timeless(line: str) -> bool:
    return not re.search(r"\d ms\b|[┃│┏┡└]", line) and line.strip() != ""


def test_the_quickstart_runs_as_the_readme_shows(cli, tmp_path, monkeypatch):
    steps = _quickstart()
    assert [s[0][0] for s in steps] == ["gen", "route", "route", "score", "render", "render", "export", "bom"]
    monkeypatch.chdir(tmp_path)
    for args, shown in steps:
        args = [x for a in args for x in (sorted(glob.glob(a)) if "*" in a else [a])]  # as the shell would
        r = cli(*args)
        assert r.exit_code == 0, (args, r.output)
        printed = {line.strip() for line in r.output.splitlines()}
        for line in filter(_timeless, shown):
            assert line.strip() in printed, (args, line, r.output)
