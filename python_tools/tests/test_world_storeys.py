"""Houses with storeys (issue 25): the fixture tests/fixtures/two-storey-objectnav.yaml (hall and
kitchen below, landing and bedroom above at 2.8 m, 16 risers of 0.175 m x 0.25 m along +x
from [0.5, 0.65]) walked up and down, refused stairs, railings, the camera upstairs and the
walkable-surface oracle."""

import copy
import math
import os
import time

import numpy as np
import pytest
import pybullet as p
import yaml

import world as world_mod
from frames import decode
from stairs import parse_stair

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIXTURE = os.path.join(REPO, "tests", "fixtures", "two-storey-objectnav.yaml")
SIM = {"image_width": 160, "image_height": 120}
RISE = 2.8 / 16
FOOT = [0.3, 0.65]  # on the hall floor, facing the first step 0.2 m ahead


def fixture_world():
    with open(FIXTURE, encoding="utf-8") as f:
        return yaml.safe_load(f)["world"]


def l_shaped():
    """The fixture with an L stair: 8 risers along +x, a 1 m landing at 1.4 m (x 2.5..3.5),
    then 8 risers turning left (+y) from y 1.15 to 3.15."""
    spec = fixture_world()
    spec["stairs"] = [
        {"storey": 0, "shape": "l", "at": [0.5, 0.65], "yaw": 0, "width": 1.0, "steps": 16, "tread": 0.25,
         "landing_after": 8, "turn": "left"}
    ]
    return spec


@pytest.fixture
def house():
    made = []

    def make(spec, at, yaw=0.0, z=0.0, **sim):
        w, truth = world_mod.open_world(copy.deepcopy(spec), {"at": list(at), "yaw": yaw, "z": z}, {**SIM, **sim})
        made.append(w)
        return w, truth

    yield make
    for w in made:
        w.close()


def turn_around(w):
    for _ in range(6):
        w.step("TURN_LEFT")


# ---- stair geometry: the hand values of engine/scenario/stairs.rs -------------------------


def test_the_fixture_stair_blocks_match_the_rust_geometry():
    (raw,) = fixture_world()["stairs"]
    b = parse_stair(raw, 0, 2).blocks(2.8)
    assert len(b) == 16
    assert b[0].min == pytest.approx((0.5, 0.15)) and b[0].max == pytest.approx((0.75, 1.15))
    assert b[0].top == pytest.approx(0.175, abs=1e-12)
    assert b[15].min[0] == pytest.approx(4.25) and b[15].max[0] == pytest.approx(4.5)
    assert b[15].top == pytest.approx(2.8, abs=1e-12)


def test_straight_and_l_stairs_match_stairs_rs_tests():
    raw = {"storey": 0, "at": [1.0, 2.0], "yaw": 90.0, "width": 1.0, "steps": 16, "tread": 0.25}
    s = parse_stair(dict(raw, shape="straight"), 0, 2)
    b = s.blocks(2.8)
    assert (b[0].min, b[0].max) == ((0.5, 2.0), (1.5, 2.25))
    assert s.top() == (1.0, 6.0) and s.run_m() == 4.0
    s = parse_stair(dict(raw, shape="l", landing_after=8, turn="right"), 0, 2)
    b = s.blocks(2.8)
    assert len(b) == 17
    assert (b[8].min, b[8].max) == ((0.5, 4.0), (1.5, 5.0)) and b[8].landing
    assert b[8].top == pytest.approx(1.4, abs=1e-12)
    assert (b[9].min, b[9].max) == ((1.5, 4.0), (1.75, 5.0))
    assert s.top() == (3.5, 4.5) and s.run_m() == 5.0


# ---- motion ---------------------------------------------------------------------------------


def test_walking_up_the_stair_climbs_one_rise_per_step_to_the_landing(house):
    w, _ = house(fixture_world(), FOOT, yaw=0)
    assert w.height() == 0.0
    zs = []
    for _ in range(17):
        out = w.step("MOVE_FORWARD")
        assert out["collided"] is False and "blocked_by" not in out
        zs.append(out["z"])
    assert np.diff([0.0, *zs[:16]]) == pytest.approx([RISE] * 16)
    assert zs[15] == pytest.approx(2.8) and zs[16] == pytest.approx(2.8)
    assert w.pose()[:2] == pytest.approx([4.55, 0.65])  # past the last step (x 4.25..4.5): the landing
    assert w.height() == zs[-1]


