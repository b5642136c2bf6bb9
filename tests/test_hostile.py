"""Hostile and careless input (issue 10): each case ends in one exact line and exit code, with no traceback
and nothing lost or half-written."""

from __future__ import annotations

import glob
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from pipetool import router
from pipetool.fileio import MAX_ALIAS_NODES, parse_yaml, read_bytes
from pipetool.errors import InputError
from pipetool.problem import KEEP_BYTES

from conftest import tiny_scene

PIPETOOL = [sys.executable, "-m", "pipetool"]


def _laughs(levels: int, target: str) -> str:
    lines = ['l0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, levels):
        lines.append(f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]")
    return "\n".join(lines) + f"\nformat: pipetool/scene-1\nname: x\nroom: [1.0, 1.0, 1.0]\n{target}: *l{levels - 1}\n"


def test_billion_laughs_is_refused_before_expansion(cli, write_yaml):
    text = _laughs(9, "cell")  # 9^9 = 387 M strings, under 1 KB of YAML
    assert len(text) < 1024
    p = write_yaml(text)
    t = time.perf_counter()
    r = cli("route", p)
    assert time.perf_counter() - t < 5
    assert r.exit_code == 1
    m = re.fullmatch(rf"Error: {re.escape(str(p))}: aliases expand the document by ([0-9,]+) nodes, more than the "
                     rf"{MAX_ALIAS_NODES:,} pipetool allows \(a \"billion laughs\" file\?\)\n", r.stderr)
    assert m and int(m.group(1).replace(",", "")) > 9**9


def test_errors_show_a_bounded_excerpt_of_a_large_value(cli, write_yaml):
    # Aliases within the budget, but a value whose repr would be megabytes.
    p = write_yaml(_laughs(5, "name").replace("name: x\n", ""))
    r = cli("route", p)
    assert r.exit_code == 1
    line = next(x for x in r.stderr.splitlines() if ": name:" in x)
    head = f"Error: {p}: name: input should be a valid string, got [[[[...], [...], [...], [...], ...], "
    assert line.startswith(head) and line.endswith("...") and len(line.split(", got ", 1)[1]) == 80
    assert len(r.stderr) < 2000


def test_recursive_alias_is_an_error():
    with pytest.raises(InputError) as e:
        parse_yaml(b"a: &x [1, *x]\n", "f.yaml")
    assert str(e.value) == "f.yaml: line 1: a recursive alias (an anchor used inside itself)"
    assert parse_yaml(b"a: &x [1, 2]\nb: *x\n", "f.yaml") == {"a": [1, 2], "b": [1, 2]}


def test_devices_folders_and_huge_files_are_refused(cli, write_yaml, tmp_path):
    r = cli("route", "/dev/zero")
    assert r.exit_code == 1
    assert r.stderr == "Error: /dev/zero: is not a regular file (a device, pipe or socket), expected a YAML file\n"
    r = cli("route", tmp_path)
    assert r.stderr == f"Error: {tmp_path}: is a directory, expected a YAML file\n" and r.exit_code == 1
    big = tmp_path / "big.yaml"
    with open(big, "wb") as f:
        f.truncate(300 * 1024 * 1024)  # sparse: no disk used
    r = cli("route", big)
    assert r.stderr == f"Error: {big}: is 300 MiB, more than the 256 MiB pipetool reads\n" and r.exit_code == 1
    # A layout that names /dev/zero as its scene.
    scene = write_yaml(tiny_scene())
    out = tmp_path / "a.layout.yaml"
    assert cli("route", scene, "--out", out).exit_code == 0
    doc = yaml.safe_load(out.read_text())
    doc["scene"] = "/dev/zero"
    out.write_text(yaml.safe_dump(doc))
    for cmd in (("score", out), ("render", out, "--out", tmp_path / "x.png"), ("export", out, "--ifc",
                                                                                 tmp_path / "x.ifc")):
        r = cli(*cmd)
        assert r.exit_code == 1, cmd
        assert r.stderr == "Error: /dev/zero: is not a regular file (a device, pipe or socket), expected a YAML " \
                           "file\n", cmd
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="is not a regular file"):
        read_bytes(fifo)  # opening a FIFO with no writer would block: refused by its mode before reading


