"""The interactive view, `pipetool render ... --out view.html` (issue 17): one file that needs no server or network.
The file is checked as it is written (what it embeds is the GLB that `--out x.glb` writes, and `score`'s
metrics), then opened from file:// in a real headless Chromium (Debian's `chromium`, which `make test` installs
with apt; playwright drives it through its executable path and downloads nothing): no console error and no
request, each preset view drawn with the pipes' colours where the camera sees their runs, a clicked pipe's id
and metrics on the page, and a system switched off gone from the picture."""

from __future__ import annotations

import base64
import io
import json
import os
import re
import shutil
import struct
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import Run

pytestmark = pytest.mark.xdist_group("browser")  # one browser for the module

ROOM = {
    "format": "pipetool/scene-1", "name": "viewer-test", "cell": 0.1, "room": [4.0, 3.0, 2.4],
    "obstacles": [
        {"kind": "column", "min": [3.2, 2.4, 0.0], "max": [3.5, 2.7, 2.4]},
        {"kind": "beam", "min": [0.0, 1.4, 2.1], "max": [4.0, 1.6, 2.4], "role": "main"},
        {"kind": "equipment", "min": [0.0, 2.3, 0.0], "max": [0.6, 3.0, 0.6]},
        # A closed pocket against the wall y=0, where g1 ends: g1 cannot be routed.
        {"kind": "wall", "min": [3.4, 0.0, 0.0], "max": [3.5, 0.5, 0.8]},
        {"kind": "wall", "min": [3.8, 0.0, 0.0], "max": [3.9, 0.5, 0.8]},
        {"kind": "wall", "min": [3.4, 0.4, 0.0], "max": [3.9, 0.5, 0.8]},
        {"kind": "wall", "min": [3.4, 0.0, 0.7], "max": [3.9, 0.5, 0.8]},
    ],
    "pipes": [
        {"id": "w1", "start": [0.0, 0.8, 1.2], "end": [2.5, 3.0, 1.2], "diameter": 0.1, "system": "water"},
        {"id": "s1", "start": [4.0, 0.9, 1.8], "end": [1.0, 0.0, 1.8], "diameter": 0.15, "system": "sprinkler"},
        {"id": "g1", "start": [4.0, 2.0, 0.3], "end": [3.65, 0.0, 0.3], "diameter": 0.05, "system": "gas"},
    ],
}
HUES = {"water": 222.0, "sprinkler": 357.0}  # of SYSTEM_COLOURS; nothing else in the room is near them
VIEWPORT = {"width": 1100, "height": 720}


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> dict:
    d = tmp_path_factory.mktemp("view")
    (d / "room.yaml").write_text(yaml.safe_dump(ROOM, sort_keys=False))
    cli = Run()
    # Length alone: the two routes differ in length, elbows, installation distance and cost (and diameter).
    r = cli("route", d / "room.yaml", "--weights", "length", "--out", d / "room.layout.yaml")
    assert r.exit_code == 3, r.output  # g1 fails
    for out in ("view.html", "view.glb"):
        r = cli("render", d / "room.layout.yaml", "--out", d / out)
        assert r.exit_code == 3 and "pipe g1: failed (not drawn)" in r.stderr, r.output  # written all the same
        assert (d / out).stat().st_size > 0
    r = cli("score", d / "room.layout.yaml", "--json")
    assert r.exit_code == 0, r.output
    return {"dir": d, "html": d / "view.html", "glb": d / "view.glb", "layout": d / "room.layout.yaml",
            "score": json.loads(r.stdout)}


def _glb_json(glb: bytes) -> dict:
    n, _ = struct.unpack_from("<II", glb, 12)
    return json.loads(glb[20:20 + n])


def _embedded(html: str) -> tuple[dict, bytes]:
    meta = re.search(r'<script type="application/json" id="pipetool-meta">(.*?)</script>', html, re.S).group(1)
    glb = re.search(r'<script type="application/octet-stream" id="pipetool-glb">(.*?)</script>', html, re.S).group(1)
    return json.loads(meta), base64.b64decode(glb)