def test_walking_back_down_returns_to_the_ground_floor(house):
    w, _ = house(fixture_world(), [4.55, 0.65], yaw=180, z=2.8)
    assert w.height() == pytest.approx(2.8)
    zs = [w.step("MOVE_FORWARD")["z"] for _ in range(17)]
    assert np.diff([2.8, *zs])[1:] == pytest.approx([-RISE] * 16)
    assert zs[-1] == 0.0 and w.pose()[0] == pytest.approx(0.3)


def test_a_stair_of_nine_risers_is_too_steep_to_climb(house):
    spec = fixture_world()
    spec["stairs"][0]["steps"] = 9  # rise 2.8 / 9 = 0.311 m
    w, _ = house(spec, FOOT, yaw=0)
    out = w.step("MOVE_FORWARD")
    assert out["collided"] is True
    assert "0.31 m" in out["blocked_by"] and "0.20 m" in out["blocked_by"]
    assert out["blocked_by"].startswith("a step")
    assert out["pose"][:2] == FOOT and out["z"] == 0.0
    assert out["contact"] == pytest.approx([0.5, 0.65])  # the riser's face


def test_stepping_down_a_riser_too_high_is_a_drop(house):
    spec = fixture_world()
    spec["stairs"][0]["steps"] = 9  # steps x 0.5..2.75, the top one level with the landing
    w, _ = house(spec, [2.85, 0.65], yaw=180, z=2.8)
    out = w.step("MOVE_FORWARD")
    assert out["collided"] is False and out["z"] == pytest.approx(2.8)  # onto the top step
    out = w.step("MOVE_FORWARD")
    assert out["collided"] is True and out["z"] == pytest.approx(2.8)
    assert out["blocked_by"] == "a drop of 0.31 m; the agent steps down at most 0.20 m"


def test_the_railing_stops_a_walk_off_the_landing_but_the_arrival_edge_is_open(house):
    # From the landing beside the stairwell (y 0.15..1.15 below), walking south into it.
    w, _ = house(fixture_world(), [2.5, 1.6], yaw=-90, z=2.8)
    outs = [w.step("MOVE_FORWARD") for _ in range(3)]
    hit = next(o for o in outs if o["collided"])
    assert "railing" in hit["blocked_by"] and hit["z"] == pytest.approx(2.8)
    assert w.pose()[1] > 1.15 + 0.05 and w.height() == pytest.approx(2.8)
    # At the arrival edge (x = 4.5) there is no railing: going west walks down the stair.
    w, _ = house(fixture_world(), [4.8, 0.65], yaw=180, z=2.8)
    zs = [w.step("MOVE_FORWARD")["z"] for _ in range(4)]
    assert zs == pytest.approx([2.8, 2.8, 2.8 - RISE, 2.8 - 2 * RISE])


def test_the_ground_floor_passes_under_the_upper_storeys_chair(house):
    # The chair stands upstairs at [2.0, 3.4]: downstairs the same x, y is free.
    w, _ = house(fixture_world(), [1.0, 3.4], yaw=0)
    outs = [w.step("MOVE_FORWARD") for _ in range(8)]
    assert not any(o["collided"] for o in outs) and w.pose()[0] == pytest.approx(3.0)
    w, _ = house(fixture_world(), [1.0, 3.4], yaw=0, z=2.8)
    hit = next(o for o in (w.step("MOVE_FORWARD") for _ in range(8)) if o["collided"])
    assert "chair" in hit["blocked_by"]


def test_a_start_with_no_floor_at_its_height_is_refused():
    with pytest.raises(ValueError, match=r"agent\.start.*no floor|agent\.start.*drop"):
        world_mod.open_world(fixture_world(), {"at": [3.0, 3.0], "yaw": 0, "z": 1.4}, SIM)


def test_doors_between_storeys_are_refused():
    spec = fixture_world()
    spec["doors"].append({"between": ["hall", "bedroom"], "at": [6, 1], "width": 0.9})
    with pytest.raises(ValueError, match=r"world\.doors\[2\]\.between: .*different storeys"):
        world_mod.open_world(spec, {"at": [1.0, 3.0], "yaw": 0}, SIM)


# ---- sensors ----------------------------------------------------------------------------------


def _aabb_z(w, body):
    lo, hi = p.getAABB(body, physicsClientId=w._client)
    return lo[2], hi[2]


