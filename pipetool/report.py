"""The paper's Table 2 and Figures 2 and 3, regenerated from our files (`make reproduce` runs these):

    pipetool report table2 LAYOUT... --out renders/table2
    pipetool report figure2 --out renders/figure2.png
    pipetool report figure3 --layouts layouts --out renders
"""

from __future__ import annotations

import csv
import io
import os
import platform
import statistics
from pathlib import Path
from typing import Optional

from .errors import InputError
from .fileio import write_atomic
from .methods import METHOD_NAMES, METHODS
from .objective import PRESETS
from .paper import CONSTRAINT_LABELS, MACHINE, TABLE2


def _label(method: str) -> str:
    return METHODS[method].label if method in METHODS else method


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
        md.append(f"| {_label(r.method)} | {CONSTRAINT_LABELS.get(r.constraint, r.constraint)} "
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
    "(a) observation": [("all features (shipped)", "drl-length+elbow+install.log.csv"),
                        ("without angle", "ablations/no-angle.log.csv")],
    "(b) reward": [("elbow -5 (shipped)", "drl-length+elbow+install.log.csv"),
                   ("elbow -20", "ablations/elbow-20.log.csv")],
}
"""Evaluation logs, relative to a models folder: ./models/ in the working directory where `pipetool train`
wrote one, else the shipped pipetool/models/ (pipetool.rl.solver.model_file)."""


def _trained_on(log: Path) -> str:
    """What the model beside an evaluation log trained and was evaluated on, from its readable metadata
    copy (NAME.yaml): the world rooms, the wide ones or the paper's."""
    import yaml

    side = log.with_name(log.name[:-len(".log.csv")] + ".yaml")
    try:
        rooms = (yaml.safe_load(side.read_text()) or {}).get("config", {}).get("rooms", "paper")
    except (OSError, yaml.YAMLError, AttributeError):
        return "rooms unknown"
    return {"world": "world rooms", "wide": "wide rooms", "paper": "paper rooms"}.get(rooms, "rooms unknown")


def figure2(out: Path, models: Optional[Path] = None) -> None:
    """Success rate (top) and cost relative to A* (bottom) against training time, for the observation and
    the reward ablations: the analogue of the paper's Figure 2. `models`: read every log from that folder."""
    import matplotlib

    from .rl.solver import model_file

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 7), dpi=110, sharex=True, sharey="row")
    for col, (title, runs) in enumerate(FIGURE2_RUNS.items()):
        top, bottom = axes[0, col], axes[1, col]
        for label, rel in runs:
            path = models / rel if models is not None else model_file(rel)
            if not path.exists():
                top.text(0.5, 0.5, f"missing: {rel}", transform=top.transAxes, ha="center")
                continue
            rows = _read_log(path)
            label = f"{label}: {_trained_on(path)}"
            x = [r["wall_s"] / 60 for r in rows]
            top.plot(x, [100 * r["success_rate"] for r in rows], marker="o", ms=3, label=label)
            bottom.plot(x, [r["cost_ratio"] if r["cost_ratio"] is not None else float("nan") for r in rows],
                        marker="o", ms=3, label=label)
            ppo = next((r["wall_s"] / 60 for r in rows if r["phase"] in ("ppo", "final")), None)
            if ppo is not None:
                for ax in (top, bottom):
                    ax.axvline(ppo, color="0.75", lw=0.8, zorder=0)
        top.set_title(f"{title}: length+elbow+install", fontsize=11)
        bottom.set_xlabel("training time on this machine (min); grey line: PPO starts")
        for ax in (top, bottom):
            ax.grid(alpha=0.3)
        top.legend(loc="lower right", fontsize=9)
    axes[0, 0].set_ylabel("greedy success on 50 unseen rooms (%)")
    axes[0, 0].set_ylim(-3, 103)
    axes[1, 0].set_ylabel("mean cost / A*'s optimum")
    fig.suptitle("Figure 2, regenerated: warm start (behaviour cloning, then DAgger), then PPO", fontsize=12)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    write_atomic(out, buf.getvalue())