def test_the_file_embeds_the_glb_and_scores_metrics_and_asks_for_nothing(files):
    html = files["html"].read_text()
    meta, glb = _embedded(html)
    assert glb == files["glb"].read_bytes()  # the very model `--out x.glb` writes
    # Nothing to fetch: no tag with a src or href (outside the inline scripts' code), and a policy that forbids
    # every request. The browser tests below watch for requests too.
    tags = re.sub(r"<script\b[^>]*>.*?</script>", "<script></script>", html, flags=re.S | re.I)
    assert tags.count("<script") == 4 and not re.search(r"""\b(src|href)\s*=""", tags, re.I)
    assert "default-src 'none'" in html and "connect-src 'none'" in html
    assert "Permission is hereby granted" in html  # three.js's MIT licence travels with its code
    by_pipe = {r["pipe"]: r for r in files["score"]["routes"]}
    for p in meta["pipes"]:
        s = by_pipe[p["id"]]
        assert p["status"] == s["status"]
        if s["status"] == "routed":
            m = s
            assert (p["length_m"], p["elbows"], p["install_m"], p["cost"]) == (
                m["length_m"], m["elbows"], m["install_m"], m["cost"])
    assert [p["id"] for p in meta["pipes"] if p["status"] == "failed"] == ["g1"]
    # Every mesh node of the GLB is described.
    doc = _glb_json(glb)
    assert {nd["name"] for nd in doc["nodes"] if "mesh" in nd} == set(meta["nodes"])


def test_a_view_over_its_cap_is_not_written_and_says_what_to_do(files, tmp_path):
    out = tmp_path / "big.html"
    out.write_text("before")
    r = Run()("render", files["layout"], "--out", out, "--max-mb", "0.5")
    assert r.exit_code == 1
    assert re.fullmatch(rf"Error: {re.escape(str(out))}: the view would be \d+\.\d MB, over its 0.5 MB cap \(--max-mb\), "
                        r"so nothing was written; try --simplify, or raise --max-mb\n", r.stderr), r.stderr
    assert out.read_text() == "before"
    r = Run()("render", files["layout"], "--out", tmp_path / "x.html", "--labels")
    assert r.exit_code == 2 and "--labels" in r.stderr


def test_simplify_makes_a_smaller_model(files, tmp_path):
    r = Run()("render", files["layout"], "--out", tmp_path / "s.html", "--simplify")
    assert r.exit_code == 3, r.output  # g1 failed: listed, the file written
    full, simple = (_embedded(p.read_text())[1] for p in (files["html"], tmp_path / "s.html"))
    assert len(simple) < 0.6 * len(full)


# ---- in a real browser ----

def _chromium() -> str:
    exe = os.environ.get("PIPETOOL_CHROMIUM") or shutil.which("chromium")
    if not exe:
        pytest.skip("no Chromium on this machine: `make test` installs Debian's chromium package with apt, and "
                    "could not here (set PIPETOOL_CHROMIUM to a Chromium to use)")
    return exe


@pytest.fixture(scope="module")
def browser():
    exe = _chromium()
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (it is in pipetool's dev extra, which `make test` installs)")
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=exe, args=["--enable-unsafe-swiftshader"])
        yield b
        b.close()


@pytest.fixture(scope="module")
def page(browser, files):
    pg = browser.new_page(viewport=VIEWPORT)
    pg.log = []
    pg.requests = []
    pg.on("console", lambda m: pg.log.append((m.type, m.text)))
    pg.on("pageerror", lambda e: pg.log.append(("pageerror", str(e))))
    pg.on("request", lambda r: pg.requests.append(r.url))
    pg.on("requestfailed", lambda r: pg.log.append(("requestfailed", r.url)))
    _open(pg, files["html"])
    yield pg
    pg.close()


