"""The README's screenshot of the HTML view: opens a view written by `pipetool render --out X.html` from file://
in headless Chromium (Debian's chromium, driven by playwright), frames a preset view, zooms in, clicks a pipe
so that its details show, and saves the page as a PNG.

  python benchmarks/screenshot_view.py VIEW.html OUT.png [--view iso] [--pipe ID] [--zoom 3] [--size 1400x860]
"""

from __future__ import annotations

import argparse
import io
import os
import shutil
import sys
from pathlib import Path


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("html", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--view", default="iso")
    ap.add_argument("--pipe", help="the pipe to click (default: the first drawn)")
    ap.add_argument("--zoom", type=int, default=0, help="scroll steps towards the room's centre")
    ap.add_argument("--size", default="1400x860")
    args = ap.parse_args()
    exe = os.environ.get("PIPETOOL_CHROMIUM") or shutil.which("chromium")
    if not exe:
        sys.exit("error: no Chromium (install Debian's chromium package, or set PIPETOOL_CHROMIUM)")
    from PIL import Image
    from playwright.sync_api import sync_playwright

    w, h = (int(v) for v in args.size.split("x"))
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=exe, args=["--enable-unsafe-swiftshader"])
        page = browser.new_page(viewport={"width": w, "height": h})
        page.goto(args.html.resolve().as_uri())
        page.wait_for_selector("html[data-ready]", timeout=120_000)
        page.click(f"#views button[data-view={args.view}]")
        box = page.locator("#view").bounding_box()
        cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(cx, cy)
        for _ in range(args.zoom):
            page.mouse.wheel(0, -120)
            page.wait_for_timeout(60)
        meta = page.evaluate("pipetoolViewer.meta")
        pipe = args.pipe or next(p["id"] for p in meta["pipes"] if p["node"])
        node = next(p["node"] for p in meta["pipes"] if p["id"] == pipe and p["node"])
        # Click the pipe where the page's own picking finds it: at one of its vertices, nearest the centre first.
        at = page.evaluate("""([node, cx, cy]) => {
            const r = document.getElementById('view').getBoundingClientRect();
            return pipetoolViewer.screenPoints(node, 400)
                .filter(([x, y, z]) => x > r.left && x < r.right && y > r.top && y < r.bottom && z < 1)
                .sort((a, b) => Math.hypot(a[0] - cx, a[1] - cy) - Math.hypot(b[0] - cx, b[1] - cy))
                .find(([x, y]) => pipetoolViewer.pick(x, y) === node) || null;
        }""", [node, cx, cy])
        if at is None:
            sys.exit(f"error: pipe {pipe} is not in sight in the {args.view} view")
        page.mouse.click(at[0], at[1])
        page.mouse.move(at[0], at[1])
        page.wait_for_timeout(200)
        png = page.screenshot()
        browser.close()
    Image.open(io.BytesIO(png)).save(args.out, optimize=True)
    print(f"wrote {args.out} (pipe {pipe} selected)")


if __name__ == "__main__":
    main()