def test_a_room_beyond_memory_is_refused_before_allocating(cli, write_yaml, monkeypatch):
    monkeypatch.setattr(router, "available_memory", lambda: 2**30)
    p = write_yaml(tiny_scene(room=[40.0, 40.0, 6.0], obstacles=[],
                              pipes=[{"id": "a", "start": [0, 1.05, 1.05], "end": [40, 1.05, 1.05]}]))
    r = cli("route", p)
    assert r.exit_code == 1
    assert r.stderr == (f"Error: {p}: routing 400 x 400 x 60 = 9,600,000 cells of 0.1 m needs about 1.2 GiB of "
                        f"memory, and 1.0 GiB is available; use a coarser cell or a smaller room (an import's "
                        f"--cell or --region)\n")


def test_memory_estimate_counts_footprints_and_thick_bodies(monkeypatch):
    from pipetool.scene import scene_from_dict

    monkeypatch.setattr(router, "workers", lambda: 1)  # one search at a time

    one = scene_from_dict(tiny_scene(), "t")
    same = scene_from_dict(tiny_scene(pipes=[*tiny_scene()["pipes"],
                                             {"id": "p2", "start": [0, 0.45, 0.25], "end": [1, 0.45, 0.25]}]), "t")
    two = scene_from_dict(tiny_scene(pipes=[*tiny_scene()["pipes"],
                                            {"id": "p2", "start": [0, 0.45, 0.25], "end": [1, 0.45, 0.25],
                                             "clearance": 0.05}]), "t")
    cells = 10 * 6 * 5
    kept = cells * router.BYTES_PER_CELL_KEPT * 2  # the two pipes' kept searches (problem.KeptSearches)
    assert router.memory_needed(one) == cells * router.BYTES_PER_CELL
    assert router.memory_needed(same) == cells * router.BYTES_PER_CELL + kept
    assert router.memory_needed(two) == cells * (router.BYTES_PER_CELL + router.BYTES_PER_CELL_PER_FOOTPRINT
                                                 + router.BYTES_PER_CELL_THICK) + kept
    monkeypatch.setattr(router, "workers", lambda: 2)  # two searches at once, for two pipes
    assert router.memory_needed(one) == cells * router.BYTES_PER_CELL
    assert router.memory_needed(same) == cells * 2 * router.BYTES_PER_CELL + kept
    big = scene_from_dict(tiny_scene(room=[40.0, 20.0, 10.0], pipes=[
        {"id": f"p{i}", "start": [0, 1.0 + i, 5.0], "end": [40.0, 1.0 + i, 5.0]} for i in range(10)]), "t")
    assert router.memory_needed(big) - 400 * 200 * 100 * 2 * router.BYTES_PER_CELL == KEEP_BYTES  # capped


@pytest.mark.parametrize("pipe, field, message", [
    ({"diameter": 1e308}, "diameter", "1e+308 m with 0 m clearance does not fit the room at its start port: it "
                                      "needs 1e+308 m across, the room is 0.6 m along y"),
    ({"clearance": 1e308}, "clearance", "0.1 m with 1e+308 m clearance does not fit the room at its start port: "
                                        "it needs more than 1e308 m across, the room is 0.6 m along y"),
    ({"diameter": 50.0}, "diameter", "50 m with 0 m clearance does not fit the room at its start port: it needs "
                                     "50.0 m across, the room is 0.6 m along y"),
    ({"diameter": 0.4, "clearance": 0.1, "start": [0.0, 0.25, 0.25], "end": [1.0, 0.25, 0.25]}, "clearance",
     "0.4 m with 0.1 m clearance does not fit the room at its "
                                                       "start port: it needs 0.7 m across, the room is 0.6 m along "
                                                       "y"),  # alone (0.5 m across) it would fit
    # Narrower than the room: it fits across, but not centred on the port's cell.
    ({"diameter": 0.5, "start": [0.0, 0.15, 0.25]}, "diameter", "0.5 m with 0 m clearance does not fit the room at "
                                                                "its start port: along y it reaches 0.25 m below and "
                                                                "0.25 m above the port's centre line, which is 0.15 m "
                                                                "and 0.45 m from the walls"),
    # As wide as the room: the body, centred on a cell, takes a cell more than the room has.
    ({"diameter": 0.6, "start": [0.0, 0.35, 0.25]}, "diameter", "0.6 m with 0 m clearance does not fit the room at "
                                                                "its start port: it needs 0.7 m across, the room is "
                                                                "0.6 m along y"),
])
def test_a_pipe_that_cannot_fit_the_room_is_a_clear_error(cli, write_yaml, pipe, field, message):
    doc = tiny_scene(obstacles=[])
    doc["pipes"][0].update(pipe)
    p = write_yaml(doc)
    t = time.perf_counter()
    r = cli("route", p)
    assert time.perf_counter() - t < 5
    assert r.exit_code == 1
    assert r.stderr == f"Error: {p}: pipes[0].{field}: {message}\n"


