"""docs/commands.md, the command reference, generated from the CLI itself (every command's usage, its
docstring and each argument and option with its default and help): `make docs` writes it, and a test checks
the committed file is what the CLI gives today.

    python docs/hooks/commands.py [OUT]      # default docs/commands.md
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _cell(text: str) -> str:
    text = " ".join(str(text).split()).replace("\\[", "[")  # rich's escaped brackets, as --help prints them
    return text.replace("|", "\\|")


def _commands(group, prefix: str):
    import typer.core  # noqa: F401  (the click the app is built on)

    for name in sorted(group.commands):
        cmd = group.commands[name]
        if getattr(cmd, "hidden", False):
            continue
        if hasattr(cmd, "commands"):
            yield from _commands(cmd, f"{prefix} {name}")
        else:
            yield f"{prefix} {name}", cmd


def reference() -> str:
    import typer

    from pipetool.cli import app

    root = typer.main.get_command(app)
    out = ["# Commands", "", "[Back to the README](../README.md)", "",
           "Every command and option, generated from the CLI itself (`make docs`; a test keeps this page equal to "
           "what `pipetool CMD --help` says). Each command also has `--help`.", ""]
    out += ["| command | what it does |", "|---|---|"]
    cmds = list(_commands(root, "pipetool"))
    for path, cmd in cmds:
        anchor = path.replace(" ", "-")
        first = _cell((cmd.help or "").strip().split("\n\n")[0])
        out.append(f"| [`{path}`](#{anchor}) | {first} |")
    out.append("")
    for path, cmd in cmds:
        args = [p for p in cmd.params if p.param_type_name == "argument"]
        usage = " ".join([path] + [p.name.upper() + ("..." if p.nargs == -1 else "") for p in args]
                         + ["[OPTIONS]"])
        out += [f"## {path}", "", "```", usage, "```", "", " ".join((cmd.help or "").split()), ""]
        out += ["| argument or option | default | what it is |", "|---|---|---|"]
        for p in cmd.params:
            if p.param_type_name == "argument":
                name = f"`{p.name.upper()}`"
                default = "(required)" if p.required else ""
            else:
                names = list(p.opts) + [f"{o}" for o in p.secondary_opts]
                name = ", ".join(f"`{n}`" for n in names)
                if getattr(p, "is_flag", False) and not p.secondary_opts:
                    default = ""
                elif p.required:
                    default = "(required)"
                elif p.default is None or p.default == [] or p.default == ():
                    default = ""
                else:
                    default = f"`{p.default}`"
            out.append(f"| {name} | {default} | {_cell(getattr(p, 'help', None) or '')} |")
        out.append("")
    return "\n".join(out)


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "commands.md"
    tmp = target.with_suffix(".tmp")
    tmp.write_text(reference())
    tmp.replace(target)
    print(f"wrote {target}")
