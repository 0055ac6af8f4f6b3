"""Spec validation and wall derivation (no simulator needed)."""

import copy

import pybullet_data
import pytest

from world_layout import parse_layout

DATA = pybullet_data.getDataPath()


def walls_on_x(layout, x):
    return sorted((w.y0, w.y1) for w in layout.walls if abs((w.x0 + w.x1) / 2 - x) < 1e-9 and w.y1 - w.y0 > w.x1 - w.x0)


def test_shared_edge_is_one_wall_with_the_door_cut(example_spec):
    layout = parse_layout(example_spec, DATA)
    # x = 5 is an edge of both rooms: one wall line, split only by the 0.9 m door at y = 2.
    assert walls_on_x(layout, 5.0) == [pytest.approx((-0.05, 1.55)), pytest.approx((2.45, 4.05))]
    # Outer walls: x = 0 and x = 9 unbroken, y = 0 and y = 4 run the full 9 m once each.
    assert walls_on_x(layout, 0.0) == [pytest.approx((-0.05, 4.05))]
    assert walls_on_x(layout, 9.0) == [pytest.approx((-0.05, 4.05))]
    horizontal = sorted((w.y0, w.x0, w.x1) for w in layout.walls if w.x1 - w.x0 > w.y1 - w.y0)
    assert horizontal == [pytest.approx((-0.05, -0.05, 9.05)), pytest.approx((3.95, -0.05, 9.05))]
    assert len(layout.walls) == 6


def test_partially_shared_edge_is_not_doubled():
    spec = {
        "rooms": [
            {"name": "a", "min": [0, 0], "max": [4, 4]},
            {"name": "b", "min": [4, 1], "max": [6, 3]},
        ]
    }
    layout = parse_layout(spec, DATA)
    assert walls_on_x(layout, 4.0) == [pytest.approx((-0.05, 4.05))]


def test_unknown_shape_names_the_object():
    spec = {"rooms": [{"name": "a", "min": [0, 0], "max": [4, 4]}],
            "objects": [{"category": "ok", "shape": "box", "size": [1, 1, 1], "at": [1, 1]},
                        {"category": "ball", "shape": "sphere", "radius": 0.2, "at": [2, 2]}]}
    with pytest.raises(ValueError, match=r"world\.objects\[1\].*unknown shape 'sphere'"):
        parse_layout(spec, DATA)


def test_door_between_unknown_room(example_spec):
    example_spec["doors"][0]["between"] = ["living room", "garage"]
    with pytest.raises(ValueError, match=r"world\.doors\[0\]\.between: room 'garage' is not defined"):
        parse_layout(example_spec, DATA)


def test_door_off_the_shared_wall(example_spec):
    example_spec["doors"][0]["at"] = [4.0, 2.0]
    with pytest.raises(ValueError, match=r"world\.doors\[0\]\.at: .* is not on the wall between"):
        parse_layout(example_spec, DATA)


def test_door_wider_than_the_shared_wall(example_spec):
    example_spec["doors"][0]["width"] = 5.0
    with pytest.raises(ValueError, match=r"does not fit the shared wall"):
        parse_layout(example_spec, DATA)


def test_door_between_rooms_that_do_not_touch():
    spec = {"rooms": [{"name": "a", "min": [0, 0], "max": [2, 2]}, {"name": "b", "min": [3, 0], "max": [5, 2]}],
            "doors": [{"between": ["a", "b"], "at": [2.5, 1], "width": 0.8}]}
    with pytest.raises(ValueError, match="share no wall"):
        parse_layout(spec, DATA)


@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda s: s["rooms"].append({"name": "x", "min": [1, 1], "max": [2, 2]}), "overlaps room 'living room'"),
        (lambda s: s["rooms"].append(copy.deepcopy(s["rooms"][0])), "defined twice"),
        (lambda s: s["rooms"][0].update(max=[0, 4]), r"world\.rooms\[0\]: max"),
        (lambda s: s["objects"][0].update(color=[255, 0, 0]), r"world\.objects\[0\]\.color: colour components"),
        (lambda s: s["objects"][0].update(size=[0.5, -1, 1]), r"world\.objects\[0\]\.size\[1\]: must be > 0"),
        (lambda s: s["objects"][2].update(mesh="nope/missing.urdf"), r"world\.objects\[2\]\.mesh: file not found"),
        (lambda s: s["objects"][1].pop("radius"), r"world\.objects\[1\]: missing required key 'radius'"),
        (lambda s: s.update(rooms=[]), "world.rooms: expected a non-empty list"),
        (lambda s: s["wall"].update(thickness=0), r"world\.wall\.thickness: must be > 0"),
        (lambda s: s["objects"][2].update(shape="box"), r"world\.objects\[2\]: give either shape: box or mesh"),
    ],
)
def test_bad_specs_say_what_and_where(example_spec, mutate, message):
    mutate(example_spec)
    with pytest.raises(ValueError, match=message):
        parse_layout(example_spec, DATA)
