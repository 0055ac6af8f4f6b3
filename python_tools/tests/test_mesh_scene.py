"""Scene meshes as the world: frame conversion, free space, collision, labels for the
detector, the conversion cache, and errors. All on the four-room house of mesh_fixture.py,
built here (no downloads)."""

import os

import numpy as np
import pytest

import mesh_fixture
from frames import decode
from mesh_scene import FREE_CELL_M, MeshScene
from perception import Detector

FLOOR = mesh_fixture.FLOOR_ELEVATION_M


@pytest.fixture(scope="module")
def house(tmp_path_factory):
    d = tmp_path_factory.mktemp("house")
    paths = {}
    for up in ("y", "z"):
        paths[up] = str(d / f"house-{up}.glb")
        mesh_fixture.build(paths[up], up=up)
    return paths


@pytest.fixture(autouse=True)
def private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("HARNESSVLN_MESH_CACHE", str(tmp_path / "cache"))


def mesh_spec(path, up="y", labels=True, floor=FLOOR):
    mesh = {"file": path, "up": up, "floor": floor}
    if labels:
        mesh["labels"] = mesh_fixture.scenario_labels()
    return {"rooms": [], "mesh": mesh}


def occupancy(truth):
    occ = truth.gt_occupancy(0.05)
    grid = np.frombuffer(occ["data"], dtype=np.uint8).reshape(occ["height"], occ["width"])
    return grid, occ["origin"], occ["cell_m"]


