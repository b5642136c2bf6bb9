"""--backend ray on a real two-node Ray cluster (the session fixture ray_cluster): route, score and gen give
what the local run gives, a node that dies mid-run loses nothing, --resume skips what is done."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

pytestmark = pytest.mark.xdist_group("ray")
ray = pytest.importorskip("ray", reason="Ray is not installed (make installs pipetool[ray])")


def _untimed(path: Path) -> dict:
    """A layout without its time fields (the only thing that may differ between two runs), its scene resolved
    (each layout names it relative to itself)."""
    doc = yaml.safe_load(path.read_text())
    for r in doc["routes"]:
        (r.get("metrics") or {}).pop("time_s", None)
    doc["scene"] = str((path.parent / doc["scene"]).resolve())
    return doc


@pytest.fixture(scope="module")
def scenes(tmp_path_factory, cli):
    folder = tmp_path_factory.mktemp("scenes")
    r = cli("gen", "--n", 20, "--seed", 16, "--out", folder)
    assert r.exit_code == 0, r.output
    return sorted(folder.glob("*.yaml"))


@pytest.fixture(scope="module")
def cli():
    from conftest import Run

    return Run()


@pytest.fixture(scope="module")
def local_layouts(scenes, tmp_path_factory, cli):
    out = tmp_path_factory.mktemp("local")
    r = cli("route", *scenes, "--method", "astar", "--out", out)
    assert r.exit_code == 0, r.output
    return out


def _same(a: Path, b: Path, scenes) -> None:
    for s in scenes:
        name = s.stem + ".layout.yaml"
        assert _untimed(a / name) == _untimed(b / name), name


def test_route_on_two_nodes_matches_the_local_run(ray_cluster, scenes, local_layouts, tmp_path, cli):
    out = tmp_path / "ray"
    r = cli("route", *scenes, "--method", "astar", "--out", out, "--backend", "ray", "--address", ray_cluster.address)
    assert r.exit_code == 0, r.output
    assert "routed 20/20 pipe(s) in 20 scene(s)" in r.output
    _same(local_layouts, out, scenes)
    assert not list(out.glob(".*")), "no temp file left behind"


def _route_and_kill_a_node(ray_cluster, scenes, out: Path, capfd):
    """Route 60 scenes on the cluster with a third node, and remove that node (its raylet and workers killed)
    once routes have come back from it. Returns what Ray printed, the run's state and results, the inputs and
    targets, and the removed node's id."""
    from pipetool.cluster import route_files_ray
    from pipetool.methods import make_solver
    from pipetool.objective import PRESETS
    from ray.util.scheduling_strategies import NodeAffinitySchedulingStrategy

    extra = ray_cluster.add_node(num_cpus=1, node_ip_address="127.0.0.1")
    ray_cluster.wait_for_nodes()
    doomed = extra.node_id

    @ray.remote(num_cpus=1)
    def warm():  # start the node's worker and its imports, so that it takes tasks from the first
        import pipetool.batch  # noqa: F401
        import pipetool.router  # noqa: F401

        return ray.get_runtime_context().get_node_id()

    there = warm.options(scheduling_strategy=NodeAffinitySchedulingStrategy(doomed, soft=False)).remote()
    assert ray.get(there, timeout=60) == doomed
    names = [str(s) for s in scenes] * 3  # 60 tasks, so that many are in flight when the node goes
    targets = [str(out / f"{i:02d}_{Path(s).stem}.layout.yaml") for i, s in enumerate(names)]
    out.mkdir()
    state = {"done": 0, "there": 0, "removed_at": None}

    def on_result(r):
        state["done"] += 1
        state["there"] += r.node == doomed
        if state["removed_at"] is None and state["there"] >= 2 and state["done"] >= 6:
            state["removed_at"] = state["done"]
            ray_cluster.remove_node(extra)

    capfd.readouterr()
    results = route_files_ray(names, make_solver("astar"), PRESETS["length+elbow+install"], targets,
                              ray_cluster.address, on_result=on_result)
    return capfd.readouterr(), state, results, names, targets, doomed


