"""Routing many scene files: one layout each, written atomically, in this process or in `--jobs` worker
processes (workers.worker_pool)."""

from __future__ import annotations

import os
from concurrent.futures import as_completed
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Optional, Sequence

from .errors import PipetoolError, UsageError
from .objective import Weights
from .solvers import Solver


@dataclass(frozen=True)
class SceneResult:
    """One scene's outcome: its layout's routes, or the error that stopped it (then nothing was written)."""

    scene: str
    out: Optional[str] = None
    text: Optional[str] = None
    """The layout as YAML, when it went to standard output instead of a file."""
    name: Optional[str] = None
    iterations: Optional[int] = None
    routes: tuple = ()
    """(pipe id, status, reason, metrics as a dict or None, note) per route, in routing order."""
    error: Optional[str] = None
    code: int = 0
    node: Optional[str] = None
    """The Ray node it was routed on (--backend ray)."""
    kept: Optional[tuple[tuple[str, ...], tuple[tuple[str, str], ...], tuple[str, ...]]] = None
    """With --keep: (the pipes whose routes were kept, ((pipe, why it was routed again), ...), the layout's
    pipes the scene has no more)."""


def layout_name(scene: Path) -> str:
    """x.yaml (or x.yml) -> x.layout.yaml."""
    name = scene.name
    stem = name[:-5] if name.endswith(".yaml") else name[:-4] if name.endswith(".yml") else name
    return f"{stem}.layout.yaml"


def layout_targets(scenes: Sequence[Path], out: Optional[Path]) -> list[Optional[str]]:
    """Where each scene's layout goes: standard output (None) for one scene without --out, the file --out for
    one scene, else OUT/x.layout.yaml."""
    if out is None:
        if len(scenes) > 1:
            raise UsageError("--out: give a folder when routing more than one scene")
        return [None]
    if len(scenes) == 1 and not out.is_dir() and out.suffix in (".yaml", ".yml"):
        return [str(out)]
    if out.exists() and not out.is_dir():
        if len(scenes) == 1:
            raise UsageError(f"--out: {out} is not a folder, and a layout file's name ends in .yaml or .yml")
        raise UsageError(f"--out: {out} is not a folder; give a folder when routing more than one scene")
    if len(scenes) > 1 and not out.exists() and out.suffix in (".yaml", ".yml"):
        raise UsageError(f"--out: {out} names a .yaml file, and {len(scenes)} scenes write a layout each: give a "
                         f"folder")
    targets = [str(out / layout_name(s)) for s in scenes]
    inside = os.path.realpath(out)
    for t in targets:  # a link planted in the output folder must not carry a layout out of it
        if os.path.islink(t) and os.path.commonpath([inside, os.path.realpath(t)]) != inside:
            from .errors import OutputError

            raise OutputError(f"{t}: is a link to {os.path.realpath(t)}, outside {out}; pipetool writes layouts "
                              f"only inside the output folder (remove the link)")
    clash = sorted({t for t in targets if targets.count(t) > 1})
    if clash:
        raise UsageError(f"--out: several scenes would write {clash[0]}; give scenes distinct file names")
    return targets  # type: ignore[return-value]


def scene_ref(scene_path: str, out: Optional[str]) -> str:
    """The scene as a layout written to `out` names it: a relative path relative to the layout's folder, so that
    the two can be moved together and the layout read from anywhere; an absolute path as it is; as given
    (relative to the working directory) when the layout goes to standard output."""
    if out is None or os.path.isabs(scene_path):
        return scene_path
    return os.path.relpath(os.path.abspath(scene_path), os.path.dirname(os.path.abspath(out)))


