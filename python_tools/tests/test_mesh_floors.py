"""mesh_floors.py: a scan with two floors (the two-storey fixture's house exported by
house_mesh.py) opened as a mesh world: its floors, gt_walkable layers, the climb up the stair,
a stair too steep, and a one-floor scan that behaves exactly as before."""

import copy
import io
import json
import os
import subprocess
import sys
import tarfile
import time

import numpy as np
import pytest
import yaml

import house_mesh
import mesh_fixture
import mesh_floors

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIXTURE = os.path.join(REPO, "tests", "fixtures", "two-storey-objectnav.yaml")
SIM = {"image_width": 160, "image_height": 120}
# The stair: 16 risers of 2.8 / 16 = 0.175 m, treads 0.25 m along +x from x 0.5, y 0.15..1.15.
RISE, TREAD, STAIR_X0, STAIR_Y = 2.8 / 16, 0.25, 0.5, 0.65
# The last commit before multi-floor scans: a one-floor scan must still match it.
BEFORE = "feab0a1"


def fixture_world():
    with open(FIXTURE, encoding="utf-8") as f:
        return yaml.safe_load(f)["world"]


@pytest.fixture(autouse=True)
def private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("HARNESSVLN_MESH_CACHE", str(tmp_path / "cache"))


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("house") / "two-storey.glb")
    return path, house_mesh.export(fixture_world(), path)


def layers_of(g):
    shape = (g["height"], g["width"])
    return [np.frombuffer(layer["height"], "<f4").reshape(shape) for layer in g["layers"]]