def test_a_node_killed_mid_run_loses_nothing(ray_cluster, scenes, local_layouts, tmp_path, capfd):
    """A third node joins; once routes have come back from it, it is removed (its raylet and workers killed)
    with routes still in flight there. Ray re-runs them on the other nodes (and says so): all 60 layouts are
    written, whole and equal to the local run's. A paper room's route takes milliseconds, so the node can
    happen to be between two routes when it goes: then a fresh node is tried, up to three in all."""
    for attempt in range(3):
        out = tmp_path / f"ray{attempt}"
        said, state, results, names, targets, doomed = _route_and_kill_a_node(ray_cluster, scenes, out, capfd)
        assert state["removed_at"] is not None and state["removed_at"] < len(names) - 10, state
        assert all(r.error is None for r in results), [r.error for r in results if r.error]
        for i, s in enumerate(names):
            assert _untimed(Path(targets[i])) == _untimed(local_layouts / (Path(s).stem + ".layout.yaml"))
        assert {p.name for p in out.iterdir()} == {Path(t).name for t in targets}
        assert not any(n["NodeID"] == doomed and n["Alive"] for n in ray.nodes())
        if "will be retried" in said.out + said.err:
            break
    assert "will be retried" in said.out + said.err, "no route was re-run: the node had none in flight"
    ran_there = sum(r.node == doomed for r in results)
    assert ran_there >= 1, "no task ran on the node before it was removed: the test proved nothing"


def test_resume_skips_what_is_up_to_date(ray_cluster, scenes, local_layouts, tmp_path, cli):
    import shutil

    out = tmp_path / "resume"
    shutil.copytree(local_layouts, out)
    (out / (scenes[3].stem + ".layout.yaml")).unlink()  # one missing
    stale = out / (scenes[5].stem + ".layout.yaml")
    doc = yaml.safe_load(stale.read_text())
    doc["scene_sha256"] = "0" * 64  # routed on another version of the scene
    stale.write_text(yaml.safe_dump(doc))
    (out / (scenes[7].stem + ".layout.yaml")).write_text("format: pipetool/layout-1\nroutes: [\n")  # half-written
    before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    r = cli("route", *scenes, "--method", "astar", "--out", out, "--backend", "ray", "--address",
            ray_cluster.address, "--resume")
    assert r.exit_code == 0, r.output
    assert "17 of 20 layout(s) already up to date" in r.output
    redone = {p.name for p in out.iterdir() if before.get(p.name) != p.stat().st_mtime_ns}
    assert redone == {scenes[i].stem + ".layout.yaml" for i in (3, 5, 7)}
    _same(local_layouts, out, scenes)
    # Another method is not up to date.
    r = cli("route", *scenes[:2], "--method", "dijkstra", "--out", out, "--resume")
    assert r.exit_code == 0 and "already up to date" not in r.output


def test_failed_pipes_and_bad_files_keep_their_exit_codes(ray_cluster, scenes, tmp_path, cli):
    from conftest import tiny_scene

    bad = tmp_path / "bad.yaml"
    bad.write_text("format: pipetool/scene-1\nroom: [1, 2\n")
    walled = tiny_scene(obstacles=[{"kind": "wall", "min": [0.3, 0.0, 0.0], "max": [0.5, 0.6, 0.5]}])
    blocked = tmp_path / "blocked.yaml"
    blocked.write_text(yaml.safe_dump(walled, sort_keys=False))
    out = tmp_path / "out"
    args = ("--method", "astar", "--out", out, "--backend", "ray", "--address", ray_cluster.address)
    r = cli("route", blocked, scenes[0], *args)
    assert r.exit_code == 3, r.output
    assert (out / "blocked.layout.yaml").exists()
    assert yaml.safe_load((out / "blocked.layout.yaml").read_text())["routes"][0]["status"] == "failed"
    r = cli("route", bad, scenes[0], *args)
    assert r.exit_code == 1 and "bad.yaml" in r.output
    assert (out / (scenes[0].stem + ".layout.yaml")).exists()