def _open(pg, path: Path) -> None:
    pg.goto(path.as_uri())
    pg.wait_for_selector("html[data-ready], html[data-error]", timeout=30_000)
    assert pg.get_attribute("html", "data-error") is None, pg.get_attribute("html", "data-error")


def _shot(page) -> np.ndarray:
    """The page in page pixels, white outside the 3D view (the legend's swatches have the pipes' colours)."""
    from PIL import Image

    page.wait_for_timeout(50)  # the frame after the change
    img = np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB")).copy()
    box = page.locator("#view").bounding_box()
    keep = np.zeros(img.shape[:2], bool)
    keep[int(box["y"]):int(box["y"] + box["height"]), int(box["x"]):int(box["x"] + box["width"])] = True
    img[~keep] = 255
    return img


def _hue_mask(img: np.ndarray, hue: float, tol: float = 12.0) -> np.ndarray:
    """Pixels of that hue (degrees), saturated and not dark: a pipe of that colour, however it is lit."""
    f = img.astype(float) / 255.0
    r, g, b = f[..., 0], f[..., 1], f[..., 2]
    mx, mn = f.max(axis=2), f.min(axis=2)
    d = np.maximum(mx - mn, 1e-9)
    h = np.where(mx == r, ((g - b) / d) % 6, np.where(mx == g, (b - r) / d + 2, (r - g) / d + 4)) * 60  # HSV hue
    sat = np.where(mx > 0, (mx - mn) / np.maximum(mx, 1e-9), 0)
    return (sat > 0.45) & (mx > 0.25) & (np.abs((h - hue + 180) % 360 - 180) < tol)


def _runs(files) -> dict:
    """Per routed pipe, points along its runs (metres, Z-up), from the layout file itself."""
    lay = yaml.safe_load(files["layout"].read_text())
    out = {}
    for r in lay["routes"]:
        if r["status"] == "routed":
            pts = np.array(r["points"], float)
            out[r["pipe"]] = [list(a + (b - a) * t) for a, b in zip(pts, pts[1:]) for t in np.linspace(0.2, 0.8, 4)]
    return out


def _seen(page, img, mask, points, r=3) -> list:
    """The projected points (page pixels) near which the picture has that pipe's colour."""
    hits = []
    for x, y, _ in page.evaluate("pts => pipetoolViewer.toScreen(pts)", points):
        x, y = int(round(x)), int(round(y))
        if 0 <= x < img.shape[1] and 0 <= y < img.shape[0] and mask[max(0, y - r):y + r + 1, max(0, x - r):x + r + 1].any():
            hits.append((x, y))
    return hits


def test_it_opens_from_the_file_alone_with_no_error_and_no_request(page, files):
    assert [m for m in page.log if m[0] in ("error", "pageerror", "requestfailed")] == []
    assert page.requests == [files["html"].as_uri()]
    assert page.get_attribute("html", "data-error") is None
    # The same model as the GLB: every mesh node, with its vertex count.
    doc = _glb_json(files["glb"].read_bytes())
    want = {nd["name"]: doc["accessors"][doc["meshes"][nd["mesh"]]["primitives"][0]["attributes"]["POSITION"]]["count"]
            for nd in doc["nodes"] if "mesh" in nd}
    got = {nd["name"]: nd["vertices"] for nd in page.evaluate("pipetoolViewer.nodes()")}
    assert got == want
    # Y-up, in metres: the 2.4 m room height runs along +y and its 3 m depth along -z.
    floor = next(nd for nd in page.evaluate("pipetoolViewer.nodes()") if nd["name"] == "floor")
    assert floor["max"] == pytest.approx([4.0, 0.0, 0.0], abs=1e-6) and floor["min"][2] == pytest.approx(-3.0)


