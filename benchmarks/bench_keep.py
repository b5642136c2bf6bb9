"""`make bench-keep`: adding three pipes to a routed storey. Level 2 of the shared HHS office model is imported
twice, with the demo's 10 pipes (examples/hhs-office-level2-ports.yaml) and with 3 more
(examples/hhs-office-level2-three-more.yaml); the 10 are routed, then the 13 with `route --keep` on that
layout and, as the baseline, the 13 from scratch. Each route is the `pipetool` command a user runs, timed from
start to exit (start-up included, the same for both), in turn, `--repeat` times; medians reported. Checks that
every kept route's text is byte for byte the 10-pipe layout's and that both 13-pipe layouts score clean.
Writes benchmarks/results/bench_keep.json.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT.parent / "shared" / "data" / "ifc" / "hhs-office-construction.ifc"
PORTS = ROOT / "examples" / "hhs-office-level2-ports.yaml"
MORE = ROOT / "examples" / "hhs-office-level2-three-more.yaml"
PIPETOOL = [sys.executable, "-m", "pipetool"]


def run(*args: str) -> float:
    t = time.perf_counter()
    r = subprocess.run([*PIPETOOL, *args], capture_output=True, text=True, cwd=ROOT)
    took = time.perf_counter() - t
    if r.returncode != 0:
        sys.exit(f"error: pipetool {' '.join(args)} exited {r.returncode}:\n{r.stderr[-2000:]}")
    return took


def total_cost(path: Path) -> float:
    from pipetool.layout import load_layout

    return round(sum(r.metrics.cost for r in load_layout(path).routes if r.routed), 6)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3, help="runs of each 13-pipe routing (default 3)")
    a = ap.parse_args()
    if not MODEL.exists():
        sys.exit(f"error: {MODEL} not found")
    from pipetool.keep import route_texts

    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        ten, thirteen = t / "level2.yaml", t / "level2-13.yaml"
        run("import", str(MODEL), "--storey", "Level 2", "--ports", str(PORTS), "--out", str(ten))
        run("import", str(MODEL), "--storey", "Level 2", "--ports", str(PORTS), "--ports", str(MORE),
            "--out", str(thirteen))
        base = t / "level2.layout.yaml"
        first = run("route", str(ten), "--out", str(base))
        print(f"  10 pipes from scratch: {first:.1f} s", file=sys.stderr)
        keep_s, full_s = [], []
        kept_out, full_out = t / "keep.layout.yaml", t / "full.layout.yaml"
        for i in range(a.repeat):
            keep_s.append(run("route", str(thirteen), "--keep", str(base), "--out", str(kept_out)))
            full_s.append(run("route", str(thirteen), "--out", str(full_out)))
            print(f"  run {i + 1}/{a.repeat}: --keep {keep_s[-1]:.1f} s, from scratch {full_s[-1]:.1f} s",
                  file=sys.stderr)
        before = route_texts(base.read_text())
        after = route_texts(kept_out.read_text())
        identical = sorted(p for p in before if after.get(p) == before[p])
        if len(identical) != len(before):
            sys.exit(f"error: --keep changed {sorted(set(before) - set(identical))}")
        for f in (kept_out, full_out):
            run("score", str(f))  # exits here unless 0: every route valid, no clash
        res = {"model": MODEL.name, "storey": "Level 2", "pipes_before": len(before), "pipes_after": len(after),
               "route_10_s": first, "keep_13_s": keep_s, "full_13_s": full_s,
               "keep_13_median_s": statistics.median(keep_s), "full_13_median_s": statistics.median(full_s),
               "ratio_median": statistics.median(k / f for k, f in zip(keep_s, full_s)),
               "kept_identical": len(identical), "both_score_clean": True,  # else run() exited above
               "total_cost_keep": total_cost(kept_out), "total_cost_full": total_cost(full_out)}
    out = ROOT / "benchmarks" / "results" / "bench_keep.json"
    out.write_text(json.dumps(res, indent=2) + "\n")
    print(f"13 pipes on Level 2: --keep (10 kept, 3 routed) median {res['keep_13_median_s']:.1f} s, from scratch "
          f"{res['full_13_median_s']:.1f} s: {res['ratio_median'] * 100:.0f} % of the time; "
          f"{res['kept_identical']}/{len(before)} kept routes byte for byte; total cost {res['total_cost_keep']:g} "
          f"against {res['total_cost_full']:g} from scratch")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
