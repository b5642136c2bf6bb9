"""The layout file (`pipetool/layout-1`): one route per pipe, with its cells, bend points and metrics."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal, Optional

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from . import __version__
from .errors import InputError, PipetoolError
from .fileio import dump_yaml, excerpt, flow, parse_yaml, read_bytes, write_atomic
from .methods import METHOD_NAMES
from .objective import Metrics, Weights, check_weights
from .scene import HEADINGS, SUPPORT_KINDS, Scene, load_scene, pydantic_problems

LAYOUT_FORMAT = "pipetool/layout-1"


@dataclass(frozen=True)
class Route:
    """cells: (n, 3) int ijk from start to end (empty when failed); points: bend points in metres."""

    pipe: str
    status: str
    cells: np.ndarray = field(default_factory=lambda: np.empty((0, 3), dtype=np.int64), compare=False)
    points: tuple = ()
    metrics: Optional[Metrics] = None
    reason: Optional[str] = None
    note: Optional[str] = None
    """What the grid could not express, such as a drainage fall under one cell."""
    lone_cost: Optional[float] = None
    """The exact methods, with several pipes: the cost of this pipe's optimal route with no other pipe, a
    lower bound of its cost; cost - lone_cost is what the other pipes cost it."""
    branches: tuple["Branch", ...] = ()
    """A branched network's tree (pipetool.network); `cells` is then every cell of it once, and `points`
    empty."""
    lower_bound: Optional[float] = None
    """A network: a proven lower bound on its optimal tree's cost alone (equal to the cost when the tree is
    proven optimal)."""
    router: Optional[str] = None
    """The method that laid this route, written when the layout's method had a fallback (drl --fallback):
    the layout's method, or the fallback where that laid it (the note says why)."""
    hangers: tuple = ()
    """Its hangers (pipetool.hangers.Hanger), in flow order; for a network, branch by branch."""
    pipe_sha256: Optional[str] = None
    """The hash of the pipe as the scene defined it when this route was laid (scene.pipe_sha256): `route --keep`
    keeps the route while the pipe is unchanged."""

    @property
    def routed(self) -> bool:
        return self.status == "routed"

    @property
    def network(self) -> bool:
        return bool(self.branches)


@dataclass(frozen=True)
class Branch:
    """One branch of a network's tree: from the source (the first branch) or a tee to terminal `to`."""

    to: int
    cells: np.ndarray
    points: tuple = ()


@dataclass(frozen=True)
class Layout:
    scene: str
    scene_sha256: str
    method: str
    weights: Weights
    routes: tuple[Route, ...]
    pipetool_version: str = __version__
    iterations: Optional[int] = None
    """Negotiated rip-up-and-reroute iterations, when routing in order left a pipe unrouted."""
    supports: Optional[tuple[str, ...]] = None
    """The scene's supports it was routed with (None in layouts written before supports existed)."""

    @property
    def failed(self) -> list[Route]:
        return [r for r in self.routes if not r.routed]


_CFG = ConfigDict(extra="forbid", allow_inf_nan=False)
_Index = Annotated[int, Field(ge=-(2**31), lt=2**31)]


class _MetricsIn(BaseModel):
    model_config = _CFG
    length_cells: int
    length_m: float
    elbows: int
    install_cells: float
    install_m: float
    cost: float
    time_s: float
    tees: Optional[int] = None


class _BranchIn(BaseModel):
    model_config = _CFG
    to: int
    cells: list[tuple[_Index, _Index, _Index]]
    points: list[tuple[float, float, float]] = []


class _HangerIn(BaseModel):
    model_config = _CFG
    at: tuple[float, float, float]
    axis: Optional[Literal[HEADINGS]] = None  # type: ignore[valid-type]
    rod: Optional[float] = None
    end: Optional[tuple[float, float, float]] = None
    support: Optional[Literal[SUPPORT_KINDS]] = None  # type: ignore[valid-type]
    element: Optional[str] = None
    reason: Optional[str] = None


class _RouteIn(BaseModel):
    model_config = _CFG
    pipe: str
    status: Literal["routed", "failed"]
    reason: Optional[str] = None
    cells: list[tuple[_Index, _Index, _Index]] = []
    points: list[tuple[float, float, float]] = []
    metrics: Optional[_MetricsIn] = None
    note: Optional[str] = None
    lone_cost: Optional[float] = None
    branches: Optional[list[_BranchIn]] = None
    lower_bound: Optional[float] = None
    router: Optional[Literal[METHOD_NAMES]] = None  # type: ignore[valid-type]
    hangers: Optional[list[_HangerIn]] = None
    pipe_sha256: Optional[Annotated[str, Field(pattern="^[0-9a-f]{64}$")]] = None


