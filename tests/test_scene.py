"""Scene files: the round trip, and an exact one-line message for each kind of bad input."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pipetool.errors import InputError
from pipetool.generate import GenConfig, generate_room
from pipetool.scene import dump_scene, load_scene, scene_from_dict

from conftest import tiny_scene


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), index=st.integers(0, 1000), pipes=st.integers(1, 3),
       clutter=st.integers(0, 2))
def test_save_then_load_is_identity(tmp_path_factory, seed, index, pipes, clutter):
    scene = generate_room(seed, index, GenConfig(pipes=pipes, ducts=clutter, equipment=clutter, partitions=clutter))
    p = tmp_path_factory.mktemp("s") / "x.yaml"
    p.write_text(dump_scene(scene))
    back = load_scene(p)
    assert back == scene
    assert dump_scene(back) == dump_scene(scene)


def problems(doc, path="s.yaml") -> list[str]:
    with pytest.raises(InputError) as e:
        scene_from_dict(doc, path)
    return e.value.problems


def test_defaults_and_extra_obstacle_keys():
    doc = tiny_scene()
    doc.pop("cell")
    doc["obstacles"][0]["role"] = "main"
    s = scene_from_dict(doc)
    assert s.cell == 0.1 and s.shape == (10, 6, 5)
    assert s.obstacles[0].extra == {"role": "main"}
    assert s.pipes[0].diameter == 0.1 and s.pipes[0].system == "other"


@pytest.mark.parametrize("change, expected", [
    (dict(format="pipetool/scene-2"), "format: 'pipetool/scene-2' is not supported (expected 'pipetool/scene-1')"),
    (dict(colour="red"), "colour: unknown key"),
    (dict(room=[1.0, 0.6]), "room: expected three numbers [x, y, z]"),
    (dict(room=[1.0, -0.6, 0.5]), "room[1]: -0.6 must be positive"),
    (dict(room=[1.05, 0.6, 0.5]), "room[0]: 1.05 is not a multiple of cell 0.1"),
    (dict(cell=0), "cell: 0.0 must be a positive number of metres"),
    (dict(supports=["column", "roof"]), "supports[1]: 'roof' is not one of column, beam, wall, slab, duct, pipe, "
                                       "equipment, opening, other, cable_tray, floor, ceiling"),
    (dict(supports=[]), "supports: an empty list; name what pipes may be fixed to, from column, beam, wall, slab, "
                        "duct, pipe, equipment, opening, other, cable_tray, floor, ceiling (default column, beam, wall)"),
    (dict(supports=["beam", "wall", "beam"]), "supports[2]: 'beam' is listed already at supports[0]"),
    (dict(supports="wall"), "supports: input should be a valid list, got 'wall'"),
])
def test_bad_top_level(change, expected):
    assert problems(tiny_scene(**change)) == [expected]


def test_supports_problems_come_with_the_others():
    assert problems(tiny_scene(room=[1.0, -0.6, 0.5], supports=["roof"])) == [
        "supports[0]: 'roof' is not one of column, beam, wall, slab, duct, pipe, equipment, opening, other, cable_tray, floor, ceiling",
        "room[1]: -0.6 must be positive"]
    assert problems(tiny_scene(supports=None)) == [
        "supports: empty; leave the key out for the default (column, beam, wall) or list what pipes may be fixed to"]


def test_supports_default_to_the_papers_and_are_written_out(tmp_path):
    from pipetool.scene import DEFAULT_SUPPORTS, load_scene, save_scene

    old = scene_from_dict(tiny_scene())  # a file from before supports existed
    assert old.supports == DEFAULT_SUPPORTS == ("column", "beam", "wall")
    s = scene_from_dict(tiny_scene(supports=["slab", "ceiling"]))
    assert s.supports == ("slab", "ceiling")
    save_scene(s, tmp_path / "s.yaml")
    assert "supports: [slab, ceiling]\n" in (tmp_path / "s.yaml").read_text()
    assert load_scene(tmp_path / "s.yaml").supports == ("slab", "ceiling")


def test_missing_keys_are_all_reported():
    doc = tiny_scene()
    del doc["name"]
    del doc["pipes"][0]["end"]
    assert problems(doc) == ["name: missing required key", "pipes[0].end: missing required key"]


def test_unknown_pipe_key_and_bad_kind():
    doc = tiny_scene()
    doc["pipes"][0]["colour"] = "red"
    doc["obstacles"][0]["kind"] = "tree"
    assert problems(doc) == [
        "obstacles[0].kind: 'tree' is not one of 'column', 'beam', 'wall', 'slab', 'duct', 'pipe', 'equipment', 'opening', 'other' or 'cable_tray'",
        "pipes[0].colour: unknown key",
    ]


def test_a_misspelt_key_names_the_key_it_was_meant_to_be():
    doc = tiny_scene(stub=True)
    doc["pipes"][0]["diamter"] = doc["pipes"][0].pop("diameter")
    doc["pipes"][0]["systm"] = "water"
    assert problems(doc) == ["pipes[0].diamter: unknown key (did you mean 'diameter'?)",
                             "pipes[0].systm: unknown key (did you mean 'system'?)",
                             "stub: unknown key (did you mean 'stubs'?)"]
    doc = tiny_scene(zzz=1)
    assert problems(doc) == ["zzz: unknown key"]  # nothing close: no guess


def test_obstacle_outside_room():
    doc = tiny_scene(obstacles=[{"kind": "beam", "min": [0.2, 0.0, 0.3], "max": [1.2, 0.2, 0.5]}])
    assert problems(doc) == ["obstacles[0]: box (0.2, 0.0, 0.3)-(1.2, 0.2, 0.5) extends outside the room "
                             "(1.0 x 0.6 x 0.5 m)"]


def test_port_outside_the_room():
    doc = tiny_scene()
    doc["pipes"][0]["end"] = [12.0, 4.0, 3.0]
    assert problems(doc) == ["pipes[0].end: (12.0, 4.0, 3.0) is outside the room (1.0 x 0.6 x 0.5 m) by more than half a cell (0.05 m)"]


def test_port_on_an_edge():
    doc = tiny_scene()
    doc["pipes"][0]["start"] = [0.0, 0.0, 0.25]
    assert problems(doc) == ["pipes[0].start: (0.0, 0.0, 0.25) lies on an edge of the room (faces x=0 and y=0); "
                             "put a port on exactly one face"]


def test_port_inside_an_obstacle():
    doc = tiny_scene()
    doc["pipes"][0]["end"] = [0.5, 0.0, 0.25]
    assert problems(doc) == ["pipes[0].end: (0.5, 0.0, 0.25) is inside obstacles[0] (column)"]


def test_face_port_direction_must_agree():
    doc = tiny_scene()
    doc["pipes"][0]["start_dir"] = "-x"
    assert problems(doc) == ["pipes[0].start_dir: '-x' contradicts the face the port is on (a start there heads '+x')"]


def test_two_ports_in_one_cell_and_duplicate_ids():
    doc = tiny_scene()
    doc["pipes"].append({"id": "p1", "start": [0.0, 0.15, 0.25], "end": [1.0, 0.45, 0.25]})
    assert problems(doc) == ["pipes[1].id: 'p1' is used by pipes[0] too",
                             "pipes[1].start: (0.0, 0.15, 0.25) is in cell [0, 1, 2], which pipes[0].start uses already"]


def test_malformed_yaml_names_line_and_column(write_yaml):
    p = write_yaml("format: pipetool/scene-1\nname: x\nroom: [1, 2\n")
    with pytest.raises(InputError) as e:
        load_scene(p)
    assert str(e.value) == f"{p}: line 4, column 1: malformed YAML: did not find expected ',' or ']'"


def test_missing_file(tmp_path):
    with pytest.raises(InputError) as e:
        load_scene(tmp_path / "nope.yaml")
    assert str(e.value) == f"{tmp_path / 'nope.yaml'}: no such file"


def test_non_finite_and_huge_numbers_are_one_line_errors():
    doc = tiny_scene()
    doc["obstacles"][0]["min"] = [float("nan"), 0.0, 0.0]
    assert problems(doc) == ["obstacles[0].min[0]: expected a finite number, got nan"]
    assert problems(tiny_scene(room=[1.0e308, 0.6, 0.5])) == [
        "room[0]: 1e+308 is more than 400,000,000 cells of 0.1 m"]
    assert problems(tiny_scene(room=[1.0, 0.6, 0.5, 2.0])) == ["room: expected three numbers [x, y, z]"]
