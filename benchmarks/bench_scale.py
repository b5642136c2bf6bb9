"""`make bench` (part): the shared scale scenes (../shared/data/scale: one room of three cross walls with offset
openings, 1 M and 8 M cells, 1 or 10 one-cell pipes), routed as a user would: `pipetool route SCENE --method
astar --weights length=1,elbow=5,install=0` in a fresh process each, three times. Reports the median process
time, the median of the routes' search times (the layout's time_s), the total cost (`pipetool score --json`),
clash-freedom and the peak resident memory, against the building-scale issue's targets.

Also Ctrl-C: `pipetool route box8M_1.yaml --method dijkstra` with an installation term (one search of about
16 s on this machine, which starts 5-7 s into the process), sent SIGINT 9 s after it starts, as a terminal sends it; the time from the signal to the
process's exit, median of --interrupt-runs (target <= 1 s).

With --baseline DIR (a checkout of an earlier pipetool), the same scenes with that code too (PYTHONPATH=DIR), in
the same run, and the ratio of process times.

  python benchmarks/bench_scale.py [--runs 3] [--baseline DIR [--baseline-runs 1]] [--scenes ...]

Writes benchmarks/results/bench_scale.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCALE = ROOT.parent / "shared" / "data" / "scale"
WEIGHTS = "length=1,elbow=5,install=0"
# The targets: (search s per route, process s, cost at most); None where it sets none.
TARGETS = {"box1M_1": (None, None, 287), "box1M_10": (None, None, None), "box8M_1": (0.3, None, 547),
           "box8M_10": (None, 5.0, 6230)}
# The peer's corridor mode on the same scenes, from the issue (cost, seconds), for the table.
PEER = {"box1M_1": (344, 0.46), "box1M_10": (3848, 3.6), "box8M_1": (687, 2.5), "box8M_10": (7421, 4.3)}


def _route(scene: Path, out: Path, env: dict, cwd: Path) -> tuple[float, float]:
    """(process seconds, peak resident MiB) of one `pipetool route`."""
    code = ("import resource, subprocess, sys, time; t = time.perf_counter(); "
            "r = subprocess.run(sys.argv[1:]); "
            "print(time.perf_counter() - t, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024); "
            "sys.exit(r.returncode)")
    cmd = [sys.executable, "-c", code, sys.executable, "-m", "pipetool", "route", str(scene), "--method", "astar",
           "--weights", WEIGHTS, "--out", str(out)]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True, cwd=cwd)
    if r.returncode not in (0, 3):
        raise SystemExit(f"route {scene.name} failed: {r.stderr.strip().splitlines()[-1:]}")
    wall, rss = r.stdout.split()
    return float(wall), float(rss)


def _score(layout: Path, env: dict, cwd: Path) -> dict:
    r = subprocess.run([sys.executable, "-m", "pipetool", "score", str(layout), "--json"], env=env,
                       capture_output=True, text=True, cwd=cwd)
    doc = json.loads(r.stdout)
    routes = doc["routes"]
    return {"routed": sum(x["status"] == "routed" for x in routes), "pipes": len(routes),
            "cost": sum(x["cost"] for x in routes if x["cost"] is not None),
            "search_s": [x["time_s"] for x in routes if x["time_s"] is not None],
            "clash_free": all(not x["problems"] for x in routes)}


def measure(scene: Path, runs: int, code: Path | None, tmp: Path) -> dict:
    env = dict(os.environ)
    cwd = ROOT
    if code is not None:  # `python -m` puts its working directory first on the path
        env["PYTHONPATH"] = str(code)
        cwd = code
    walls, rsss, searches, got = [], [], [], None
    for i in range(runs):
        out = tmp / f"{scene.stem}_{i}.layout.yaml"
        wall, rss = _route(scene, out, env, cwd)
        got = _score(out, env, cwd)
        walls.append(wall)
        rsss.append(rss)
        searches.append(statistics.median(got["search_s"]))
        print(f"  {scene.stem} ({'baseline' if code else 'today'}) run {i + 1}/{runs}: {wall:.2f} s, "
              f"cost {got['cost']:g}", file=sys.stderr, flush=True)
    return {"process_s": statistics.median(walls), "search_median_s": statistics.median(searches),
            "peak_rss_mib": max(rsss), "cost": got["cost"], "routed": got["routed"], "pipes": got["pipes"],
            "clash_free": got["clash_free"], "runs": runs}


def measure_interrupt(runs: int, code: Path | None, tmp: Path) -> dict:
    """Seconds from SIGINT to exit of a route interrupted inside a long search (see the module's docstring)."""
    env, cwd = dict(os.environ), ROOT
    if code is not None:
        env["PYTHONPATH"], cwd = str(code), code
    waits = []
    for i in range(runs):
        out = tmp / f"interrupted_{i}.layout.yaml"
        cmd = [sys.executable, "-m", "pipetool", "route", str(SCALE / "box8M_1.yaml"), "--method", "dijkstra",
               "--weights", "length=1,elbow=5,install=1", "--out", str(out)]
        p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                             start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        time.sleep(9.0)
        if p.poll() is not None:
            raise SystemExit("interrupt: the route ended before the signal; nothing measured")
        t = time.perf_counter()
        os.killpg(p.pid, signal.SIGINT)
        status = p.wait()
        waits.append(time.perf_counter() - t)
        if status != 130 or out.exists():
            raise SystemExit(f"interrupt: exit {status}, layout written: {out.exists()}; {p.stderr.read().strip()}")
        print(f"  Ctrl-C ({'baseline' if code else 'today'}) run {i + 1}/{runs}: exited {waits[-1]:.3f} s after the signal", file=sys.stderr, flush=True)
    return {"median_s": statistics.median(waits), "runs": runs, "target_s": 1.0}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--baseline", type=Path, default=None, help="an earlier pipetool checkout to run as well")
    ap.add_argument("--baseline-runs", type=int, default=1, help="runs of the baseline per scene (it is slow)")
    ap.add_argument("--scenes", default="box1M_1,box1M_10,box8M_1,box8M_10")
    ap.add_argument("--interrupt-runs", type=int, default=3, help="Ctrl-C measurements (0: none)")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "bench_scale.json"))
    args = ap.parse_args()
    names = args.scenes.split(",")
    missing = [n for n in names if not (SCALE / f"{n}.yaml").exists()]
    if missing:
        raise SystemExit(f"error: {SCALE}/{missing[0]}.yaml not found (../shared/data/scale beside the checkout)")
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            scene = SCALE / f"{name}.yaml"
            row = {"today": measure(scene, args.runs, None, Path(tmp))}
            if args.baseline is not None:
                row["baseline"] = measure(scene, args.baseline_runs, args.baseline, Path(tmp))
            rows[name] = row
        interrupt = measure_interrupt(args.interrupt_runs, None, Path(tmp)) if args.interrupt_runs else None
        if interrupt is not None and args.baseline is not None:
            interrupt["baseline"] = measure_interrupt(1, args.baseline, Path(tmp))
    result = {"machine": {"python": platform.python_version(), "cores": os.cpu_count()},
              "date": time.strftime("%Y-%m-%d"), "weights": WEIGHTS, "baseline": str(args.baseline or ""),
              "scenes": rows, "interrupt": interrupt}
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")

    print(f"scale scenes, astar, {WEIGHTS}; medians of {args.runs} fresh processes")
    head = f"  {'scene':<9} {'search s':>9} {'process s':>10} {'cost':>7} {'peak MiB':>9} {'clash-free':>10}"
    head += f" {'peer cost/s':>12}" + ("   baseline search / process s, cost" if args.baseline else "")
    print(head)
    for name, row in rows.items():
        t = row["today"]
        line = (f"  {name:<9} {t['search_median_s']:>9.3f} {t['process_s']:>10.2f} {t['cost']:>7g} "
                f"{t['peak_rss_mib']:>9.0f} {str(t['clash_free']):>10} "
                f"{PEER[name][0]:>6}/{PEER[name][1]:<5}")
        if "baseline" in row:
            b = row["baseline"]
            line += (f"   {b['search_median_s']:.3f} / {b['process_s']:.2f}, {b['cost']:g} "
                     f"(x{b['process_s'] / t['process_s']:.1f} faster)")
        print(line)
    print("targets:")
    for name, (search, process, cost) in TARGETS.items():
        if name not in rows:
            continue
        t = rows[name]["today"]
        parts = []
        if search is not None:
            parts.append(f"search <= {search} s: {t['search_median_s']:.3f} s "
                         f"({'met' if t['search_median_s'] <= search else 'NOT met'})")
        if process is not None:
            parts.append(f"process <= {process} s: {t['process_s']:.2f} s "
                         f"({'met' if t['process_s'] <= process else 'NOT met'})")
        if cost is not None:
            parts.append(f"cost <= {cost}: {t['cost']:g} ({'met' if t['cost'] <= cost else 'NOT met'})")
        if parts:
            print(f"  {name}: " + "; ".join(parts))
    if interrupt is not None:
        i = interrupt["median_s"]
        print(f"  Ctrl-C inside a search: exit {i:.3f} s after the signal, median of {interrupt['runs']} "
              f"(target <= {interrupt['target_s']} s: {'met' if i <= interrupt['target_s'] else 'NOT met'})"
              + (f"; baseline {interrupt['baseline']['median_s']:.3f} s" if "baseline" in interrupt else ""))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