def test_each_preset_view_shows_the_pipes_where_the_camera_sees_them(page, files):
    runs = _runs(files)
    for view in ("iso", "top", "front", "side"):
        page.click(f"#views button[data-view={view}]")
        assert page.evaluate("pipetoolViewer.view") == view
        img = _shot(page)
        box = page.locator("#view").bounding_box()
        inside = img[int(box["y"]):int(box["y"] + box["height"]), int(box["x"]):int(box["x"] + box["width"])]
        not_white = (inside.min(axis=2) < 235).mean()
        assert not_white > 0.2, f"{view}: {not_white:.0%} of the picture drawn"
        # The camera looks from where the preset says: known corners of the room fall where they should, and
        # all eight inside the picture.
        at = [(x, y, z) for x in (0, 4) for y in (0, 3) for z in (0, 2.4)]
        c = dict(zip(at, page.evaluate("pts => pipetoolViewer.toScreen(pts)", [list(a) for a in at])))
        for x, y, _ in c.values():
            assert box["x"] <= x <= box["x"] + box["width"] and box["y"] <= y <= box["y"] + box["height"], view
        left_of = lambda a, b: c[a][0] < c[b][0]  # noqa: E731
        above = lambda a, b: c[a][1] < c[b][1]  # noqa: E731
        if view == "top":  # x to the right, y up the picture
            assert left_of((0, 0, 0), (4, 0, 0)) and above((0, 3, 0), (0, 0, 0))
        elif view == "front":  # from -y: x to the right, z up
            assert left_of((0, 0, 0), (4, 0, 0)) and above((0, 0, 2.4), (0, 0, 0))
        elif view == "side":  # from +x: y to the right, z up
            assert left_of((4, 0, 0), (4, 3, 0)) and above((4, 0, 2.4), (4, 0, 0))
        for pipe, system in (("w1", "water"), ("s1", "sprinkler")):
            mask = _hue_mask(img, HUES[system])
            assert mask.sum() > 150, f"{view}: {pipe} ({system}) {mask.sum()} px"
            seen = _seen(page, img, mask, runs[pipe])
            assert len(seen) >= len(runs[pipe]) // 3, f"{view}: {pipe} seen at {len(seen)} of {len(runs[pipe])} points"
    # A resize frames the preset view again; a click keeps it, and a drag leaves it.
    page.set_viewport_size({"width": 800, "height": 700})
    page.wait_for_timeout(150)
    box = page.locator("#view").bounding_box()
    for x, y, _ in page.evaluate("pipetoolViewer.toScreen([[0, 0, 0], [4, 3, 2.4], [4, 0, 0], [0, 3, 2.4]])"):
        assert box["x"] <= x <= box["x"] + box["width"] and box["y"] <= y <= box["y"] + box["height"]
    page.set_viewport_size(VIEWPORT)
    page.wait_for_timeout(150)
    page.mouse.click(box["x"] + 5, box["y"] + 5)
    assert page.evaluate("pipetoolViewer.view") == "side"
    page.mouse.move(box["x"] + 100, box["y"] + 100)
    page.mouse.down()
    page.mouse.move(box["x"] + 180, box["y"] + 130, steps=4)
    page.mouse.up()
    assert page.evaluate("pipetoolViewer.view") is None and page.locator("#views button.on").count() == 0


def test_clicking_a_pipe_shows_its_id_and_metrics(page, files):
    page.click("#views button[data-view=top]")
    img = _shot(page)
    runs = _runs(files)
    metrics = {r["pipe"]: r for r in files["score"]["routes"] if r["status"] == "routed"}
    # The two pipes differ in every figure shown, so that one's figures cannot pass for the other's.
    assert all(metrics["w1"][k] != metrics["s1"][k] for k in ("length_m", "elbows", "install_m", "cost"))
    for pipe, system in (("w1", "water"), ("s1", "sprinkler")):
        x, y = _seen(page, img, _hue_mask(img, HUES[system], tol=8), runs[pipe], r=0)[0]
        page.mouse.move(x, y)
        page.wait_for_selector("#tip:not([hidden])")
        m = metrics[pipe]
        mm = {"w1": "100 mm", "s1": "150 mm"}[pipe]
        assert page.text_content("#tip") == (
            f"Pipe {pipe} · system {system} · diameter {mm} · length {m['length_m']:.2f} m · elbows {m['elbows']} · "
            f"installation distance {m['install_m']:.3f} m · cost {m['cost']:.2f}")
        page.mouse.click(x, y)
        field = lambda name: page.text_content(f"#info [data-field={name}]")  # noqa: E731
        assert field("id") == pipe and field("system") == system and field("diameter") == mm
        assert field("length") == f"{m['length_m']:.2f} m" and field("elbows") == str(m["elbows"])
        assert field("installation-distance") == f"{m['install_m']:.3f} m" and field("cost") == f"{m['cost']:.2f}"
    # The failed pipe is listed with its reason.
    failed = page.text_content("#failed li[data-pipe=g1]")
    assert "no route from start cell" in failed and "gas" in failed