class _WeightsIn(BaseModel):
    model_config = _CFG
    length: float
    elbow: float
    install: float
    tee: Optional[float] = None


class _LayoutIn(BaseModel):
    model_config = _CFG
    format: str
    scene: str
    scene_sha256: str
    method: Literal[METHOD_NAMES]  # type: ignore[valid-type]
    weights: _WeightsIn
    supports: Optional[list[Literal[SUPPORT_KINDS]]] = None  # type: ignore[valid-type]
    pipetool_version: str
    negotiation_iterations: Optional[int] = None
    routes: list[_RouteIn]


def layout_to_dict(layout: Layout) -> dict:
    routes = []
    for r in layout.routes:
        d: dict[str, Any] = {"pipe": r.pipe, "status": r.status}
        if r.pipe_sha256:
            d["pipe_sha256"] = r.pipe_sha256
        if r.reason:
            d["reason"] = r.reason
        if r.branches:
            d["branches"] = [{"to": b.to, "cells": [flow(c) for c in np.asarray(b.cells).tolist()],
                              "points": [flow(round(float(v), 6) + 0.0 for v in p) for p in b.points]}
                             for b in r.branches]
        else:
            d["cells"] = [flow(c) for c in np.asarray(r.cells).tolist()]
            d["points"] = [flow(round(float(v), 6) + 0.0 for v in p) for p in r.points]
        if r.metrics is not None:
            d["metrics"] = r.metrics.as_dict()
        if r.note:
            d["note"] = r.note
        if r.lone_cost is not None:
            d["lone_cost"] = r.lone_cost
        if r.lower_bound is not None:
            d["lower_bound"] = r.lower_bound
        if r.router is not None:
            d["router"] = r.router
        if r.hangers:
            d["hangers"] = [_hanger_dict(h) for h in r.hangers]
        routes.append(d)
    return {"format": LAYOUT_FORMAT, "scene": layout.scene, "scene_sha256": layout.scene_sha256,
            "method": layout.method, "weights": layout.weights.as_dict(),
            **({"supports": flow(layout.supports)} if layout.supports is not None else {}),
            "pipetool_version": layout.pipetool_version,
            **({"negotiation_iterations": layout.iterations} if layout.iterations is not None else {}),
            "routes": routes}


def _hanger_dict(h) -> dict:
    d: dict[str, Any] = {"at": flow(round(float(v), 6) + 0.0 for v in h.at)}
    if h.reason is not None:
        d["reason"] = h.reason
        return d
    d.update(axis=HEADINGS[h.axis], rod=round(float(h.rod), 6) + 0.0,
             end=flow(round(float(v), 6) + 0.0 for v in h.end), support=h.support, element=h.element)
    return d


def save_layout(layout: Layout, path) -> None:
    write_atomic(path, dump_yaml(layout_to_dict(layout)))


def load_layout(path) -> Layout:
    path = str(path)
    doc = parse_yaml(read_bytes(path), path)
    if not isinstance(doc, dict):
        raise InputError(path, f"expected a mapping with format: {LAYOUT_FORMAT}")
    if doc.get("format") != LAYOUT_FORMAT:
        got = doc.get("format")
        raise InputError(path, f"format: {excerpt(got)} is not supported (expected {LAYOUT_FORMAT!r})"
                         if got is not None else f"format: missing (expected {LAYOUT_FORMAT!r})")
    try:
        m = _LayoutIn.model_validate(doc)
    except ValidationError as e:
        raise InputError(path, pydantic_problems(e, _LayoutIn)) from None
    problems = []
    try:
        check_weights(Weights(**m.weights.model_dump()), "weights")
    except PipetoolError as e:
        problems.append(str(e))
    seen: dict[str, int] = {}
    for n, r in enumerate(m.routes):
        if r.pipe in seen:
            problems.append(f"routes[{n}].pipe: {excerpt(r.pipe)} has a route already at routes[{seen[r.pipe]}]")
        seen.setdefault(r.pipe, n)
        if r.status == "routed" and r.metrics is None:
            problems.append(f"routes[{n}].metrics: missing for a routed pipe")
        if r.status == "failed" and not r.reason:
            problems.append(f"routes[{n}].reason: missing for a failed pipe")
        if r.branches is not None and r.cells:
            problems.append(f"routes[{n}].cells: a network's route gives branches, not cells")
    if problems:
        raise InputError(path, problems)
    routes = tuple(_route_of(r) for r in m.routes)
    return Layout(scene=m.scene, scene_sha256=m.scene_sha256, method=m.method,
                  weights=Weights(**m.weights.model_dump()), routes=routes, pipetool_version=m.pipetool_version,
                  iterations=m.negotiation_iterations, supports=tuple(m.supports) if m.supports is not None else None)