def test_huge_coordinates_and_slopes_are_errors_not_overflows(cli, write_yaml):
    doc = tiny_scene(obstacles=[{"kind": "column", "min": [0, 0, 0], "max": [1e308, 0.1, 0.1]}])
    doc["pipes"][0]["end"] = [1.0, 1e308, 0.25]
    p = write_yaml(doc)
    r = cli("route", p)
    assert r.exit_code == 1
    assert r.stderr == (f"Error: {p}: obstacles[0]: box (0.0, 0.0, 0.0)-(1e+308, 0.1, 0.1) extends outside the room "
                        f"(1.0 x 0.6 x 0.5 m)\n"
                        f"Error: {p}: pipes[0].end: (1.0, 1e+308, 0.25) is outside the room (1.0 x 0.6 x 0.5 m) by more than half a cell (0.05 m)\n")
    doc = tiny_scene()
    doc["pipes"][0].update(system="drainage", min_slope=1e-300)
    p = write_yaml(doc)
    r = cli("route", p)
    assert r.stderr == f"Error: {p}: pipes[0].min_slope: 1e-300 must be from 0.0001 to 1\n" and r.exit_code == 1


def _scenes(tmp_path: Path, n: int, pipes: int) -> list[str]:
    out = tmp_path / "scenes"
    subprocess.run([*PIPETOOL, "gen", "--n", str(n), "--seed", "3", "--pipes", str(pipes), "--out", str(out)],
                   check=True, capture_output=True)
    return sorted(glob.glob(str(out / "*.yaml")))