def test_switching_a_system_off_takes_its_colour_out_of_the_picture(page):
    page.click("#views button[data-view=iso]")
    before = _shot(page)
    assert _hue_mask(before, HUES["water"]).sum() > 150
    page.uncheck("input[data-key='system:water']")
    off = _shot(page)
    assert _hue_mask(off, HUES["water"]).sum() < 10
    assert _hue_mask(off, HUES["sprinkler"]).sum() > 0.8 * _hue_mask(before, HUES["sprinkler"]).sum()
    page.check("input[data-key='system:water']")
    assert _hue_mask(_shot(page), HUES["water"]).sum() > 0.8 * _hue_mask(before, HUES["water"]).sum()
    # Obstacle kinds and the layout switch their nodes too.
    page.uncheck("input[data-key='kind:equipment']")
    page.uncheck("input[data-key='layout:0']")
    vis = {nd["name"]: nd["visible"] for nd in page.evaluate("pipetoolViewer.nodes()")}
    assert not vis["obstacle_2_equipment"] and vis["obstacle_0_column"]
    assert not any(v for k, v in vis.items() if k.startswith("pipe_"))
    page.check("input[data-key='kind:equipment']")
    page.check("input[data-key='layout:0']")
    # Zoomed far out, the room is small but still drawn (the clipping planes follow the eye).
    box = page.locator("#view").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    for _ in range(30):
        page.mouse.wheel(0, 100)
        page.wait_for_timeout(20)
    far = _shot(page)
    assert 0 < _hue_mask(far, HUES["water"]).sum() < 0.5 * _hue_mask(before, HUES["water"]).sum()
    assert page.text_content("#tip") == "" or page.is_hidden("#tip")
    page.click("#views button[data-view=iso]")


def test_a_non_finite_obstacle_field_is_left_out_not_a_traceback(files, tmp_path):
    room = {**ROOM, "obstacles": [{**ROOM["obstacles"][0], "weight": float("nan"), "tag": "C1"}]}
    (tmp_path / "nan.yaml").write_text(yaml.safe_dump(room, sort_keys=False))
    r = Run()("render", tmp_path / "nan.yaml", "--out", tmp_path / "nan.html")
    assert r.exit_code == 0, r.output
    meta, _ = _embedded((tmp_path / "nan.html").read_text())
    assert meta["nodes"]["obstacle_0_column"]["extra"] == {"tag": "C1"}


def _page(browser, path: Path):
    pg = browser.new_page(viewport=VIEWPORT)
    pg.errors = []
    pg.on("console", lambda m: pg.errors.append(m.text) if m.type == "error" else None)
    pg.on("pageerror", lambda e: pg.errors.append(str(e)))
    _open(pg, path)
    return pg