def _route_of(r: _RouteIn) -> Route:
    from .network import TreeCells

    branches = tuple(Branch(b.to, np.array(b.cells, dtype=np.int64).reshape(-1, 3), tuple(b.points))
                     for b in (r.branches or ()))
    cells = (TreeCells([(b.to, b.cells) for b in branches]) if branches
             else np.array(r.cells, dtype=np.int64).reshape(-1, 3))
    from .hangers import Hanger

    hangers = tuple(Hanger(tuple(h.at), HEADINGS.index(h.axis) if h.axis else None, h.rod,
                           tuple(h.end) if h.end else None, h.support, h.element, h.reason)
                    for h in (r.hangers or ()))
    return Route(pipe=r.pipe, status=r.status, reason=r.reason, cells=cells, points=tuple(r.points),
                 metrics=Metrics(**r.metrics.model_dump()) if r.metrics else None, note=r.note,
                 lone_cost=r.lone_cost, branches=branches, lower_bound=r.lower_bound, router=r.router,
                 hangers=hangers, pipe_sha256=r.pipe_sha256)


def _exists(p: Path) -> bool:
    try:
        return p.exists()
    except OSError:  # a name too long for the file system, say: no such file
        return False


def resolve_scene_path(layout: Layout, layout_path: str) -> Path:
    """The layout's `scene`: relative to the layout's folder (as `route --out` writes it since issue 30, so a
    layout is read from anywhere), else to the working directory (a layout written to standard output, or an
    older one). Where both exist, the one the layout was routed on (its scene_sha256)."""
    p = Path(layout.scene)
    if p.is_absolute():
        return p
    found = [q for q in (Path(layout_path).parent / p, p) if _exists(q)]
    if len(found) > 1:
        from .fileio import read_bytes
        import hashlib

        same = [q for q in found if hashlib.sha256(read_bytes(str(q))).hexdigest() == layout.scene_sha256]
        found = same or found
    return found[0] if found else p


def check_scene(layout: Layout, layout_path: str, scene: Scene, scene_path: Optional[str] = None) -> None:
    """Refuse a layout that was not routed on this version of this scene (its scene_sha256, which covers the
    supports too), or with other supports than the scene's."""
    if scene.sha256 != layout.scene_sha256:
        raise InputError(layout_path, f"scene_sha256: {scene_path or scene.name} is another scene than the one this "
                                      f"layout was routed on, or has changed since (file {(scene.sha256 or '')[:12]}, "
                                      f"layout {layout.scene_sha256[:12]}); route it again")
    if layout.supports is None:
        raise InputError(layout_path, "supports: missing: this layout was routed before pipetool measured the "
                                      "installation distance to the scene's supports, so its metrics no longer "
                                      "hold; route it again")
    if tuple(layout.supports) != tuple(scene.supports):
        raise InputError(layout_path, f"supports: routed with {', '.join(layout.supports)}, the scene now has "
                                      f"{', '.join(scene.supports)}; route it again")


def existing_scene_path(layout: Layout, layout_path: str, scene_path: Optional[str] = None) -> Path:
    """`scene_path`, else the scene file the layout names (resolve_scene_path); an InputError if it is not there."""
    spath = Path(scene_path) if scene_path else resolve_scene_path(layout, layout_path)
    if not _exists(spath):
        raise InputError(layout_path, f"scene: {excerpt(layout.scene)} not found (looked beside the layout and in the "
                                      f"working directory); give the scene file with --scene")
    return spath


def layout_scene(layout: Layout, layout_path: str, scene_path: Optional[str] = None) -> Scene:
    """The scene a layout was routed on (`scene_path`, else the one it names), checked with check_scene: the
    one place score, render and export load it."""
    spath = existing_scene_path(layout, layout_path, scene_path)
    scene = load_scene(spath)
    check_scene(layout, layout_path, scene, str(spath))
    return scene


def load_layout_with_scene(path, scene_path: Optional[str] = None) -> tuple[Layout, Scene]:
    """A layout file and the scene it was routed on, checked against each other."""
    layout = load_layout(path)
    return layout, layout_scene(layout, str(path), scene_path)
