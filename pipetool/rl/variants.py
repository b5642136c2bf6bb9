"""Training several models: `make ablations` and `make compare-training`, one after another on this machine, or
with BACKEND=ray as parallel Ray tasks (a task per model, started as soon as the model it resumes from is done).

A Ray task trains in a temporary folder on its node and returns the files (the model, its .yaml copy, its
evaluation log and its checkpoint); the driver writes them atomically into the output folder, so the nodes need
no shared file system, and a task whose node dies is run again from the start.

    benchmarks/ablations.py [--backend ray] [--address A]      (make ablations [BACKEND=ray] [ADDRESS=A])
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional

from .config import TrainConfig


@dataclass(frozen=True)
class Variant:
    cfg: TrainConfig
    resume_from: Optional[str] = None
    """Another variant of the same run: this one continues from its checkpoint (NAME.ckpt.zip)."""


ABLATIONS = {
    "no-angle": Variant(TrainConfig(drop=("angle",))),
    "elbow-20": Variant(TrainConfig(elbow_reward=-20)),
}
"""Figure 2's ablations: what `pipetool train --drop angle` and `pipetool train --elbow-reward -20` train."""


def _files(folder: Path, name: str) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())
            if p.is_file() and p.name.startswith(name + ".") and not p.name.endswith(".run.log.csv")}


def _train_task(name: str, variant: Variant, resume: dict[str, bytes],
                task_log: Optional[Callable[[str], None]]) -> dict[str, bytes]:
    """Train one variant in a temporary folder and return its files; its progress lines go to task_log (on
    the task's node: the driver shows them when the session forwards the tasks' output)."""
    from .train import ckpt_path, train

    with tempfile.TemporaryDirectory(prefix=f"pipetool-{name}-") as d:
        folder = Path(d)
        for fname, data in resume.items():
            (folder / fname).write_bytes(data)
        start = ckpt_path(folder / f"{variant.resume_from}.zip") if variant.resume_from else None
        train(variant.cfg, folder / f"{name}.zip", resume=start,
              log=(lambda line: task_log(f"[{name}] {line}")) if task_log else (lambda line: None))
        return _files(folder, name)


def train_variants(variants: dict[str, Variant], folder: Path, backend: str = "local",
                   address: Optional[str] = None, log: Callable[[str], None] = lambda line: None,
                   task_log: Optional[Callable[[str], None]] = None) -> None:
    """Train every variant into folder/NAME.zip (with its .yaml, .log.csv and .ckpt.zip). `log` gets the
    driver's lines (and a local run's progress), `task_log` the Ray tasks' progress, on their nodes."""
    from ..fileio import write_atomic
    from .train import ckpt_path, train

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for name, v in variants.items():
        if v.resume_from is not None and v.resume_from not in variants:
            raise ValueError(f"{name}: resumes from {v.resume_from}, which is not a variant of this run")
    if backend == "local":
        for name, v in variants.items():
            start = ckpt_path(folder / f"{v.resume_from}.zip") if v.resume_from else None
            train(v.cfg, folder / f"{name}.zip", resume=start, log=lambda line, n=name: log(f"[{n}] {line}"))
        return
    from ..cluster import RETRIES, session

    with session(address, logs=task_log is not None) as ray:
        task = ray.remote(num_cpus=1, max_retries=RETRIES)(_train_task)
        running: dict = {}
        waiting = dict(variants)
        finished: dict[str, dict[str, bytes]] = {}

        def start_ready() -> None:
            for name, v in list(waiting.items()):
                if v.resume_from is None or v.resume_from in finished:
                    ckpt = ckpt_path(Path(f"{v.resume_from}.zip")).name if v.resume_from else None
                    resume = {ckpt: finished[v.resume_from][ckpt]} if ckpt else {}
                    running[task.options(name=f"pipetool-train-{name}").remote(name, v, resume, task_log)] = name
                    del waiting[name]
                    log(f"[{name}] started as a Ray task")

        start_ready()
        while running:
            ready, _ = ray.wait(list(running), num_returns=1)
            name = running.pop(ready[0])
            files = ray.get(ready[0])
            for fname, data in files.items():
                write_atomic(folder / fname, data)
            finished[name] = files
            log(f"[{name}] done: wrote {', '.join(sorted(files))} to {folder}/")
            start_ready()