def test_score_and_gen_match_the_local_run(ray_cluster, scenes, local_layouts, tmp_path, cli):
    layouts = sorted(local_layouts.glob("*.layout.yaml"))
    here = cli("score", *layouts, "--json")
    there = cli("score", *layouts, "--json", "--backend", "ray", "--address", ray_cluster.address)
    assert here.exit_code == there.exit_code == 0, there.output
    assert json.loads(there.stdout) == json.loads(here.stdout)
    # Bad input is refused by both with the same one-line error: a tampered route, a scene changed since it was
    # routed, a scene that no longer parses (errors raised in the workers come back whole).
    import shutil

    doc = yaml.safe_load(layouts[0].read_text())
    doc["routes"][0]["cells"][1][2] += 1
    broken = tmp_path / "broken.layout.yaml"
    broken.write_text(yaml.safe_dump(doc))
    scene = tmp_path / "moved.yaml"
    shutil.copy(doc["scene"], scene)
    doc = yaml.safe_load(layouts[1].read_text())
    doc["scene"] = str(scene)
    changed = tmp_path / "changed.layout.yaml"
    changed.write_text(yaml.safe_dump(doc))
    for case, edit in (("tampered", None), ("changed", "\n# edited\n"), ("unparsable", "pipes: [\n")):
        if edit:
            scene.write_text(scene.read_text() + edit)
        target = broken if case == "tampered" else changed
        here = cli("score", target, layouts[2], "--json")
        there = cli("score", target, layouts[2], "--json", "--backend", "ray", "--address", ray_cluster.address)
        assert here.exit_code == there.exit_code == 1, (case, there.output)
        errors = lambda r: [line for line in r.output.splitlines() if line.startswith("Error:")]  # noqa: E731
        assert errors(there) == errors(here) and errors(here), (case, there.output)
        assert "Traceback" not in there.output and "Ray" not in there.output, case
    g1, g2 = tmp_path / "g1", tmp_path / "g2"
    assert cli("gen", "--n", 30, "--seed", 5, "--out", g1).exit_code == 0
    r = cli("gen", "--n", 30, "--seed", 5, "--out", g2, "--backend", "ray", "--address", ray_cluster.address)
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in g1.iterdir()) == sorted(p.name for p in g2.iterdir())
    assert all((g1 / p.name).read_bytes() == p.read_bytes() for p in g2.iterdir())


def test_usage_errors(cli, tmp_path, scenes):
    r = cli("route", scenes[0], "--out", tmp_path / "x", "--backend", "ray", "--jobs", 2)
    assert r.exit_code == 2 and "--jobs: only with --backend local" in r.output
    r = cli("route", scenes[0], "--address", "auto")
    assert r.exit_code == 2 and "--address: only with --backend ray" in r.output
    r = cli("route", scenes[0], "--backend", "spark")
    assert r.exit_code == 2 and "--backend" in r.output
    r = cli("route", scenes[0], "--resume")
    assert r.exit_code == 2 and "--resume: needs --out" in r.output
    for cmd in (("train",), ("score", scenes[0]), ("gen", "--n", 1, "--out", tmp_path / "g")):
        r = cli(*cmd, "--address", "auto")
        assert r.exit_code == 2 and "--address: only with --backend ray" in r.output, cmd