def typical_room(layout_dir: Path, preset: str = "length+elbow+install") -> str:
    """Among the scenes where DRL's route differs from A*'s, the one whose cost ratio is closest to their
    median (where they are the same route there is nothing to compare); all scenes if none differ."""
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
        raise InputError(str(layout_dir), f"no routed astar__{preset} and drl__{preset} layouts of the same scenes "
                                          f"(run `make reproduce`, or route them)")
    differ = {k: v for k, v in ratios.items() if v > 1.0 + 1e-9}
    ratios = differ or ratios
    med = statistics.median(ratios.values())
    return min(sorted(ratios), key=lambda k: (abs(ratios[k] - med), k))


def figure3(layout_dir: Path, out_dir: Path, presets=tuple(PRESETS), methods=METHOD_NAMES,
            size=(1280, 960)) -> str:
    """renders/figure3.png (DRL against A* in a typical room), one PNG per method and constraint, and
    figure3.html: the room with every method's route under the main constraint, a toggle each, in the
    interactive view. Returns the room's name."""
    from .layout import check_scene, layout_scene, load_layout
    from .render import build_model, choose_pose, render_image, render_png, save_png, view_size

    name = typical_room(layout_dir)
    main = "length+elbow+install"
    files = {(m, w): layout_dir / f"{m}__{w}" / f"{name}.layout.yaml" for m in methods for w in presets}
    missing = [str(f) for f in files.values() if not f.exists()]
    if missing:  # every one of them at once, not the first
        raise InputError(str(layout_dir), f"figure3 needs room {name}'s layout for every method and constraint; "
                                          f"{len(missing)} missing: {', '.join(missing)} (run `make reproduce`, or "
                                          f"route them)")
    lay = {k: load_layout(f) for k, f in files.items()}
    first = layout_dir / f"astar__{main}" / f"{name}.layout.yaml"
    scene = layout_scene(lay["astar", main], str(first))
    for (m, w), layout in lay.items():
        check_scene(layout, str(layout_dir / f"{m}__{w}" / f"{name}.layout.yaml"), scene)
    # As the paper's: two panels, (a) DRL and (b) A*, from one camera.
    both, _ = build_model(scene, [lay["drl", main], lay["astar", main]], ["DRL", "A*"])
    panels_of = (("(a) DRL", "drl"), ("(b) A*", "astar"))
    models = {m: build_model(scene, [lay[m, main]], [_label(m)], by_system=False) for _, m in panels_of}
    room_for = [item for _, legend in models.values() for item in legend]  # both panels keep the same view
    pose = choose_pose(both, scene.room, "iso", view_size(size, room_for, title=True))
    panels = []
    for tag, m in panels_of:
        model, legend = models[m]  # a colour per method
        c = lay[m, main].routes[0].metrics
        panels.append(render_image(model, legend, scene.room, size, "iso",
                                   f"{tag}: {c.length_cells} cells, {c.elbows} elbows, cost {c.cost:g}", pose,
                                   room_for=room_for))
    from PIL import Image

    fig = Image.new("RGB", (2 * size[0], size[1]), "white")
    for k, img in enumerate(panels):
        fig.paste(img, (k * size[0], 0))
    save_png(fig, out_dir / "figure3.png")
    for (m, w), layout in lay.items():
        model, legend = build_model(scene, [layout], [f"{_label(m)} ({w})"], by_system=False)
        render_png(model, legend, scene.room, out_dir / f"{name}_{m}_{w}.png", size, "iso", f"{name}: {m}, {w}")
    from .viewer import write_view

    order = sorted(methods, key=lambda m: (m != "drl", m != "astar"))  # as the figure: DRL, then A*
    trio = [lay[m, main] for m in order]
    labels = [_label(m) for m in order]
    model, _ = build_model(scene, trio, labels)
    write_view(out_dir / "figure3.html", model, scene, trio, labels,
               [str(layout_dir / f"{m}__{main}" / f"{name}.layout.yaml") for m in order],
               title=f"Figure 3's room, {name}: {', '.join(labels)} ({main})")
    return name
