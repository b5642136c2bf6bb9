"""`make bench-view`: the HTML view (issue 17), its size and the time to write it and to open it.

Two subjects:
- a paper room (room 0 of seed 2024) with its A* and Dijkstra layouts overlaid;
- the 100-pipe storey of `make bench-storey`: Level 2 of the shared HHS office model with 100 pipes placed by
  generate.storey_pipes (seed 0) and routed with astar under the default weights. Routing takes about 17
  minutes on this machine's 2 cores; `--layout FILE` reuses a layout of that scene routed before.

Each is written with `pipetool render --out X.html` in a fresh process, by default and with `--simplify`
(medians of 3; the cap raised so that the size is measured, not refused), and opened from file:// in headless
Chromium (Debian's chromium, driven by playwright), timing the page until its first frame is drawn (medians of
3 fresh pages) and recording any console error. Writes benchmarks/results/bench_view.json.

  python benchmarks/bench_view.py [--layout STOREY.layout.yaml] [--skip-storey]
"""

from __future__ import annotations

import argparse
import base64
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT.parent / "shared" / "data" / "ifc" / "hhs-office-construction.ifc"
PIPETOOL = Path(sys.executable).with_name("pipetool")
CAP_MB = 10.0


def _storey_layout(tmp: Path) -> Path:
    from pipetool.generate import storey_pipes
    from pipetool.ifc import import_storey
    from pipetool.scene import save_scene

    scene, _ = import_storey(MODEL, "Level 2", cell=0.1)
    save_scene(storey_pipes(scene, 100, seed=0), tmp / "storey_100.yaml")
    out = tmp / "storey_100.layout.yaml"
    print("routing 100 pipes across Level 2 with astar (about 17 minutes)...", flush=True)
    r = subprocess.run([str(PIPETOOL), "route", str(tmp / "storey_100.yaml"), "--method", "astar", "--out", str(out)],
                       capture_output=True, text=True)
    if r.returncode not in (0, 3):
        sys.exit(r.stderr)
    return out


def _paper_layouts(tmp: Path) -> list[Path]:
    subprocess.run([str(PIPETOOL), "gen", "--n", "1", "--seed", "2024", "--out", str(tmp / "paper")], check=True,
                   capture_output=True)
    outs = []
    for m in ("astar", "dijkstra"):
        out = tmp / f"paper_{m}.layout.yaml"
        subprocess.run([str(PIPETOOL), "route", str(tmp / "paper" / "room_0000.yaml"), "--method", m, "--out", str(out)],
                       check=True, capture_output=True)
        outs.append(out)
    return outs


def _write(layouts: list[Path], out: Path, simplify: bool) -> dict:
    times = []
    for _ in range(3):
        args = [str(PIPETOOL), "render", *map(str, layouts), "--out", str(out), "--max-mb", "1000"]
        t0 = time.perf_counter()
        subprocess.run(args + (["--simplify"] if simplify else []), check=True, capture_output=True)
        times.append(time.perf_counter() - t0)
    page = out.read_text()
    glb = base64.b64decode(re.search(r'id="pipetool-glb">(.*?)</script>', page, re.S).group(1))  # what --out x.glb writes
    return {"simplify": simplify, "html_mb": out.stat().st_size / 1e6, "glb_mb": len(glb) / 1e6,
            "under_cap": out.stat().st_size <= CAP_MB * 1e6, "write_median_s": statistics.median(times),
            "write_s": times}


def _open(browser, page_file: Path) -> dict:
    times, errors = [], []
    for _ in range(3):
        pg = browser.new_page(viewport={"width": 1280, "height": 800})
        pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        pg.on("pageerror", lambda e: errors.append(str(e)))
        t0 = time.perf_counter()
        pg.goto(page_file.as_uri())
        pg.wait_for_selector("html[data-ready]", timeout=120_000)
        times.append(time.perf_counter() - t0)
        pg.close()
    return {"open_median_s": statistics.median(times), "open_s": times, "console_errors": errors}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--layout", type=Path, help="a routed layout of the 100-pipe storey, to skip routing it")
    ap.add_argument("--skip-storey", action="store_true")
    args = ap.parse_args()
    exe = os.environ.get("PIPETOOL_CHROMIUM") or shutil.which("chromium")
    results = {"cap_mb": CAP_MB, "cores": os.cpu_count(), "chromium": None, "subjects": []}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        subjects = [("paper room 0 of seed 2024, astar and dijkstra overlaid", _paper_layouts(tmp))]
        if not args.skip_storey:
            if args.layout is None and not MODEL.exists():
                sys.exit(f"error: {MODEL} not found")
            subjects.append(("Level 2 of the HHS office model, 100 pipes routed with astar",
                             [args.layout or _storey_layout(tmp)]))
        browser = pw = None
        if exe:
            from playwright.sync_api import sync_playwright

            pw = sync_playwright().start()
            browser = pw.chromium.launch(executable_path=exe, args=["--enable-unsafe-swiftshader"])
            results["chromium"] = browser.version
        for name, layouts in subjects:
            doc = yaml.safe_load(layouts[0].read_text())
            routed = sum(r["status"] == "routed" for r in doc["routes"])
            subject = {"subject": name, "pipes": len(doc["routes"]), "routed": routed, "variants": []}
            for simplify in (False, True):
                out = tmp / f"view_{len(results['subjects'])}_{int(simplify)}.html"
                v = _write(layouts, out, simplify)
                if browser:
                    v.update(_open(browser, out))
                subject["variants"].append(v)
                print(f"{name}{' --simplify' if simplify else ''}: {v['html_mb']:.1f} MB (GLB {v['glb_mb']:.1f} MB), "
                      f"written in {v['write_median_s']:.1f} s" + (f", opened in {v['open_median_s']:.1f} s, "
                                                                  f"{len(v['console_errors'])} console errors"
                                                                  if browser else ""), flush=True)
            results["subjects"].append(subject)
        if browser:
            browser.close()
            pw.stop()
    out = ROOT / "benchmarks" / "results" / "bench_view.json"
    out.write_text(json.dumps(results, indent=2) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
