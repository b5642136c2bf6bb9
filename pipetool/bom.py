"""A bill of materials: what to order for a layout, per system and nominal diameter.

Everything is recomputed from the layout as `export` writes it (pipetool.ifc.pieces): the straight pipe (the
segments' lengths, cut to meet the elbows), segments, swept elbows by angle, tight corners, tees, and the
hangers the layout records (pipetool.hangers) with their rods' total length. The IFC file `export` writes
carries the same figures as quantities (a test compares them).
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections import Counter
from dataclasses import dataclass, field

from .ifc.pieces import BEND_RADIUS, pipe_pieces, route_paths, tee_count


@dataclass
class Line:
    """One row: a layout's pipes of one system and nominal diameter (or a total, system or layout "all")."""

    layout: str
    system: str
    dn_mm: int | None
    pipes: int = 0
    pipe_m: float = 0.0
    segments: int = 0
    elbows: Counter = field(default_factory=Counter)
    """Swept elbows by angle, whole degrees."""
    tight: int = 0
    tees: int = 0
    hangers: int = 0
    unhung: int = 0
    rod_m: float = 0.0

    def add(self, other: "Line") -> None:
        self.pipes += other.pipes
        self.pipe_m += other.pipe_m
        self.segments += other.segments
        self.elbows.update(other.elbows)
        self.tight += other.tight
        self.tees += other.tees
        self.hangers += other.hangers
        self.unhung += other.unhung
        self.rod_m += other.rod_m

    def as_dict(self) -> dict:
        return {"layout": self.layout, "system": self.system, "dn_mm": self.dn_mm, "pipes": self.pipes,
                "pipe_m": round(self.pipe_m, 3), "segments": self.segments,
                "elbows": {f"{a}": n for a, n in sorted(self.elbows.items())},
                "elbows_total": sum(self.elbows.values()),
                "tight_corners": self.tight, "tees": self.tees, "hangers": self.hangers,
                "hangers_without_support": self.unhung, "rod_m": round(self.rod_m, 3)}


def dn_mm(diameter: float) -> int:
    """A pipe's nominal diameter as the BOM lists it: its diameter in whole millimetres."""
    return int(round(diameter * 1000))


def layout_lines(layout_path: str, layout, scene, bend_radius: float = BEND_RADIUS) -> list[Line]:
    """The rows of one layout, by system and nominal diameter, in that order; failed pipes are left out."""
    pipes = {p.id: p for p in scene.pipes}
    rows: dict[tuple[str, int], Line] = {}
    for r in layout.routes:
        if not r.routed or r.pipe not in pipes:
            continue
        pipe = pipes[r.pipe]
        key = (pipe.system, dn_mm(pipe.diameter))
        line = rows.setdefault(key, Line(layout_path, *key))
        line.pipes += 1
        for _, _, pts in route_paths(scene, r, pipe):
            for p in pipe_pieces(pts, pipe.diameter, bend_radius):
                if p.kind == "segment":
                    line.segments += 1
                    line.pipe_m += p.length
                elif p.radius > 0:
                    line.elbows[int(round(math.degrees(p.angle)))] += 1
                else:
                    line.tight += 1
        line.tees += tee_count(r)
        for h in r.hangers:  # `hangers`: those with a rod, as export writes them; the others apart
            line.hangers += h.hung
            line.unhung += not h.hung
            line.rod_m += h.rod or 0.0
    return [rows[k] for k in sorted(rows)]


def totals(lines: list[Line], layout: str = "all") -> Line:
    out = Line(layout, "all", None)
    for line in lines:
        out.add(line)
    return out


def bom(items: list[tuple[str, object, object]], bend_radius: float = BEND_RADIUS) -> dict:
    """{"layouts": [{"layout", "lines", "total"}], "total"} for (path, layout, scene) items."""
    per = []
    for path, lay, scene in items:
        lines = layout_lines(path, lay, scene, bend_radius)
        per.append({"layout": path, "lines": lines, "total": totals(lines, path)})
    return {"layouts": per, "total": totals([p["total"] for p in per])}


def bom_json(doc: dict) -> str:
    return json.dumps({"layouts": [{"layout": p["layout"], "lines": [x.as_dict() for x in p["lines"]],
                                    "total": p["total"].as_dict()} for p in doc["layouts"]],
                       "total": doc["total"].as_dict()}, indent=2)


CSV_FIELDS = ("layout", "system", "dn_mm", "pipes", "pipe_m", "segments", "elbows", "elbows_total",
              "tight_corners", "tees", "hangers", "hangers_without_support", "rod_m")


def _elbow_text(elbows: dict) -> str:
    return "; ".join(f"{n} x {a} deg" for a, n in elbows.items())


def bom_csv(doc: dict) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=CSV_FIELDS, lineterminator="\n")
    w.writeheader()
    rows = [x for p in doc["layouts"] for x in (*p["lines"], p["total"])] + [doc["total"]]
    for x in rows:
        d = x.as_dict()
        d["elbows"] = _elbow_text(d["elbows"])
        d["dn_mm"] = "" if d["dn_mm"] is None else d["dn_mm"]
        w.writerow(d)
    return buf.getvalue()


def bom_tables(doc: dict) -> list:
    from rich.table import Table

    out = []
    for p in doc["layouts"] + [{"layout": "all layouts", "lines": [], "total": doc["total"]}]:
        if p["layout"] == "all layouts" and len(doc["layouts"]) < 2:
            break
        t = Table(title=f"Bill of materials: {p['layout']}")
        for name in ("system", "DN (mm)", "pipes", "pipe (m)", "segments", "elbows", "tight corners", "tees",
                     "hangers", "rods (m)"):
            t.add_column(name, justify="left" if name in ("system", "elbows") else "right")
        for x in (*p["lines"], p["total"]):
            d = x.as_dict()
            hangers = f"{d['hangers']}" + (f" (+{d['hangers_without_support']} without a support)"
                                           if d["hangers_without_support"] else "")
            t.add_row(d["system"], "" if d["dn_mm"] is None else str(d["dn_mm"]), str(d["pipes"]),
                      f"{d['pipe_m']:.2f}", str(d["segments"]), _elbow_text(d["elbows"]) or "-",
                      str(d["tight_corners"]),
                      str(d["tees"]), hangers, f"{d['rod_m']:.2f}")
        out.append(t)
    return out


def summary_line(total: Line) -> str:
    """One line for `export`: the grand total."""
    d = total.as_dict()
    return (f"bill of materials: {d['pipe_m']:.2f} m of straight pipe in {d['segments']} segments, "
            f"{d['elbows_total']} elbows ({_elbow_text(d['elbows']) or 'none'}), {d['tight_corners']} tight corners, "
            f"{d['tees']} tees, {d['hangers']} hangers on {d['rod_m']:.2f} m of rod"
            + (f" (and {d['hangers_without_support']} without a support, not in the IFC)"
               if d["hangers_without_support"] else ""))