def route_file(scene_path: str, solver: Solver, weights: Weights, out: Optional[str],
               raise_errors: bool = False, data: Optional[bytes] = None, write: bool = True,
               progress: Optional[Callable] = None, keep: Optional[str] = None,
               reroute: Sequence[str] = (), ref: Optional[str] = None) -> SceneResult:
    """Route one scene file and write its layout atomically to `out` (None: return it as text). A bad file is
    a SceneResult with its error, unless raise_errors. Runs in worker processes too: a Ray worker gets the
    scene's bytes (`data`, read by the driver) and returns the layout as text (`write` False) for the driver
    to write. progress: router.Progress, for this scene's pipes. keep: a layout whose routes that still hold
    are kept (pipetool.keep), but those of the pipes named in `reroute`. ref: the layout's name for the scene
    (scene_ref, which the driver works out for a Ray task: the worker's folders are not the driver's)."""
    from .fileio import dump_yaml, read_bytes
    from .layout import layout_to_dict, save_layout
    from .router import route_scene
    from .scene import scene_from_bytes

    try:
        scene = scene_from_bytes(read_bytes(scene_path) if data is None else data, scene_path)
        kept = None
        if keep is not None:
            from .keep import select
            from .layout import load_layout

            unknown = [i for i in reroute if i not in {p.id for p in scene.pipes}]
            if unknown:
                raise UsageError(f"--reroute: {scene_path} has no pipe {unknown[0]!r}")
            from .router import check_memory

            check_memory(scene, scene_path)  # before the kept routes are checked on the scene's grids
            kept = select(scene, load_layout(keep), keep, reroute, solver.name, weights)
        layout = route_scene(scene, solver, weights, scene_path,
                             progress=progress(scene) if progress is not None else None, keep=kept)
        layout = replace(layout, scene=ref if ref is not None else scene_ref(scene_path, out))
        text = None
        if out is None or not write:
            text = dump_yaml(layout_to_dict(layout))
        else:
            save_layout(layout, out)
    except PipetoolError as e:
        if raise_errors:
            raise
        return SceneResult(scene_path, error=str(e), code=e.exit_code)
    return SceneResult(scene_path, out, text, scene.name, layout.iterations, route_rows(layout),
                       kept=(tuple(kept.routes), tuple(kept.why.items()), kept.dropped) if kept else None)


def route_rows(layout) -> tuple:
    """SceneResult.routes of a layout."""
    return tuple((r.pipe, r.status, r.reason, r.metrics.as_dict() if r.metrics else None, r.note)
                 for r in layout.routes)


def up_to_date(scene_path: str, out: Optional[str], method: str, weights: Weights) -> Optional[SceneResult]:
    """For --resume: the SceneResult of the layout already at `out` when it was routed on these very scene
    bytes (its scene_sha256), with this method and these weights, by this pipetool version; None when it must be
    routed (missing, unreadable, or routed otherwise). The solver's other options (a model, the beam, the
    fallback, the tree method) are not in the layout, so not compared. A scene that cannot be read is routed, so
    that its error is reported."""
    import hashlib

    from . import __version__
    from .fileio import parse_yaml, read_bytes
    from .layout import load_layout

    if out is None or not Path(out).is_file():
        return None
    try:
        data = read_bytes(scene_path)
        layout = load_layout(out)
        if (layout.scene_sha256 != hashlib.sha256(data).hexdigest() or layout.method != method
                or layout.weights.as_dict() != weights.as_dict() or layout.pipetool_version != __version__):
            return None
        doc = parse_yaml(data, scene_path)
    except PipetoolError:
        return None
    name = str(doc.get("name", Path(scene_path).stem)) if isinstance(doc, dict) else Path(scene_path).stem
    return SceneResult(scene_path, out, None, name, layout.iterations, route_rows(layout))


def route_files(scenes: Sequence[str], solver: Solver, weights: Weights, targets: Sequence[Optional[str]],
                jobs: int = 1, advance: Optional[Callable[[SceneResult], None]] = None,
                raise_errors: bool = False, progress: Optional[Callable] = None, keep: Optional[str] = None,
                reroute: Sequence[str] = ()) -> list[SceneResult]:
    """Route each scene to its target, with `jobs` worker processes for more than one; results in the scenes'
    order. `advance(result)` is called as each scene finishes, in the order they finish. progress(scene) -> a
    router.Progress for that scene's pipes, or None; in this process only (jobs 1)."""
    jobs = max(1, min(jobs, len(scenes)))
    results: list[SceneResult] = []
    if jobs == 1:
        for s, t in zip(scenes, targets):
            results.append(route_file(str(s), solver, weights, t, raise_errors, progress=progress, keep=keep,
                                      reroute=reroute))
            if advance:
                advance(results[-1])
        return results
    from concurrent.futures.process import BrokenProcessPool

    from .workers import worker_pool

    try:
        with worker_pool(jobs) as pool:
            futures = [pool.submit(route_file, str(s), solver, weights, t, raise_errors)
                       for s, t in zip(scenes, targets)]
            for f in as_completed(futures):
                results.append(f.result())
                if advance:
                    advance(results[-1])
    except BrokenProcessPool:
        raise PipetoolError(f"a --jobs worker died (killed, or out of memory: try fewer --jobs) after "
                            f"{len(results)} of {len(scenes)} scene(s); the layouts written are whole") from None
    order = {str(s): i for i, s in enumerate(scenes)}
    return sorted(results, key=lambda r: order[r.scene])