def _children(pid: int) -> list[int]:
    r = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True)
    return [int(x) for x in r.stdout.split()]


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def _start_jobs(tmp_path: Path, scenes: list[str]):
    out = tmp_path / "layouts"
    # Ctrl-C as a terminal delivers it: the child starts with SIGINT at its default, whatever this test process
    # has (a process that starts with SIGINT ignored keeps ignoring it, as nohup relies on; a CI worker of the
    # suite was found so, and the route then ran to its end).
    p = subprocess.Popen([*PIPETOOL, "route", *scenes, "--jobs", "2", "--out", str(out)], stderr=subprocess.PIPE,
                         text=True, start_new_session=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 180  # a loaded machine (a CI run beside other work) took over 60 s for the first
    while time.time() < deadline and not (out.exists() and any(out.iterdir()) and len(_children(p.pid)) >= 2):
        time.sleep(0.1)
    workers = _children(p.pid)
    assert len(workers) >= 2 and p.poll() is None, "the run ended before the test could stop it"
    assert out.exists() and any(out.iterdir()), "no layout written in 180 s"
    return p, workers, out


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_kill_9_of_route_jobs_takes_its_workers_with_it(tmp_path):
    scenes = _scenes(tmp_path, 30, 10)
    p, workers, out = _start_jobs(tmp_path, scenes)
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    deadline = time.time() + 5
    while time.time() < deadline and any(_alive(w) for w in workers):
        time.sleep(0.05)
    assert not any(_alive(w) for w in workers)
    written = sorted(os.listdir(out))
    time.sleep(1.0)
    assert sorted(os.listdir(out)) == written  # nobody writes after the parent is gone
    assert len(written) < len(scenes) and not [f for f in written if f.startswith(".")]
    for f in written:
        yaml.safe_load((out / f).read_text())  # every layout written is whole


def _descendants(pid: int) -> set[int]:
    found, stack = set(), [pid]
    while stack:
        for c in _children(stack.pop()):
            found.add(c)
            stack.append(c)
    return found


def _comm(pid: int) -> str:
    try:
        with open(f"/proc/{pid}/cmdline") as f:
            return f.read().replace("\0", " ")
    except OSError:
        return ""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_kill_9_of_a_process_takes_what_it_started_after_its_reaper_with_it():
    """workers.start_reaper: a grandchild orphaned while its parent lives (as a raylet's agents are once the
    raylet goes) is killed once the parent is killed with -9; a child started before the reaper is not."""
    script = ("import subprocess, sys, time\n"
              "before = subprocess.Popen(['sleep', '60'])\n"
              "from pipetool.workers import start_reaper\n"
              "keep = start_reaper()\n"
              "time.sleep(0.5)\n"
              "orphan = subprocess.Popen(['sh', '-c', 'sleep 60 & echo $!; sleep 1'], stdout=subprocess.PIPE, text=True)\n"
              "print(before.pid, orphan.stdout.readline().strip(), flush=True)\n"
              "time.sleep(60)\n")
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    before, orphan = map(int, p.stdout.readline().split())
    time.sleep(2.0)  # the reaper notes what runs every 0.5 s; the shell between exits after 1 s
    assert _alive(orphan) and orphan not in _descendants(p.pid)  # reparented: only the reaper still knows it
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    deadline = time.time() + 5
    while time.time() < deadline and _alive(orphan):
        time.sleep(0.05)
    assert not _alive(orphan) and _alive(before)
    os.kill(before, signal.SIGKILL)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_a_reaper_stood_down_kills_nothing_and_a_forked_child_does_not_hide_its_parents_death():
    """After a clean shutdown (stop_reaper without kill) what the process started stays; and a child it forked
    (which inherits the pipe's end unless it is closed at fork) does not keep its reaper from seeing it die."""
    script = ("import os, subprocess, sys, time\n"
              "from pipetool.workers import start_reaper, stop_reaper\n"
              "h = start_reaper()\n"
              "time.sleep(0.5)\n"
              "stays = subprocess.Popen(['sleep', '60'])\n"
              "time.sleep(1.0)\n"
              "stop_reaper(h, kill=False)\n"
              "h = start_reaper()\n"
              "if os.fork() == 0:\n"
              "    time.sleep(60)\n"
              "    os._exit(0)\n"
              "time.sleep(1.0)\n"
              "print(stays.pid, flush=True)\n"
              "time.sleep(60)\n")
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    stays = int(p.stdout.readline())
    forked = [c for c in _children(p.pid) if c != stays and "reap(" not in _comm(c)]
    assert len(forked) == 1, [_comm(c) for c in _children(p.pid)]
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    deadline = time.time() + 5
    while time.time() < deadline and _alive(forked[0]):
        time.sleep(0.05)
    assert not _alive(forked[0])  # the second reaper saw its parent die, though the forked child lived
    assert _alive(stays)  # the first one, stood down, killed nothing
    os.kill(stays, signal.SIGKILL)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_kill_9_of_a_ray_driver_leaves_no_ray_process(tmp_path):
    """route --backend ray with no --address starts a Ray instance of its own; kill -9 of it (the driver) takes
    every process of that instance with it, its raylet's dashboard and runtime-env agents included."""
    pytest.importorskip("ray", reason="Ray is not installed (make installs pipetool[ray])")
    scenes = _scenes(tmp_path, 40, 10)
    p = subprocess.Popen([*PIPETOOL, "route", *scenes, "--backend", "ray", "--out", str(tmp_path / "l")],
                         stderr=subprocess.DEVNULL, start_new_session=True)
    deadline, ray_procs = time.time() + 120, set()
    while time.time() < deadline and p.poll() is None:
        ray_procs |= {c for c in _descendants(p.pid) if "reap(" not in _comm(c)}
        if any("RuntimeEnvAgent" in _comm(c) for c in ray_procs) and any("pipetool-route" in _comm(c)
                                                                          for c in ray_procs):
            break
        time.sleep(0.2)
    assert p.poll() is None, "the run ended before the test could stop it"
    assert any("DashboardAgent" in _comm(c) for c in ray_procs), [_comm(c)[:60] for c in ray_procs]
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    deadline = time.time() + 10
    while time.time() < deadline and any(_alive(c) for c in ray_procs):
        time.sleep(0.1)
    assert not [_comm(c)[:80] for c in ray_procs if _alive(c)]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_ctrl_c_stops_route_jobs_cleanly(tmp_path):
    scenes = _scenes(tmp_path, 30, 10)
    p, workers, out = _start_jobs(tmp_path, scenes)
    os.killpg(p.pid, signal.SIGINT)  # what the terminal does: the whole process group
    assert p.wait(timeout=10) == 130
    err = p.stderr.read()
    assert err.endswith("interrupted (outputs already written are whole; the one in progress was not written)\n")
    assert "Traceback" not in err
    time.sleep(0.2)
    assert not any(_alive(w) for w in workers)
    assert not [f for f in os.listdir(out) if f.startswith(".")]


_LONG_SEARCH = """
import sys
import numba
from pipetool import batch, cli

@numba.njit(nogil=True)
def search(n):  # a kernel that holds its thread for minutes, as a storey's search holds it for seconds
    x = 0
    for i in range(n):
        x = (x * 31 + i) % 1000003
    return x

def route_files(*args, **kwargs):
    sys.stderr.write("searching\\n")
    sys.stderr.flush()
    search(10 ** 12)

batch.route_files = route_files
sys.argv = ["pipetool", "route", sys.argv[1], "--out", sys.argv[2]]
cli.run()
"""


def _ctrl_c(p: subprocess.Popen) -> tuple[int, str]:
    """Ctrl-C as a terminal sends it (to the process group); the exit code and what was left on stderr."""
    os.killpg(p.pid, signal.SIGINT)
    try:
        code = p.wait(timeout=20)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
    return code, p.stderr.read()


def test_ctrl_c_stops_a_route_inside_a_long_search_at_once(tmp_path):
    # Python handles Ctrl-C in the main thread between bytecodes; a search kernel called there would hold it
    # until the search ends. The route runs in a worker thread and the main thread only waits, so it stops now.
    scene = tmp_path / "x.yaml"
    scene.write_text(yaml.safe_dump(tiny_scene()))
    out = tmp_path / "x.layout.yaml"
    out.write_text("the previous layout\n")
    p = subprocess.Popen([sys.executable, "-c", _LONG_SEARCH, str(scene), str(out)], stderr=subprocess.PIPE,
                         text=True, start_new_session=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert p.stderr.readline() == "searching\n"
    time.sleep(1.0)  # into the kernel (its compile included)
    t = time.perf_counter()
    code, err = _ctrl_c(p)
    waited = time.perf_counter() - t
    assert code == 130, err
    assert waited < 10  # the kernel runs for minutes: stopping at all shows the signal was seen
    assert err == "interrupted (outputs already written are whole; the one in progress was not written)\n"
    assert out.read_text() == "the previous layout\n"
    assert [f.name for f in tmp_path.iterdir() if f.name.startswith(".")] == []


def test_ctrl_c_stops_training_at_once_and_writes_no_model(tmp_path):
    """Ctrl-C during `pipetool train` (torch loaded, the warm start under way): one line, exit 130, no model or temporary
    file, and the process gone at once: it skips the interpreter's shutdown, which took over a second with
    torch (1.0-1.5 s measured before; 0.07-0.13 s after, on this 2-core machine)."""
    out = tmp_path / "m.zip"
    p = subprocess.Popen([*PIPETOOL, "train", "--timesteps", "100000", "--bc-rooms", "2", "--dagger-rounds", "0",
                          "--eval-rooms", "1", "--eval-every", "100000", "--out", str(out)], stderr=subprocess.PIPE,
                         text=True, start_new_session=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    lines = []
    while not any(line.startswith("warm start") for line in lines[-1:]) and p.poll() is None:
        lines.append(p.stderr.readline())
    assert p.poll() is None, lines
    time.sleep(0.5)  # into behaviour cloning and the evaluation, torch loaded
    code, err = _ctrl_c(p)
    assert code == 130, err
    assert err.strip().endswith("interrupted (outputs already written are whole; the one in progress was not written)")
    assert "Traceback" not in err and not out.exists()
    assert not [f for f in tmp_path.iterdir() if f.name.startswith(".") or f.name.endswith(".tmp")]


def _mount_tmpfs(path: Path, options: str) -> bool:
    path.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(path)], capture_output=True)
    return r.returncode == 0


@pytest.fixture
def mounts(tmp_path):
    made = []

    def mount(name: str, options: str) -> Path:
        p = tmp_path / name
        if os.geteuid() != 0 or not _mount_tmpfs(p, options):
            pytest.skip("needs root and tmpfs mounts")
        made.append(p)
        return p

    yield mount
    for p in made:
        subprocess.run(["umount", str(p)], capture_output=True)


def test_export_to_a_read_only_folder_or_a_full_disk(cli, write_yaml, tmp_path, mounts):
    scene = write_yaml(tiny_scene())
    lay = tmp_path / "a.layout.yaml"
    assert cli("route", scene, "--out", lay).exit_code == 0
    ro, full = mounts("ro", "ro,size=64k"), mounts("full", "size=8k")
    r = cli("export", lay, "--ifc", ro / "x.ifc")
    assert r.exit_code == 1 and r.stderr == f"Error: {ro}/x.ifc: cannot write: Read-only file system\n"
    r = cli("export", lay, "--ifc", full / "x.ifc")
    assert r.exit_code == 1 and r.stderr == f"Error: {full}/x.ifc: cannot write: No space left on device\n"
    assert os.listdir(full) == []  # no temp file left behind
    (full / "x.ifc").write_text("the previous export\n")
    r = cli("export", lay, "--ifc", full / "x.ifc")
    assert r.exit_code == 1 and (full / "x.ifc").read_text() == "the previous export\n"
    assert os.listdir(full) == ["x.ifc"]
    with open(full / "filler", "wb", buffering=0) as f:  # fill the disk to the last byte
        try:
            while True:
                f.write(b"x" * 512)
        except OSError:
            pass
    r = cli("route", scene, "--out", full / "l.layout.yaml")
    assert r.exit_code == 1 and r.stderr == f"Error: {full}/l.layout.yaml: cannot write: No space left on device\n"
    assert sorted(os.listdir(full)) == ["filler", "x.ifc"]  # no layout, no temp file


def test_export_errors_without_mounts(cli, write_yaml, tmp_path):
    scene = write_yaml(tiny_scene())
    lay = tmp_path / "a.layout.yaml"
    assert cli("route", scene, "--out", lay).exit_code == 0
    blocker = tmp_path / "file"
    blocker.write_text("x")
    r = cli("export", lay, "--ifc", blocker / "x.ifc")
    assert r.exit_code == 1 and r.stderr == f"Error: {blocker}/x.ifc: cannot write: {blocker} is not a folder\n"


ESC = "\x1b[2J\x1b]0;owned\x07"


def test_escape_sequences_in_names_are_shown_escaped(cli, write_yaml, tmp_path):
    doc = tiny_scene(name=f"room{ESC}")
    doc["pipes"][0]["id"] = f"p{ESC}"
    doc["pipes"].append({"id": "[bold red]markup[/]", "start": [0.0, 0.45, 0.25], "end": [1.0, 0.45, 0.25]})
    p = write_yaml(doc)
    out = tmp_path / "l.yaml"
    r = cli("route", p, "--out", out)
    assert r.exit_code == 0
    assert "\x1b" not in r.stderr and "\x07" not in r.stderr
    assert "room\\x1b[2J\\x1b]0;owned\\x07: pipe p\\x1b[2J\\x1b]0;owned\\x07: 13 cells" in r.stderr
    for args in ((), ("--csv",), ("--json",)):
        r = cli("score", out, *args)
        assert r.exit_code == 0
        assert "\x1b" not in r.stdout and "\x07" not in r.stdout, args
    assert "[bold" in cli("score", out).stdout  # shown as text, not taken as rich markup
    assert "p\\x1b[2J\\x1b]0;owned\\x07" in cli("score", out, "--csv").stdout


@pytest.mark.parametrize("prefix", ["../x", "/tmp/abs", "a/b", ".hidden", "", "x\x1b[1m"])
def test_gen_prefix_cannot_leave_the_out_folder(cli, tmp_path, prefix):
    r = cli("gen", "--n", 1, "--out", tmp_path / "s", "--prefix", prefix)
    assert r.exit_code == 2
    assert r.stderr == (f"Error: --prefix: {repr(prefix)} must be a plain file name part: no '/', '\\', '..', "
                        f"control characters or leading '.', so that every file lands in --out\n")
    assert "\x1b" not in r.stderr
    assert not (tmp_path / "s").exists() and not (tmp_path / "x_0000.yaml").exists()


def test_render_refuses_a_layout_that_score_rejects(cli, write_yaml, tmp_path):
    scene = write_yaml(tiny_scene())
    lay = tmp_path / "a.layout.yaml"
    assert cli("route", scene, "--out", lay).exit_code == 0
    doc = yaml.safe_load(lay.read_text())
    doc["routes"][0]["cells"][1] = [5, 1, 2]
    lay.write_text(yaml.safe_dump(doc))
    score = cli("score", lay)
    assert score.exit_code == 1
    r = cli("render", lay, "--out", tmp_path / "x.png")
    assert r.exit_code == 1 and not (tmp_path / "x.png").exists()
    assert "is blocked" in score.stderr
    assert r.stderr == score.stderr + f"Error: {lay}: (render draws only layouts that `pipetool score` accepts)\n"


def test_a_model_of_another_preset_warns(cli, write_yaml, tmp_path):
    from pipetool.rl.solver import SHIPPED_MODELS

    p = write_yaml(tiny_scene())
    r = cli("route", p, "--method", "drl", "--weights", "length", "--out", tmp_path / "a.yaml")
    assert r.exit_code == 0 and "warning" not in r.stderr
    model = SHIPPED_MODELS / "drl-length.zip"
    r = cli("route", p, "--method", "drl", "--weights", "length+elbow", "--model", model, "--out", tmp_path / "b.yaml")
    assert r.exit_code == 0
    assert r.stderr.splitlines()[0] == (f"warning: {model} was trained for --weights length; its routes are scored "
                                        f"with length+elbow, which it did not learn")


def test_ifc_inputs_must_be_regular_files(cli, tmp_path):
    pytest.importorskip("ifcopenshell")
    out = tmp_path / "s.yaml"
    r = cli("import", "/dev/zero", "--storey", "0", "--out", out)
    assert r.exit_code == 1 and not out.exists()
    assert r.stderr == "Error: /dev/zero: is not a regular file (a device, pipe or socket), expected an IFC file\n"
    r = cli("import", tmp_path, "--storey", "0", "--out", out)
    assert r.stderr == f"Error: {tmp_path}: is a directory, expected an IFC file\n" and r.exit_code == 1


def test_outputs_never_replace_devices_fifos_or_links(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    fifo = tmp_path / "out.yaml"
    os.mkfifo(fifo)
    r = cli("route", p, "--out", fifo)
    assert r.exit_code == 1
    assert r.stderr == (f"Error: {fifo}: cannot write: it is not a regular file (a device, pipe or socket), and "
                        f"pipetool replaces only regular files\n")
    assert os.path.exists(fifo) and not os.path.isfile(fifo)  # still a FIFO
    target = tmp_path / "real.layout.yaml"
    target.write_text("old\n")
    link = tmp_path / "link.layout.yaml"
    link.symlink_to(target)
    assert cli("route", p, "--out", link).exit_code == 0
    assert link.is_symlink() and target.read_text().startswith("format: pipetool/layout-1")


def test_numbers_python_cannot_read_and_long_names_are_one_line_errors(cli, write_yaml, tmp_path):
    doc = tiny_scene()
    p = write_yaml(yaml.safe_dump(doc).replace("diameter: 0.1", "priority: " + "9" * 5000))
    r = cli("route", p)
    assert r.exit_code == 1 and len(r.stderr.splitlines()) == 1
    assert r.stderr.startswith(f"Error: {p}: malformed YAML: a value pipetool cannot read ('Exceeds the limit")
    scene = write_yaml(tiny_scene())
    lay = tmp_path / "a.layout.yaml"
    assert cli("route", scene, "--out", lay).exit_code == 0
    doc = yaml.safe_load(lay.read_text())
    doc["scene"] = "x" * 300
    lay.write_text(yaml.safe_dump(doc))
    for cmd in (("score", lay), ("export", lay, "--ifc", tmp_path / "x.ifc"), ("render", lay, "--out",
                                                                                 tmp_path / "x.png")):
        r = cli(*cmd)
        assert r.exit_code == 1, cmd
        assert re.fullmatch(rf"Error: {re.escape(str(lay))}: scene: 'x+\.\.\.x+' not found \(looked beside the "
                            rf"layout and in the working directory\); give the scene file with --scene\n",
                            r.stderr), cmd
        assert len(r.stderr) < len(str(lay)) + 200, cmd


def test_newlines_and_bidi_controls_cannot_forge_output_lines(cli, write_yaml, tmp_path):
    doc = tiny_scene(name="room\u202eevil")
    doc["pipes"][0]["id"] = "p1\nrouted 9/9 pipe(s) forged"
    p = write_yaml(doc)
    r = cli("route", p, "--out", tmp_path / "l.yaml")
    assert r.exit_code == 0
    assert not any(line.startswith("routed 9/9") for line in r.stderr.splitlines())
    assert "room\\u202eevil: pipe p1\\x0arouted 9/9 pipe(s) forged: 13 cells" in r.stderr
    r = cli("route", f"{tmp_path}/no\nrouted 1/1 pipe(s)")
    assert r.exit_code == 1 and r.stderr == f"Error: {tmp_path}/no\\nrouted 1/1 pipe(s): no such file\n"


def test_a_cell_larger_than_the_room_and_wild_options_are_refused(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene(cell=1e10, obstacles=[], pipes=[]))
    r = cli("route", p)
    assert r.exit_code == 1
    assert r.stderr.splitlines()[0] == f"Error: {p}: room[0]: 1 is less than one cell of 1e+10 m"
    assert cli("gen", "--n", 1, "--seed", -5, "--out", tmp_path / "s").exit_code == 2
    assert cli("gen", "--n", 1, "--ducts", 10**13, "--out", tmp_path / "s").exit_code == 2
    r = cli("train", "--net", "99999999999999", "--out", tmp_path / "m.zip")
    assert r.exit_code == 2 and r.stderr == ("Error: --net: '99999999999999' is not a list of up to 16 widths from 1 "
                                             "to 4096 such as 256,256, or 'paper'\n")
    r = cli("train", "--elbow-reward", "inf", "--out", tmp_path / "m.zip")
    assert r.exit_code == 2 and r.stderr == "Error: --elbow-reward: inf must be from -1000 to 0 (a penalty)\n"
    assert cli("train", "--seed", 2**40, "--out", tmp_path / "m.zip").exit_code == 2
    assert not (tmp_path / "s").exists() and not (tmp_path / "m.zip").exists()


def test_import_options_that_would_overflow_are_refused(cli, tmp_path):
    r = cli("import", tmp_path / "m.ifc", "--storey", "0", "--out", tmp_path / "s.yaml", "--cell", "1e-300")
    assert r.exit_code == 2 and r.stderr == "Error: --cell: 1e-300 must be from 0.005 to 10 metres\n"


def test_ports_in_model_units_stay_plain_numbers_and_non_finite_ones_are_left_for_validation():
    import numpy as np

    from pipetool.ifc.storey import _place_pipes

    docs = _place_pipes([{"id": "a", "start": [float("nan"), 1.0, 2.0], "end": [1.0e308, 0.0, 0.0]},
                         {"id": "b", "start": [1000.0, 2000.0, 0.0], "end": [0, 0, 0]}], "model", 0.001,
                        np.array([0.5, 0.25, 0.0]))
    assert docs[0]["start"][1:] == [1.0, 2.0] and docs[0]["start"][0] != docs[0]["start"][0]  # NaN, as given
    assert docs[0]["end"] == [1.0e305, -0.25, 0.0]  # in scene metres; the scene says it is outside the room
    assert docs[1]["start"] == [0.5, 1.75, 0.0]
    assert all(type(x) is float for d in docs for k in ("start", "end") for x in d[k])


def test_a_nul_in_a_scenes_name_is_escaped_in_the_views_title(cli, write_yaml, tmp_path):
    scene = write_yaml(tiny_scene(name="a\x00b<i>"))
    out = tmp_path / "v.html"
    r = cli("render", scene, "--out", out)
    assert r.exit_code == 0, r.output
    page = out.read_bytes()
    assert b"\x00" not in page and b"<title>a\\x00b&lt;i&gt;" in page


def test_export_bom_and_render_refuse_a_tampered_network_before_writing(cli, write_yaml, tmp_path):
    """A network whose branches were edited (a skipped cell, a negative `to`) is refused as score refuses it, and
    no IFC is left behind."""
    doc = tiny_scene(room=[1.0, 0.6, 0.5], obstacles=[])
    doc["pipes"] = [{"id": "n1", "start": [0.0, 0.35, 0.25], "ends": [[1.0, 0.35, 0.25], [0.5, 0.6, 0.25]]}]
    out = tmp_path / "n.layout.yaml"
    assert cli("route", write_yaml(doc), "--out", out).exit_code == 0
    good = yaml.safe_load(out.read_text())
    for name, edit in (("skip", lambda b: b[0]["cells"].pop(1)), ("negative", lambda b: b[1].__setitem__("to", -1))):
        bad = yaml.safe_load(out.read_text())
        edit(bad["routes"][0]["branches"])
        f = tmp_path / f"{name}.layout.yaml"
        f.write_text(yaml.safe_dump(bad))
        assert cli("score", f).exit_code == 1, name
        for args in (["export", f, "--ifc", tmp_path / f"{name}.ifc"], ["bom", f],
                     ["render", f, "--out", tmp_path / f"{name}.glb"]):
            r = cli(*args)
            assert r.exit_code == 1 and r.stderr.startswith(f"Error: {f}: "), (name, args, r.output)
        assert not (tmp_path / f"{name}.ifc").exists() and not (tmp_path / f"{name}.glb").exists()
    assert good["routes"][0]["status"] == "routed"


def test_route_into_a_folder_never_writes_through_a_link_out_of_it(cli, write_yaml, tmp_path):
    """A layout-named link planted in --out that points elsewhere: refused (local and Ray share the check, and
    --resume too), and what it points to is untouched."""
    a, b = write_yaml(tiny_scene(), "a.yaml"), write_yaml(tiny_scene(), "b.yaml")
    out, victim = tmp_path / "out", tmp_path / "victim.txt"
    out.mkdir()
    victim.write_text("keep me\n")
    (out / "b.layout.yaml").symlink_to(victim)
    for extra in ([], ["--resume"]):
        r = cli("route", a, b, "--out", out, *extra)
        assert r.exit_code == 1 and r.stderr == (f"Error: {out / 'b.layout.yaml'}: is a link to {victim}, outside "
                                                 f"{out}; pipetool writes layouts only inside the output folder "
                                                 f"(remove the link)\n"), r.output
    assert victim.read_text() == "keep me\n" and not (out / "a.layout.yaml").exists()