def blocked_at(grid, origin, cell, x, y):
    i, j = int((x - origin[0]) // cell), int((y - origin[1]) // cell)
    assert 0 <= i < grid.shape[1] and 0 <= j < grid.shape[0], (x, y)
    return bool(grid[j, i])


def test_y_up_and_z_up_files_make_the_same_world(make_world, open_world, house):
    grids = []
    for up in ("y", "z"):
        w, truth = open_world(mesh_spec(house[up], up=up), [1.5, 2.5])
        grids.append(occupancy(truth))
        assert sorted(w.labels().values()) == sorted(c for _, c, _ in mesh_fixture.labelled_objects())
    (a, oa, _), (b, ob, _) = grids
    assert oa == pytest.approx(ob) and a.shape == b.shape
    assert np.array_equal(a, b)


def test_free_space_is_the_floor_between_walls_and_furniture(open_world, house):
    w, truth = open_world(mesh_spec(house["y"]), [1.5, 2.5])
    grid, origin, cell = occupancy(truth)
    assert cell == FREE_CELL_M
    free = lambda x, y: not blocked_at(grid, origin, cell, x, y)  # noqa: E731
    assert free(1.5, 2.5) and free(8.0, 0.6) and free(9.0, 7.0)
    assert not free(6.0, 1.0)  # the wall between living room and kitchen
    assert free(6.0, 2.5)  # its door
    assert not free(2.0, 0.8)  # the sofa
    assert not free(8.2, 2.6)  # the table (flat top above the floor)
    assert not free(-0.08, 2.0) and not free(5.0, 9.08)  # outside the house (the margin)
    # The hollow inside of a wall (a ray started in it meets its bottom face) is not free.
    assert not free(10.0, 4.0)


def test_the_agent_walks_through_doors_and_stops_at_walls(make_world, house):
    w = make_world(mesh_spec(house["y"]), [1.5, 2.5], yaw=0)
    for _ in range(20):
        out = w.step("MOVE_FORWARD")
    assert not out["collided"] and out["pose"][0] == pytest.approx(6.5)  # through the door
    w = make_world(mesh_spec(house["y"]), [1.5, 1.5], yaw=0)
    outs = [w.step("MOVE_FORWARD") for _ in range(25)]
    assert any(o["collided"] for o in outs)
    x = w.pose()[0]
    assert 5.7 < x < 5.95  # stopped short of the wall's face at 5.95, radius 0.1
    # The bump is located on the wall straight ahead, within one 5 cm cell of its face (the
    # blocked grid rounds the face outwards).
    cx, cy = next(o["contact"] for o in outs if o["collided"])
    assert 5.95 - 0.051 <= cx <= 5.95 and cy == pytest.approx(1.5, abs=0.05)


def test_a_start_in_furniture_is_refused(make_world, house):
    with pytest.raises(ValueError, match=r"agent.start: \[2.0, 0.8\] collides with the scene mesh"):
        make_world(mesh_spec(house["y"]), [2.0, 0.8])


def test_the_detector_finds_a_labelled_object_of_the_scan(make_world, house):
    w = make_world(mesh_spec(house["y"]), [6.8, 1.5], yaw=0)  # facing the chair at 8.0, 1.5
    frame = w.render()
    rgb, depth, seg = decode(frame)
    labels = w.labels()
    chairs = [b for b, c in labels.items() if c == "chair"]
    assert set(chairs) & set(np.unique(seg).tolist())
    dets = Detector(labels).detect(frame["seg"], frame["rgb"], frame["depth"], 640, 480, "chair")
    assert dets, "the chair is in view"
    u, v = dets[0]["anchor"]
    # The chair's near face is at x = 7.75, 0.95 m ahead.
    assert depth[v, u] == pytest.approx(0.95, abs=0.05)


def test_the_floor_is_lowered_to_zero(make_world, house):
    w = make_world(mesh_spec(house["y"]), [5.0, 2.5], yaw=-90)  # facing the y = 0 wall, 2.45 m
    _, depth, _ = decode(w.render())
    assert depth[240, 320] == pytest.approx(2.45, abs=0.02)
    # Looking down past the horizon the floor is seen at camera height 0.88 m: the bottom
    # row's ray (vfov/2 below) meets it at 0.88 / tan(vfov/2) in z-depth.
    vfov = 2 * np.arctan(np.tan(np.radians(79 / 2)) * 480 / 640)
    assert depth[479, 320] == pytest.approx(0.88 / np.tan(vfov / 2), rel=0.03)


def test_gt_objects_are_the_labelled_bodies(open_world, house):
    w, truth = open_world(mesh_spec(house["y"]), [1.5, 2.5])
    gt = {o["category"]: o for o in truth.gt_objects()}
    assert gt["bed"]["at"] == pytest.approx([2.0, 7.5], abs=1e-3)
    assert gt["bed"]["half_extents"] == pytest.approx([1.0, 0.8], abs=1e-3)
    assert gt["bed"]["id"] in w.labels()


def test_a_label_without_a_node_is_cut_by_its_box(tmp_path, open_world):
    # One merged mesh (an .obj has no nodes): the chair is cut out by a box around it.
    path = str(tmp_path / "house.obj")
    import trimesh

    glb = str(tmp_path / "house.glb")
    mesh_fixture.build(glb, up="z")
    trimesh.load(glb, force="mesh").export(path)
    spec = {"rooms": [], "mesh": {"file": path, "up": "z", "floor": FLOOR, "labels": [
        {"category": "chair", "at": [8.0, 1.5], "z": 0.45, "half_extents": [0.3, 0.3, 0.46]}]}}
    w, truth = open_world(spec, [6.8, 1.5], yaw=0)
    (chair,) = truth.gt_objects()
    assert chair["at"] == pytest.approx([8.0, 1.5], abs=0.01)
    assert chair["half_extents"] == pytest.approx([0.25, 0.25], abs=0.01)
    _, _, seg = decode(w.render())
    assert chair["id"] in np.unique(seg)


def test_conversion_is_cached_and_shared(tmp_path, house):
    sim = {"sensor_height_m": 0.88, "agent_radius_m": 0.1}
    a = MeshScene(mesh_spec(house["y"]), sim, {"at": [1.5, 2.5]})
    b = MeshScene(mesh_spec(house["y"]), sim, {"at": [3.0, 3.0]})
    assert a.folder == b.folder and os.path.isfile(os.path.join(a.folder, "meta.json"))
    c = MeshScene(mesh_spec(house["y"], labels=False), sim, {"at": [1.5, 2.5]})
    assert c.folder != a.folder  # other labels, other bodies


@pytest.mark.parametrize(
    "mesh, message",
    [
        ({"file": "relative.glb"}, "world.mesh.file: relative.glb must be absolute"),
        ({"file": "/nonexistent/x.glb"}, "world.mesh.file: /nonexistent/x.glb does not exist"),
        ({"file": "/etc/hostname"}, "is not one of .glb"),
        ({"file": "HOUSE", "up": "x"}, "world.mesh.up: expected y or z"),
        ({"file": "HOUSE", "labels": [{"category": "", "at": [0, 0]}]}, r"world.mesh.labels\[0\].category"),
        ({"file": "HOUSE", "labels": [{"category": "chair", "at": [0]}]}, r"world.mesh.labels\[0\].at: expected 2"),
    ],
)
def test_bad_mesh_specs_name_the_field(house, mesh, message):
    mesh = dict(mesh)
    if mesh["file"] == "HOUSE":
        mesh["file"] = house["y"]
    with pytest.raises(ValueError, match=message):
        MeshScene({"rooms": [], "mesh": mesh}, {"sensor_height_m": 0.88, "agent_radius_m": 0.1}, {"at": [1, 1]})


def test_a_file_that_is_not_a_mesh_is_refused(tmp_path):
    bad = tmp_path / "broken.glb"
    bad.write_bytes(b"not a gltf file")
    with pytest.raises(ValueError, match="world.mesh.file: trimesh could not read"):
        MeshScene({"rooms": [], "mesh": {"file": str(bad)}}, {"sensor_height_m": 0.88, "agent_radius_m": 0.1}, {"at": [1, 1]})