def test_an_address_where_nothing_answers_is_one_line(tmp_path, scenes):
    """A fresh process (this one is connected to the test cluster): a port with nothing behind it."""
    import socket
    import subprocess
    import sys

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    p = subprocess.run([sys.executable, "-m", "pipetool", "route", str(scenes[0]), "--out", str(tmp_path / "o"),
                        "--backend", "ray", "--address", f"127.0.0.1:{port}"], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 1, p.stderr
    assert p.stderr.count("\n") == 1 and "could not connect to a Ray cluster" in p.stderr
    assert f"nothing answers at 127.0.0.1:{port}:" in p.stderr  # the address as given, not Ray's name for it
    assert not (tmp_path / "o").exists()
    for bad in (":", "host:x", "h:0"):  # not HOST:PORT: a usage error, before Ray is imported
        p = subprocess.run([sys.executable, "-m", "pipetool", "route", str(scenes[0]), "--out", str(tmp_path / "o"),
                            "--backend", "ray", "--address", bad], capture_output=True, text=True, timeout=60)
        assert p.returncode == 2 and p.stderr == (f"Error: --address: {bad!r} is not auto or HOST:PORT (a port "
                                                  f"from 1 to 65535)\n")


def _tiny_cfg(**over):
    from dataclasses import replace

    from pipetool.rl.config import TrainConfig

    kw = dict(rooms="paper", bc_rooms=4, dagger_rounds=1, dagger_rooms=2, timesteps=64, n_steps=32, batch_size=32,
              n_epochs=1, n_envs=2, eval_rooms=1, eval_every=64, critic_warmup_rooms=1, checkpoint_every=0)
    return replace(TrainConfig(), **{**kw, **over})


def _weights(model: Path) -> list:
    from pipetool.rl.modelfile import read_model

    layers, biases, head_w, head_b = read_model(model)[1].kernel_weights()
    return [*layers, *biases, head_w, head_b]


def test_train_on_ray_is_the_local_run(ray_cluster, tmp_path):
    """The same seeds give the same model: the warm start's rooms collected by Ray tasks, PPO's two
    environments stepped in Ray actors (rayenv.RayVecEnv), and in this process (DummyVecEnv)."""
    import numpy as np

    from pipetool.rl.train import train

    here = train(_tiny_cfg(), tmp_path / "local.zip", log=lambda line: None)
    there = train(_tiny_cfg(), tmp_path / "ray.zip", log=lambda line: None, backend="ray",
                  address=ray_cluster.address)
    assert here["timesteps"] == there["timesteps"] >= 64
    strip = lambda rows: [{k: v for k, v in r.items() if not k.endswith(("_s", "_ms_median"))} for r in rows]  # noqa: E731
    assert strip(here["evaluations"]) == strip(there["evaluations"])
    a, b = _weights(tmp_path / "local.zip"), _weights(tmp_path / "ray.zip")
    assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b))


def test_variants_train_as_parallel_ray_tasks(ray_cluster, tmp_path):
    """make ablations / compare-training with BACKEND=ray: two variants at once, a third resuming from one of
    them once it is done; the files come back to the driver's folder."""
    from pipetool.rl.modelfile import read_model_metadata
    from pipetool.rl.variants import Variant, train_variants

    lines = []
    variants = {"a": Variant(_tiny_cfg(timesteps=0, dagger_rounds=0)),
                "b": Variant(_tiny_cfg(drop=("angle",), timesteps=0, dagger_rounds=0)),
                "a+ppo": Variant(_tiny_cfg(dagger_rounds=0), resume_from="a")}
    train_variants(variants, tmp_path, "ray", ray_cluster.address, log=lines.append)
    for name in variants:
        for suffix in (".zip", ".yaml", ".log.csv", ".ckpt.zip"):
            assert (tmp_path / f"{name}{suffix}").is_file(), f"{name}{suffix}"
    assert read_model_metadata(tmp_path / "b.zip")["config"]["drop"] == ["angle"]
    resumed = read_model_metadata(tmp_path / "a+ppo.zip")
    assert resumed["timesteps"] >= 64 and resumed["evaluations"][0]["phase"] == "bc"
    assert lines.index("[a+ppo] started as a Ray task") > min(i for i, s in enumerate(lines) if s.startswith("[a] done"))


def test_an_address_where_something_else_answers_is_one_line_at_once(tmp_path, scenes):
    """A server that is not Ray (here: one that answers like a web server, and one that says nothing): refused
    in one line within the probe's few seconds, not after Ray's minutes of retries."""
    import socket
    import subprocess
    import sys
    import threading
    import time

    for reply in (b"HTTP/1.1 400 Bad Request\r\n\r\n", None):
        srv = socket.socket()
        srv.bind(("127.0.0.1", 0))
        srv.listen(1)
        port = srv.getsockname()[1]

        def serve(srv=srv, reply=reply):
            conn, _ = srv.accept()
            conn.recv(64)
            if reply:
                conn.sendall(reply)
            time.sleep(8)
            conn.close()

        threading.Thread(target=serve, daemon=True).start()
        t = time.perf_counter()
        p = subprocess.run([sys.executable, "-m", "pipetool", "route", str(scenes[0]), "--out", str(tmp_path / "o"),
                            "--backend", "ray", "--address", f"127.0.0.1:{port}"], capture_output=True, text=True,
                           timeout=60)
        assert p.returncode == 1 and p.stderr.count("\n") == 1, p.stderr
        assert f"what answers at 127.0.0.1:{port} is not a Ray cluster's head" in p.stderr
        assert time.perf_counter() - t < 30
        srv.close()
