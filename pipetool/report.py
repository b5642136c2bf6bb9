"""The paper's Table 2 and Figures 2 and 3, regenerated from our files (`make reproduce` runs these).

    python -m pipetool.report table2 LAYOUT... --out renders/table2
    python -m pipetool.report figure2 --out renders/figure2.png
    python -m pipetool.report figure3 --layouts layouts --out renders
"""

from __future__ import annotations

import argparse
import csv
import io
import os
import platform
import statistics
import sys
from pathlib import Path

from .fileio import write_atomic
from .paper import CONSTRAINT_LABELS, MACHINE, TABLE2

ROOT = Path(__file__).resolve().parents[1]
METHOD_NAMES = {"dijkstra": "Dijkstra", "astar": "A*", "drl": "DRL"}


def machine_line() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{os.cpu_count()} cores of {cpu}, Python {platform.python_version()}, {platform.system()}; no GPU"


def table2(layouts: list[str], out: Path) -> str:
    """Write OUT.md and OUT.csv: our rows per (method, constraint) beside the paper's. Returns the markdown."""
    from .scoring import aggregate, score_layout

    scores = []
    for p in layouts:
        scores.extend(score_layout(p))
    rows = aggregate(scores)
    head = ["algorithm", "constraint", "routes", "success", "length", "elbows", "install", "time_s",
            "paper_length", "paper_elbows", "paper_install", "paper_time_s"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(head)
    md = ["| Algorithm | Constraint | Success | Length | Elbow | Installation distance | Time (s) | "
          "paper: Length | Elbow | Installation distance | Time (s) |",
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    fmt = lambda v, d=2: "-" if v is None else f"{v:.{d}f}"  # noqa: E731
    for r in rows:
        paper = TABLE2.get((r.method, r.constraint), (None,) * 4)
        w.writerow([r.method, r.constraint, r.routes, round(r.success_rate, 4), *(
            "" if v is None else round(v, 6) for v in (r.length, r.elbows, r.install, r.time_s, *paper))])
        md.append(f"| {METHOD_NAMES.get(r.method, r.method)} | {CONSTRAINT_LABELS.get(r.constraint, r.constraint)} "
                  f"| {r.success_rate:.0%} | {fmt(r.length)} | {fmt(r.elbows)} | {fmt(r.install)} | "
                  f"{fmt(r.time_s, 4)} | {fmt(paper[0])} | {fmt(paper[1])} | {fmt(paper[2])} | {fmt(paper[3], 3)} |")
    n_rooms = len({s.scene for s in scores})
    text = "\n".join([
        f"Table 2, regenerated: {n_rooms} generated rooms, means over the routed pipes. Constraint 1 is length, "
        "2 elbows, 3 installation distance (the presets length, length+elbow, length+elbow+install). Length and "
        "installation distance are in cells of 0.1 m; time is per route, after start-up.", "",
        *md, "",
        f"Ours: {machine_line()}. The paper's: {MACHINE}.", ""])
    write_atomic(out.with_suffix(".md"), text)
    write_atomic(out.with_suffix(".csv"), buf.getvalue())
    return text


def _read_log(path: Path) -> list[dict]:
    with open(path) as f:
        return [{k: (float(v) if k != "phase" and v != "" else (None if v == "" else v)) for k, v in row.items()}
                for row in csv.DictReader(f)]


FIGURE2_RUNS = {
    "(a) observation": [("all features (shipped)", "models/drl-length+elbow+install.log.csv"),
                        ("without angle", "models/ablations/no-angle.log.csv")],
    "(b) reward": [("elbow -5 (shipped)", "models/drl-length+elbow+install.log.csv"),
                   ("elbow -20", "models/ablations/elbow-20.log.csv")],
}


def figure2(out: Path, root: Path = ROOT) -> None:
    """Success rate against training time, for the observation and the reward ablations (paper's Figure 2)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), dpi=110, sharey=True)
    for ax, (title, runs) in zip(axes, FIGURE2_RUNS.items()):
        for label, rel in runs:
            path = root / rel
            if not path.exists():
                ax.text(0.5, 0.5, f"missing: {rel}", transform=ax.transAxes, ha="center")
                continue
            rows = _read_log(path)
            x = [r["wall_s"] / 60 for r in rows]
            y = [100 * r["success_rate"] for r in rows]
            ax.plot(x, y, marker="o", ms=3, label=label)
            ppo = next((r["wall_s"] / 60 for r in rows if r["phase"] in ("ppo", "final")), None)
            if ppo is not None:
                ax.axvline(ppo, color="0.8", lw=0.8, zorder=0)
        ax.set_title(f"{title}: length+elbow+install", fontsize=11)
        ax.set_xlabel("training time on this machine (min); grey line: PPO starts")
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize=9)
    axes[0].set_ylabel("success rate on 50 unseen rooms (%)")
    axes[0].set_ylim(-3, 103)
    fig.suptitle("Figure 2, regenerated: warm start (behaviour cloning, DAgger), then PPO", fontsize=12)
    fig.tight_layout()
    tmp = out.with_name(f".{out.name}.tmp.png")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, out)


def typical_room(layout_dir: Path, preset: str = "length+elbow+install") -> str:
    """The scene whose DRL / A* cost ratio is closest to the median ratio over all scenes."""
    from .layout import load_layout

    ratios = {}
    for p in sorted((layout_dir / f"astar__{preset}").glob("*.layout.yaml")):
        d = layout_dir / f"drl__{preset}" / p.name
        if not d.exists():
            continue
        a, b = load_layout(p).routes[0], load_layout(d).routes[0]
        if a.routed and b.routed:
            ratios[p.name[: -len(".layout.yaml")]] = b.metrics.cost / a.metrics.cost
    if not ratios:
        raise SystemExit(f"figure3: no routed astar and drl layouts under {layout_dir}")
    med = statistics.median(ratios.values())
    return min(sorted(ratios), key=lambda k: (abs(ratios[k] - med), k))


def figure3(layout_dir: Path, out_dir: Path, presets=("length", "length+elbow", "length+elbow+install"),
            methods=("dijkstra", "astar", "drl"), size=(1280, 960)) -> str:
    """renders/figure3.png (DRL against A* in a typical room) and one PNG per method and constraint."""
    from .layout import load_layout
    from .render import build_model, render_png
    from .scene import load_scene
    from .scoring import resolve_scene_path

    name = typical_room(layout_dir)
    main = "length+elbow+install"
    lay = {(m, w): load_layout(layout_dir / f"{m}__{w}" / f"{name}.layout.yaml") for m in methods for w in presets}
    first = layout_dir / f"astar__{main}" / f"{name}.layout.yaml"
    scene = load_scene(resolve_scene_path(lay["astar", main], str(first)))
    model, legend = build_model(scene, [lay["drl", main], lay["astar", main]], ["DRL", "A*"])
    render_png(model, legend, scene.room, out_dir / "figure3.png", size, "iso",
               f"Figure 3: {name}, DRL against A* (length+elbow+install)")
    for (m, w), layout in lay.items():
        model, legend = build_model(scene, [layout], [f"{METHOD_NAMES[m]} ({w})"])
        render_png(model, legend, scene.room, out_dir / f"{name}_{m}_{w}.png", size, "iso", f"{name}: {m}, {w}")
    return name


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(prog="python -m pipetool.report")
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("table2")
    t.add_argument("layouts", nargs="+")
    t.add_argument("--out", type=Path, required=True)
    f2 = sub.add_parser("figure2")
    f2.add_argument("--out", type=Path, required=True)
    f3 = sub.add_parser("figure3")
    f3.add_argument("--layouts", type=Path, required=True)
    f3.add_argument("--out", type=Path, required=True)
    a = ap.parse_args(argv)
    if a.cmd == "table2":
        sys.stdout.write(table2(a.layouts, a.out))
    elif a.cmd == "figure2":
        figure2(a.out)
        print(f"wrote {a.out}")
    else:
        name = figure3(a.layouts, a.out)
        print(f"wrote {a.out}/figure3.png and one PNG per method and constraint of {name}")


if __name__ == "__main__":
    main()
