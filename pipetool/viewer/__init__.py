"""The interactive view, `pipetool render ... --out view.html`: one self-contained HTML file that opens from
file:// with no request to any host. It inlines three.js (three.bundle.min.js, MIT, its licence beside it), the
same Y-up GLB that `--out x.glb` writes (base64), and a JSON document of what each glTF node is and each pipe's
metrics; viewer.js draws them with orbit, pan and zoom, preset views, a legend of toggles, and pipe details on
hover and click. A Content-Security-Policy of default-src 'none' forbids the page any request."""

from __future__ import annotations

import base64
import html
import json
import math
from pathlib import Path
from typing import Optional, Sequence

from .. import __version__
from ..fileio import printable, write_atomic
from ..layout import Layout
from ..render import (SYSTEM_COLOURS, VIEW_DIRECTIONS, YFOV, RenderError, glb_bytes,
                      iso_direction)
from ..scene import Scene
from ..scoring import RouteScore, score_routes

HERE = Path(__file__).parent
#: The default cap on a view's size, in MB (10**6 bytes).
CAP_MB = 10.0
_CSP = ("default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:; "
        "connect-src 'none'")


def _json_script(doc) -> str:
    """JSON that can sit inside <script>...</script> whatever the names in it say: every '<' written as the
    same JSON string's \\u003c, so that no '</script' or '<!--' can end or change the element."""
    return json.dumps(doc, separators=(",", ":"), allow_nan=False).replace("<", "\\u003c")


def _code(name: str) -> str:
    text = (HERE / name).read_text(encoding="utf-8")
    if "</script" in text.lower():  # it would end the inline <script> early
        raise AssertionError(f"pipetool/viewer/{name} contains </script")
    return text


def view_meta(model, scene: Scene, layouts: Sequence[Layout], labels: Sequence[str], files: Sequence[str],
              scores: Sequence[Sequence[RouteScore]], title: Optional[str], first_view: str = "iso") -> dict:
    """What the page needs besides the geometry: each glTF node's role (by name, from build_model), each pipe's
    metrics as `pipetool score` computes them, the legend's entries and the preset views' directions."""
    nodes = model.metadata["nodes"]
    pipe_of = {p.id: p for p in scene.pipes}
    node_of = {(info["layout"], info["pipe"]): name for name, info in nodes.items() if info["group"] == "pipe"}
    pipes = []
    for k, (lay, sc) in enumerate(zip(layouts, scores)):
        score_of = {s.pipe: s for s in sc}
        for r in lay.routes:
            p = pipe_of.get(r.pipe)
            m = score_of[r.pipe].metrics if r.pipe in score_of else None
            row = {"layout": k, "id": r.pipe, "system": p.system if p else "other",
                   "diameter": p.diameter if p else None, "status": r.status, "reason": r.reason,
                   "node": node_of.get((k, r.pipe))}
            if m is not None:
                row.update(length_m=m.length_m, elbows=m.elbows, install_m=m.install_m, cost=m.cost,
                           tees=m.tees)
            for key in ("router", "note"):
                if getattr(r, key):
                    row[key] = getattr(r, key)
            pipes.append(row)
    systems = sorted({row["system"] for row in pipes if row["node"]}, key=list(SYSTEM_COLOURS).index)
    kinds: dict[str, dict] = {}  # per obstacle kind: how many, and the colour they are drawn in
    for info in nodes.values():
        if info["group"] == "obstacle":
            kinds.setdefault(info["kind"], {"name": info["kind"], "count": 0, "rgba": info["rgba"]})["count"] += 1
    return {
        "format": "pipetool/view-1", "pipetool": __version__, "scene": scene.name,
        "title": title or (f"{scene.name}: {', '.join(labels)}" if labels else scene.name),
        "room": list(scene.room), "yfov_deg": round(math.degrees(YFOV), 6),
        "views": {"iso": list(iso_direction(model, scene.room)), **{k: list(v) for k, v in VIEW_DIRECTIONS.items()}},
        "first_view": first_view, "by_system": model.metadata["by_system"],
        "layouts": [{"label": label, "file": f, "method": lay.method,
                     "weights": lay.weights.preset or "custom",
                     "legend": label if (lay.weights.preset or "custom") in label
                     else f"{label} ({lay.weights.preset or 'custom'})",
                     "rgba": rgba}
                    for lay, label, f, rgba in zip(layouts, labels, files, model.metadata["layout_rgba"])],
        "systems": [{"name": s, "rgba": list(SYSTEM_COLOURS[s])} for s in systems],
        "kinds": [kinds[k] for k in sorted(kinds)],
        "nodes": nodes,
        "pipes": pipes,
    }


def view_html(model, meta: dict) -> bytes:
    """The page: three.js, viewer.js and its style inlined, the GLB as base64, `meta` as JSON."""
    three, js, css = _code("three.bundle.min.js"), _code("viewer.js"), _code("viewer.css")
    licence = (HERE / "THREE-LICENSE").read_text(encoding="utf-8").replace("--", "- -")
    glb = base64.b64encode(glb_bytes(model)).decode("ascii")
    title = printable(meta["title"])  # control characters (a NUL in a scene's name) as escapes, as in the terminal
    page = (
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        f"<meta http-equiv=\"Content-Security-Policy\" content=\"{_CSP}\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        f"<meta name=\"generator\" content=\"pipetool {html.escape(__version__)}\">\n"
        f"<title>{html.escape(title)}</title>\n<style>\n{css}</style>\n</head>\n<body>\n"
        "<div id=\"app\"><div id=\"stage\"><canvas id=\"view\"></canvas><div id=\"tip\" hidden></div>"
        "<div id=\"status\">loading…</div></div><aside id=\"panel\"></aside></div>\n"
        f"<script type=\"application/json\" id=\"pipetool-meta\">{_json_script(meta)}</script>\n"
        f"<script type=\"application/octet-stream\" id=\"pipetool-glb\">{glb}</script>\n"
        f"<!-- The script below is three.js 0.187.0 with OrbitControls and GLTFLoader:\n{licence}-->\n"
        f"<script>{three}</script>\n<script>\n{js}</script>\n</body>\n</html>\n")
    return page.encode("utf-8")


def write_view(out: Path, model, scene: Scene, layouts: Sequence[Layout], labels: Sequence[str],
               files: Sequence[str], scores: Optional[Sequence[Sequence[RouteScore]]] = None,
               title: Optional[str] = None, first_view: str = "iso", simplified: bool = False,
               cap_mb: float = CAP_MB) -> int:
    """Write the page for `model` (build_model of `scene` and `layouts`) atomically; `scores`, each layout's
    score_routes where already computed. Above `cap_mb` nothing is written: a RenderError says so and what to
    try. Returns the page's size in bytes."""
    if scores is None:
        scores = [score_routes(scene, lay, f) for lay, f in zip(layouts, files)]
    meta = view_meta(model, scene, layouts, labels, [Path(f).name for f in files], scores, title, first_view)
    page = view_html(model, meta)
    if len(page) > cap_mb * 1e6:
        hint = "raise --max-mb, or show fewer layouts" if simplified else "try --simplify, or raise --max-mb"
        raise RenderError(f"{out}: the view would be {len(page) / 1e6:.1f} MB, over its {cap_mb:g} MB cap "
                          f"(--max-mb), so nothing was written; {hint}")
    write_atomic(out, page)
    return len(page)