def test_the_camera_on_the_landing_sees_the_upper_floor(house):
    # Straight ahead from [2, 2]: upstairs the landing's east wall (x = 6, face at 5.95; its
    # door is at y 2.55..3.45); downstairs the hall's door (y 1.55..2.45) and, 8 m off, beyond
    # the 5 m range, the kitchen's east wall.
    for z, wall, ahead in ((2.8, (2.8, 5.3), 3.95), (0.0, (0.0, 2.5), 5.0)):
        w, _ = house(fixture_world(), [2.0, 2.0], yaw=0, z=z)
        _, depth, seg = decode(w.render())
        h, wd = depth.shape
        assert _aabb_z(w, int(seg[h // 2, wd // 2])) == pytest.approx(wall, abs=1e-3)
        assert depth[h // 2, wd // 2] == pytest.approx(ahead, abs=0.02)
        small = np.frombuffer(w.render_depth(4)["depth"], "<f4").reshape(h // 4, wd // 4)
        assert small[h // 8, wd // 8] == pytest.approx(ahead, abs=0.03)
    # Looking down from the landing: its floor, whose top is at 2.8 (the slab), 0.88 m under
    # the eye, so the bottom row's z-depth is 0.88 over the tangent of its ray's angle.
    w, _ = house(fixture_world(), [2.0, 2.0], yaw=0, z=2.8)
    _, depth, seg = decode(w.render())
    z0, z1 = _aabb_z(w, int(seg[h - 1, wd // 2]))
    assert z1 == pytest.approx(2.8, abs=1e-3) and z0 == pytest.approx(2.5, abs=1e-3)
    focal = (wd / 2) / math.tan(math.radians(79.0) / 2)
    assert depth[h - 1, wd // 2] == pytest.approx(0.88 * focal / (h / 2 - 0.5), rel=0.03)
    assert_the_stairwell_is_open(house, fixture_world())


def assert_the_stairwell_is_open(house, spec):
    """From the top of the stair looking back down it (west), the lowest ray passes over the
    steps (35 deg, steeper than the ray's 31) to the hall's west wall 4.75 m off: no floor is
    drawn across the stairwell."""
    w, _ = house(spec, [4.8, 0.65], yaw=180, z=2.8)
    _, depth, seg = decode(w.render())
    h, wd = depth.shape
    assert depth[h - 1, wd // 2] == pytest.approx(4.75, abs=0.03)


def test_gt_objects_carry_their_storeys_floor_height(house):
    _, truth = house(fixture_world(), FOOT)
    zs = {o["category"]: o["z"] for o in truth.gt_objects()}
    assert zs == {"refrigerator": 0.0, "bed": 2.8, "chair": 2.8}


# ---- gt_walkable ------------------------------------------------------------------------------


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


def column(layers, rc):
    return [float(h[rc]) for h, _ in layers], [float(gr[rc]) for _, gr in layers]


def test_gt_walkable_stacks_the_floors_and_the_stairs(house):
    _, truth = house(fixture_world(), FOOT)
    t0 = time.perf_counter()
    g, layers = walkable(truth)
    assert time.perf_counter() - t0 < 0.5  # a 10 x 4 m house at 5 cm cells
    assert (g["width"], g["height"], g["origin"]) == (204, 84, [-0.1, -0.1])
    assert len(layers) == 2
    # A hall cell far from the stairwell: the hall's floor, and above it the landing's.
    hs, gs = column(layers, cell_of(g, 3.0, 3.0))
    assert hs == pytest.approx([0.0, 2.8]) and gs == [0.0, 0.0]
    # Under the bed, upstairs: only the kitchen's floor; above the refrigerator, only the bedroom's.
    hs, _ = column(layers, cell_of(g, 8.5, 1.2))
    assert hs[0] == 0.0 and math.isnan(hs[1])
    hs, _ = column(layers, cell_of(g, 9.5, 3.5))
    assert hs[0] == pytest.approx(2.8) and math.isnan(hs[1])
    # A stair cell (step 4, x 1.25..1.5): its top, one layer, grade rise / tread.
    hs, gs = column(layers, cell_of(g, 1.375, 0.65))
    assert hs[0] == pytest.approx(4 * RISE) and math.isnan(hs[1])
    assert gs[0] == pytest.approx(0.7)
    # The first step (0.175 m) is within a climb of the floor it stands on: one surface.
    hs, _ = column(layers, cell_of(g, 0.625, 0.65))
    assert hs[0] == pytest.approx(RISE) and math.isnan(hs[1])
    # Next to the north wall (face at y 3.95): within the agent radius, nothing.
    hs, _ = column(layers, cell_of(g, 3.025, 3.925))
    assert all(math.isnan(v) for v in hs)


def test_gt_walkable_is_the_agents_own_motion_test(house):
    w, truth = house(fixture_world(), FOOT)
    g, layers = walkable(truth, cell=0.25)
    cell, (ox, oy) = g["cell_m"], g["origin"]
    checked = 0
    for j in range(g["height"]):
        for i in range(g["width"]):
            x, y = ox + (i + 0.5) * cell, oy + (j + 0.5) * cell
            for h, _ in layers:
                if not math.isnan(h[j, i]):
                    assert w.place_agent(x, y, 0.0, z=float(h[j, i])) is None, (x, y, h[j, i])
                    assert w.height() == pytest.approx(float(h[j, i]), abs=1e-6)
                    checked += 1
            if math.isnan(layers[0][0][j, i]):
                assert w.place_agent(x, y, 0.0, z=0.0) is not None, (x, y)
    assert checked > 500


def test_the_l_shaped_stairs_landing_and_second_flight(house):
    w, truth = house(l_shaped(), FOOT, yaw=0)
    zs = [w.step("MOVE_FORWARD")["z"] for _ in range(11)]
    assert zs[7] == pytest.approx(1.4) and zs[-1] == pytest.approx(1.4)  # x 3.05: on the landing
    for _ in range(3):
        w.step("TURN_LEFT")
    outs = [w.step("MOVE_FORWARD") for _ in range(11)]
    assert not any(o["collided"] for o in outs)
    assert w.height() == pytest.approx(2.8) and w.pose()[1] > 3.15
    g, layers = walkable(truth)
    hs, gs = column(layers, cell_of(g, 3.0, 0.65))
    assert hs[0] == pytest.approx(1.4) and gs[0] == 0.0 and math.isnan(hs[1])
    hs, gs = column(layers, cell_of(g, 3.0, 2.275))  # the second flight's fifth step (y 2.15..2.4)
    assert hs[0] == pytest.approx(1.4 + 5 * RISE) and gs[0] == pytest.approx(0.7)


def test_gt_occupancy_of_a_house_with_storeys_is_per_floor(house):
    _, truth = house(fixture_world(), FOOT)

    def occupied(z, x, y):
        g = truth.gt_occupancy(0.05, z=z)
        occ = np.frombuffer(g["data"], np.uint8).reshape(g["height"], g["width"])
        return bool(occ[cell_of(g, x, y)])

    assert not occupied(0.0, 3.0, 3.0) and not occupied(2.8, 3.0, 3.0)
    assert not occupied(0.0, 0.625, 0.65) and occupied(0.0, 1.875, 0.65)  # the first step climbs; step 6 does not
    assert not occupied(0.0, 2.0, 3.4) and occupied(2.8, 2.0, 3.4)  # the chair is upstairs
    assert occupied(2.8, 1.875, 0.65) and not occupied(2.8, 4.375, 0.65)  # the well; its top step
    assert occupied(2.8, 2.5, 1.175)  # the railing
    assert truth.gt_occupancy(0.05)["data"] == truth.gt_occupancy(0.05, z=0.0)["data"]


def test_a_furnished_house_stands_its_models_on_their_storeys_floor(house):
    from furniture import library

    try:
        library.categories()
    except RuntimeError as err:
        pytest.fail(f"the furniture library is not set up: {err}", pytrace=False)
    import surfaces

    if not surfaces.status()["ready"]:
        pytest.fail(f"surface textures are not installed: {surfaces.status()['fix']}", pytrace=False)
    spec = dict(fixture_world(), furniture="library")
    w, truth = house(spec, [8.5, 3.3], yaw=-90, z=2.8)
    bed = next(o for o in truth.gt_objects() if o["category"] == "bed")
    assert bed["z"] == 2.8
    bodies = [b for b, cat in w.labels().items() if cat == "bed"]
    assert bodies and min(_aabb_z(w, b)[0] for b in bodies) == pytest.approx(2.8, abs=0.02)
    # The bed (y 0.4..2.0) blocks upstairs; the kitchen below walks under it.
    hit = next(o for o in (w.step("MOVE_FORWARD") for _ in range(6)) if o["collided"])
    assert "bed" in hit["blocked_by"]
    w, _ = house(spec, [8.5, 3.0], yaw=-90, z=0.0)
    assert not any(w.step("MOVE_FORWARD")["collided"] for _ in range(6))
    assert_the_stairwell_is_open(house, spec)
