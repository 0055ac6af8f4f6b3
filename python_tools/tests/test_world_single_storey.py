"""A world without storeys behaves byte for byte as before storeys existed: its occupancy,
objects, a walk's step results (but the added "z": 0.0) and its frames are compared with those
of python_tools at the commit before (single_storey_digest.py computes both); and its
gt_walkable is one layer at 0 where the flat disk test lets the agent stand."""

import io
import json
import math
import os
import subprocess
import sys
import tarfile

import numpy as np
import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def walkable(truth, cell=0.05):
    g = truth.gt_walkable(cell)
    shape = (g["height"], g["width"])
    layers = [
        (np.frombuffer(l["height"], "<f4").reshape(shape), np.frombuffer(l["grade"], "<f4").reshape(shape))
        for l in g["layers"]
    ]
    return g, layers


def cell_of(g, x, y):
    return int((y - g["origin"][1]) // g["cell_m"]), int((x - g["origin"][0]) // g["cell_m"])


# The last commit before storeys existed: its python_tools is what a one-storey world must
# still match, byte for byte (single_storey_digest.py says what is compared).
BEFORE_STOREYS = "df02786"
DIGEST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "single_storey_digest.py")


def _digests(tools_dir, *args):
    import surfaces

    env = dict(os.environ, HARNESSVLN_TEXTURES=surfaces.TEXTURES_DIR, HARNESSVLN_SURFACE_CACHE=surfaces.MESH_CACHE_DIR)
    try:
        from furniture import library

        env["HARNESSVLN_FURNITURE_CACHE"] = library.cache_dir()
    except RuntimeError:
        pass
    out = subprocess.run([sys.executable, DIGEST, tools_dir, *args], capture_output=True, text=True, env=env, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout)


@pytest.fixture(scope="module")
def tools_before(tmp_path_factory):
    """python_tools as of BEFORE_STOREYS, from git."""
    archive = subprocess.run(["git", "-C", REPO, "archive", BEFORE_STOREYS, "python_tools"], capture_output=True)
    if archive.returncode != 0:
        pytest.fail(f"git archive {BEFORE_STOREYS} failed (a checkout with history is needed): {archive.stderr.decode()}")
    root = tmp_path_factory.mktemp("before-storeys")
    with tarfile.open(fileobj=io.BytesIO(archive.stdout)) as tar:
        tar.extractall(root, filter="data")
    return str(root / "python_tools")


def test_one_storey_worlds_are_byte_identical_to_before_storeys(tools_before):
    now = _digests(os.path.join(REPO, "python_tools"))
    before = _digests(tools_before)
    assert set(now) == {"example", "val_house"}
    assert any('"collided": true' in s for s in now["val_house"]["steps"])  # the walk bumps into things
    assert now == before


def test_a_furnished_one_storey_house_is_byte_identical_to_before_storeys(tools_before):
    import surfaces

    if not surfaces.status()["ready"]:
        pytest.fail(f"surface textures are not installed: {surfaces.status()['fix']}", pytrace=False)
    assert _digests(os.path.join(REPO, "python_tools"), "furnished") == _digests(tools_before, "furnished")


def test_a_one_storey_world_is_walkable_on_one_layer_at_0(open_world, example_spec):
    w, truth = open_world(example_spec, [1.0, 1.0])
    g, layers = walkable(truth)
    assert len(layers) == 1
    h = layers[0][0]
    assert h[cell_of(g, 3.5, 2.0)] == 0.0 and layers[0][1][cell_of(g, 3.5, 2.0)] == 0.0
    assert math.isnan(h[cell_of(g, 1.0, 3.5)])  # the plant
    assert math.isnan(h[cell_of(g, 5.0, 1.0)]) and h[cell_of(g, 5.0, 2.0)] == 0.0  # wall, door
    # Standable exactly where the flat disk test lets the agent stand.
    free = ~np.isnan(h)
    cell, (ox, oy) = g["cell_m"], g["origin"]
    for j in range(0, g["height"], 5):
        for i in range(0, g["width"], 5):
            x, y = ox + (i + 0.5) * cell, oy + (j + 0.5) * cell
            inside = -0.05 < x < 9.05 and -0.05 < y < 4.05
            if inside:
                assert (w.place_agent(x, y, 0.0) is None) == free[j, i], (x, y)
