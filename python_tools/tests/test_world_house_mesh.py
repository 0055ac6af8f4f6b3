"""house_mesh.py: a built house exported as a .glb scene mesh and opened by the mesh-scene
importer (world.mesh), on the two-storey fixture, at either storey's floor."""

import os

import numpy as np
import pytest
import trimesh
import yaml

import house_mesh
from conftest import EXAMPLE_WORLD
from world_layout import parse_layout

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIXTURE = os.path.join(REPO, "tests", "fixtures", "two-storey-objectnav.yaml")
SIM = {"image_width": 160, "image_height": 120}


def fixture_world():
    with open(FIXTURE, encoding="utf-8") as f:
        return yaml.safe_load(f)["world"]


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("house") / "two-storey.glb")
    return path, house_mesh.export(fixture_world(), path)


def test_the_export_holds_every_box_of_the_house(exported):
    path, out = exported
    lay = parse_layout(fixture_world(), "")
    boxes = 2 + len(lay.walls) + len(lay.solids) + len(lay.objects)  # ground floors, walls, slabs/steps/rails, objects
    assert out["triangles"] == 12 * boxes
    scene = trimesh.load(path)
    assert len(scene.geometry) == boxes
    assert sum(len(g.faces) for g in scene.geometry.values()) == out["triangles"]
    # y up: x as ours, y our height (floor slab -0.02 .. top of the upper walls 2.8 + 2.5),
    # z minus our y (walls' outer faces at y -0.05 and 4.05).
    assert scene.bounds == pytest.approx(np.array([[-0.05, -0.02, -4.05], [10.05, 5.3, 0.05]]), abs=1e-5)
    cats = {lb["category"]: lb["z"] for lb in out["labels"]}
    assert cats == pytest.approx({"refrigerator": 0.9, "bed": 2.8 + 0.3, "chair": 2.8 + 0.45})


def occupied(truth, x, y):
    g = truth.gt_occupancy(0.05)
    occ = np.frombuffer(g["data"], np.uint8).reshape(g["height"], g["width"])
    return bool(occ[int((y - g["origin"][1]) // 0.05), int((x - g["origin"][0]) // 0.05)])


def test_the_mesh_importer_opens_the_exported_house_on_either_floor(exported, open_world):
    path, out = exported
    below, truth = open_world({"mesh": house_mesh.mesh_spec(path, out["labels"], 0.0)}, [1.0, 3.0], **SIM)
    assert sorted(below.labels().values()) == ["bed", "chair", "refrigerator"]
    assert not occupied(truth, 3.0, 3.0) and not occupied(truth, 8.5, 1.2)  # hall; under the bed
    assert occupied(truth, 1.875, 0.65) and occupied(truth, 9.5, 3.5)  # a step 1.05 m up; the refrigerator
    assert not any(below.step("MOVE_FORWARD")["collided"] for _ in range(6))
    above, truth = open_world({"mesh": house_mesh.mesh_spec(path, out["labels"], 2.8)}, [2.0, 2.0], **SIM)
    assert not occupied(truth, 3.0, 3.0) and not occupied(truth, 9.5, 3.5)  # landing; over the refrigerator
    assert occupied(truth, 1.875, 0.65) and occupied(truth, 8.5, 1.2)  # the stairwell; the bed
    assert not occupied(truth, 4.375, 0.65)  # the top step, level with the landing


def test_objects_without_a_box_are_refused(tmp_path):
    with pytest.raises(ValueError, match=r"world\.objects\[2\] \(table\) is a mesh without a size"):
        house_mesh.export(EXAMPLE_WORLD, str(tmp_path / "x.glb"))
    with pytest.raises(ValueError, match="already a mesh"):
        house_mesh.export({"mesh": {"file": "/x.glb"}}, str(tmp_path / "y.glb"))


def test_a_mesh_worlds_lowest_walkable_layer_is_where_it_stands_on_the_ground_floor(exported, open_world):
    # Two floors found, so the ground floor's layer is the field's (test_mesh_floors.py has
    # the upper one); each sampled cell agrees with the agent's own test at z 0.
    path, out = exported
    w, truth = open_world({"mesh": house_mesh.mesh_spec(path, out["labels"], 0.0)}, [1.0, 3.0], **SIM)
    g = truth.gt_walkable(0.05)
    assert len(g["layers"]) == 2
    h = np.frombuffer(g["layers"][0]["height"], "<f4").reshape(g["height"], g["width"])
    cell, (ox, oy) = g["cell_m"], g["origin"]
    samples = 0
    for j in range(1, g["height"] - 1, 3):
        for i in range(1, g["width"] - 1, 3):
            x, y = ox + (i + 0.5) * cell, oy + (j + 0.5) * cell
            if not np.isnan(h[j, i]) and h[j, i] > 0.2:
                continue  # a stair step: the body reaches it from the step below, not from z 0
            free = w.place_agent(x, y, 0.0, z=0.0) is None
            assert free == (not np.isnan(h[j, i])), (x, y)
            samples += free
    assert samples > 300 and h[int((3.0 - oy) // cell), int((3.0 - ox) // cell)] == 0.0