def test_names_that_look_like_markup_stay_text(browser, files):
    d, cli = files["dir"], Run()
    bad = "<!--</script><img src=x onerror=alert(1)>"
    hostile = {**ROOM, "name": bad,
               "obstacles": [{**o, "note": bad} if o["kind"] == "equipment" else o for o in ROOM["obstacles"]],
               "pipes": [*ROOM["pipes"][:2], {**ROOM["pipes"][2], "id": "g1</script><b>"}]}
    (d / "hostile.yaml").write_text(yaml.safe_dump(hostile, sort_keys=False))
    assert cli("route", d / "hostile.yaml", "--out", d / "hostile.layout.yaml").exit_code == 3
    title = "</title><script>alert(2)</script>"
    r = cli("render", d / "hostile.layout.yaml", "--out", d / "hostile.html", "--title", title, "--view", "top")
    assert r.exit_code == 3, r.output  # g1 failed: listed, the file written
    pg = _page(browser, d / "hostile.html")
    try:
        assert pg.evaluate("pipetoolViewer.view") == "top"  # --view picks the first view
        assert pg.title() == title and pg.text_content("#panel h1") == title
        reason = yaml.safe_load((d / "hostile.layout.yaml").read_text())["routes"][2]["reason"]
        assert pg.text_content("#failed li") == f"g1</script><b> (astar, gas): {reason}"
        # Click the equipment box (seen from above) for what the scene says of it.
        (x, y, _), = pg.evaluate("pipetoolViewer.toScreen([[0.3, 2.65, 0.6]])")
        pg.mouse.click(x, y)
        assert pg.text_content("#info h2") == "Obstacle 2" and pg.text_content("#info [data-field=note]") == bad
        assert pg.locator("img, script:not([id]):not([type])").count() == 2  # the two inline scripts, no more
        assert pg.locator("img").count() == 0 and pg.errors == []
    finally:
        pg.close()


def test_overlaid_layouts_have_a_toggle_each_and_the_first_is_picked_where_they_coincide(browser, files):
    d, cli = files["dir"], Run()
    assert cli("route", d / "room.yaml", "--method", "dijkstra", "--weights", "length+elbow",
               "--out", d / "dij.layout.yaml").exit_code == 3
    r = cli("render", files["layout"], d / "dij.layout.yaml", "--out", d / "two.html")
    assert r.exit_code == 3, r.output  # g1 failed: listed, the file written
    # One layout given twice: the same routes, two layouts of one label made distinct.
    r = cli("render", files["layout"], files["layout"], "--out", d / "twice.html", "--view", "top")
    assert r.exit_code == 3, r.output  # g1 failed: listed, the file written
    pg = _page(browser, d / "two.html")
    try:
        legend = [t.strip() for t in pg.locator("#legend label:has(input[data-key^='layout:'])").all_text_contents()]
        assert legend == ["astar (length)1/3", "dijkstra (length+elbow)1/3"] or legend == [
            "astar (length)2/3", "dijkstra (length+elbow)2/3"], legend
        assert pg.text_content("#failed h2") == "Failed pipes (2)"
        pg.uncheck("input[data-key='layout:1']")
        vis = {nd["name"]: nd["visible"] for nd in pg.evaluate("pipetoolViewer.nodes()")}
        assert vis["pipe_astar (length)_w1"] and not vis["pipe_dijkstra (length+elbow)_w1"]
        assert pg.errors == []
    finally:
        pg.close()
    pg = _page(browser, d / "twice.html")
    try:
        names = [nd["name"] for nd in pg.evaluate("pipetoolViewer.nodes()")]
        assert {"pipe_astar [room.layout.yaml] (1)_w1", "pipe_astar [room.layout.yaml] (2)_w1"} <= set(names)
        # Where the second layout's sleeve wraps the first's pipe, a click on the pipe's axis picks the first.
        points = pg.evaluate("pts => pipetoolViewer.toScreen(pts)", _runs(files)["w1"])
        picks = [pg.evaluate(f"pipetoolViewer.pick({x}, {y})") for x, y, _ in points]
        assert picks.count("pipe_astar [room.layout.yaml] (1)_w1") >= len(picks) // 2, picks
        assert "pipe_astar [room.layout.yaml] (2)_w1" not in picks, picks
        assert pg.errors == []
    finally:
        pg.close()