def at(g, grid, x, y):
    return grid[int((y - g["origin"][1]) // g["cell_m"]), int((x - g["origin"][0]) // g["cell_m"])]


def test_the_floors_are_found_and_stacked_over_the_hall(exported, open_world):
    path, out = exported
    w, truth = open_world({"mesh": house_mesh.mesh_spec(path, out["labels"], 0.0)}, [1.0, 3.0], **SIM)
    assert w._terrain.floors == pytest.approx([0.0, 2.8], abs=1e-3)
    g = truth.gt_walkable(0.05)
    assert len(g["layers"]) == 2
    low, high = layers_of(g)
    for x, y in [(3.0, 3.0), (5.0, 2.0), (1.0, 2.0)]:  # the hall, below and above
        assert at(g, low, x, y) == pytest.approx(0.0, abs=1e-6)
        assert at(g, high, x, y) == pytest.approx(2.8, abs=1e-6)
    # Each stair cell is one riser above the one before, a single layer (open above).
    for i in range(16):
        x = STAIR_X0 + (i + 0.5) * TREAD
        assert at(g, low, x, STAIR_Y) == pytest.approx((i + 1) * RISE, abs=1e-5), i
        assert np.isnan(at(g, high, x, STAIR_Y))
    # The bed upstairs: no floor on top of it, the hall under it; the objects know their floor.
    assert np.isnan(at(g, high, 8.5, 1.2)) and at(g, low, 8.5, 1.2) == pytest.approx(0.0, abs=1e-6)
    assert {o["category"]: o["z"] for o in truth.gt_objects()} == pytest.approx({"refrigerator": 0.0, "bed": 2.8, "chair": 2.8})


def test_move_forward_climbs_the_stair_to_the_upper_floor(exported, open_world):
    path, out = exported
    w, truth = open_world({"mesh": house_mesh.mesh_spec(path, out["labels"], 0.0)}, [0.2, STAIR_Y], **SIM)
    zs = [w.step("MOVE_FORWARD")["z"] for _ in range(17)]
    assert zs[0] == 0.0 and zs[1] == pytest.approx(RISE, abs=1e-6)  # x 0.45 floor, x 0.7 the first step
    assert all(b >= a for a, b in zip(zs, zs[1:]))
    assert zs[-1] == pytest.approx(2.8, abs=1e-6) and w.height() == zs[-1]  # x 4.45: the top step
    depth = np.frombuffer(w.render()["depth"], "<f4")
    assert np.isfinite(depth).all()
    # Along the landing to the wall of the bedroom at x 6 (upstairs), then blocked by it.
    steps = [w.step("MOVE_FORWARD") for _ in range(8)]
    assert steps[-1]["collided"] and steps[-1]["z"] == pytest.approx(2.8, abs=1e-6)
    assert "the scene mesh" in steps[-1]["blocked_by"]
    # Turned round, the way down: the first step below the landing is a riser lower.
    for _ in range(6):
        w.step("TURN_LEFT")
    down = [w.step("MOVE_FORWARD") for _ in range(14)]
    assert not any(s["collided"] for s in down)
    assert down[-1]["z"] < 2.8 - 5 * RISE


def test_walkable_layers_are_the_agents_own_test(exported, open_world):
    path, out = exported
    w, truth = open_world({"mesh": house_mesh.mesh_spec(path, out["labels"], 0.0)}, [1.0, 3.0], **SIM)
    g = truth.gt_walkable(0.05)
    cell, (ox, oy) = g["cell_m"], g["origin"]
    layers = layers_of(g)
    checked = 0
    for j in range(1, g["height"] - 1, 4):
        for i in range(1, g["width"] - 1, 4):
            x, y = ox + (i + 0.5) * cell, oy + (j + 0.5) * cell
            for h in (layer[j, i] for layer in layers):
                if not np.isnan(h):
                    assert w.place_agent(x, y, 0.0, z=float(h)) is None, (x, y, h)
                    assert w.height() == pytest.approx(float(h))
                    checked += 1
            # Where the lowest layer is empty, standing at the floor is refused.
            if np.isnan(layers[0][j, i]):
                assert w.place_agent(x, y, 0.0, z=0.0) is not None, (x, y)
    assert checked > 500


def test_a_step_too_high_is_refused_with_its_height(exported, open_world):
    path, out = exported
    # In the hall beside the stair, facing it (-y): block 3 (x 1.25..1.5) tops out at 0.70 m.
    w, _ = open_world({"mesh": house_mesh.mesh_spec(path, out["labels"], 0.0)}, [1.375, 1.6], yaw=-90.0, **SIM)
    steps = [w.step("MOVE_FORWARD") for _ in range(3)]
    blocked = [s for s in steps if s["collided"]]
    assert blocked and blocked[0]["z"] == 0.0
    assert blocked[0]["blocked_by"] == f"a step {4 * RISE:.2f} m high; the agent climbs at most 0.20 m"


def test_a_stair_too_steep_leaves_one_floor_and_the_flat_world(tmp_path, open_world):
    world = fixture_world()
    world["stairs"] = [dict(world["stairs"][0], steps=8, tread=0.5)]  # risers of 0.35 m
    path = str(tmp_path / "steep.glb")
    out = house_mesh.export(world, path)
    w, _ = open_world({"mesh": house_mesh.mesh_spec(path, out["labels"], 0.0)}, [0.2, STAIR_Y], **SIM)
    # The upper floor cannot be reached, so the scan has one floor: today's free-space world.
    assert w._terrain is None
    r = w.step("MOVE_FORWARD")
    assert r["collided"] and r["z"] == 0.0 and "blocked_by" not in r


def test_the_field_of_a_ten_metre_scan_is_quick_and_cached(tmp_path, open_world):
    glb = str(tmp_path / "house.glb")
    mesh_fixture.build(glb, up="y", triangles=100_000)
    spec = {"mesh": {"file": glb, "up": "y", "floor": mesh_fixture.FLOOR_ELEVATION_M}}
    t = time.perf_counter()
    w, _ = open_world(copy.deepcopy(spec), [2.0, 2.5], **SIM)
    first = time.perf_counter() - t
    # The single-floor scan keeps its free-space path; the field only said "one floor".
    assert w._terrain is None
    t0 = time.perf_counter()
    open_world(copy.deepcopy(spec), [2.0, 2.5], **SIM)
    assert time.perf_counter() - t0 < first
    assert first < 10.0


@pytest.fixture(scope="module")
def tools_before(tmp_path_factory):
    archive = subprocess.run(["git", "-C", REPO, "archive", BEFORE, "python_tools"], capture_output=True)
    if archive.returncode != 0:
        pytest.fail(f"git archive {BEFORE} failed (a checkout with history is needed): {archive.stderr.decode()}")
    root = tmp_path_factory.mktemp("before-floors")
    with tarfile.open(fileobj=io.BytesIO(archive.stdout)) as tar:
        tar.extractall(root, filter="data")
    return str(root / "python_tools")


def _digest(tools_dir, out_dir):
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mesh_single_floor_digest.py")
    os.makedirs(out_dir, exist_ok=True)
    run = subprocess.run([sys.executable, script, tools_dir, out_dir], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
    return json.loads(run.stdout)


def test_a_one_floor_scan_is_byte_identical_to_before(tools_before, tmp_path):
    now = _digest(os.path.join(REPO, "python_tools"), str(tmp_path / "now"))
    before = _digest(tools_before, str(tmp_path / "before"))
    assert any('"collided": true' in s for s in now["steps"])  # the walk bumps into walls
    assert now == before


def test_band_rounding_is_the_same_in_the_grid_and_in_one_test():
    a, b = mesh_floors.band_of(np.array([0.17499, 0.175, 2.8]), 0.2, 1.5)
    assert a == pytest.approx([0.37, 0.38, 3.0]) and b == pytest.approx([1.67, 1.68, 4.3])
