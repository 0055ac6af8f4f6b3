"""Camera: metric z-depth, the ARCH.md pinhole model, segmentation ids and the frame format."""

import os
import sys

import numpy as np
import pytest

from conftest import EMPTY_ROOM
from frames import decode, intrinsics


def test_frame_format(make_world, example_spec):
    w = make_world(example_spec, [6.0, 3.0], yaw=0)
    f = w.render()
    assert (f["width"], f["height"]) == (640, 480)
    assert len(f["rgb"]) == 640 * 480 * 3 and len(f["depth"]) == 640 * 480 * 4 and len(f["seg"]) == 640 * 480 * 4
    rgb, depth, seg = decode(f)
    assert depth.min() >= 0.1 and depth.max() <= 5.0
    # Looking over the 2.5 m walls: sky is background (-1) with no return (5.0).
    assert seg[0, 320] == -1 and depth[0, 320] == pytest.approx(5.0)
    assert rgb.std() > 5  # not a blank image


def test_depth_to_a_wall_two_metres_away(make_world):
    w = make_world(EMPTY_ROOM, [2.05, 2.0], yaw=180)  # inner face of the x = 0 wall is at 0.05
    _, depth, _ = decode(w.render())
    assert depth[240, 320] == pytest.approx(2.0, abs=0.02)
    # z-depth, not ray length: off-axis pixels on the same flat wall read the same distance
    # (ray length at column 80 would be ~2.33 m).
    assert depth[100, 80] == pytest.approx(2.0, abs=0.02)
    assert depth[380, 560] == pytest.approx(2.0, abs=0.02)


def test_projection_matches_the_pinhole_contract(make_world):
    # A thin 0.4 x 0.4 panel facing the camera, its front face 2.0 m ahead, 0.3..0.7 m left.
    panel = {"category": "panel", "shape": "box", "size": [0.02, 0.4, 0.4], "at": [3.01, 2.5], "color": [0.9, 0.1, 0.1]}
    w = make_world(dict(EMPTY_ROOM, objects=[panel]), [1.0, 2.0], yaw=0)
    _, depth, seg = decode(w.render())
    (body,) = w.labels()
    vs, us = np.nonzero(seg == body)
    f, cx, cy = intrinsics()
    z = 2.0
    expect_u = (cx + f * (-0.7) / z, cx + f * (-0.3) / z)  # x_c = -(lateral left offset)
    expect_v = (cy + f * (0.88 - 0.4) / z, cy + f * (0.88 - 0.0) / z)  # y_c = 0.88 - height
    assert us.min() == pytest.approx(expect_u[0], abs=2) and us.max() + 1 == pytest.approx(expect_u[1], abs=2)
    assert vs.min() == pytest.approx(expect_v[0], abs=2) and vs.max() + 1 == pytest.approx(expect_v[1], abs=2)
    # Back-projecting the panel's pixels lands on its front face x = 3.0.
    d = depth[vs, us]
    assert np.median(1.0 + d) == pytest.approx(3.0, abs=0.02)


def test_segmentation_ids_map_to_labels(make_world, example_spec):
    w = make_world(example_spec, [6.0, 3.0], yaw=0)
    labels = w.labels()
    assert sorted(labels.values()) == ["chair", "plant", "table"]
    _, _, seg = decode(w.render())
    # Pixel (320, 300) looks at the chair's front face (height ~0.69 m, 1.25 m ahead).
    assert labels[int(seg[300, 320])] == "chair"
    visible = set(np.unique(seg).tolist())
    structure = visible - set(labels) - {-1}
    assert structure, "walls and floor must appear with their own (unlabelled) ids"
    assert all(i not in labels for i in structure)


def test_gt_objects(open_world, example_spec):
    w, truth = open_world(example_spec, [1.0, 1.0])
    objs = {o["category"]: o for o in truth.gt_objects()}
    assert {o["id"]: o["category"] for o in objs.values()} == w.labels()
    assert objs["chair"]["at"] == pytest.approx([7.5, 3.0]) and objs["chair"]["half_extents"] == pytest.approx([0.25, 0.25])
    assert objs["plant"]["half_extents"] == pytest.approx([0.2, 0.2])
    # The table is 1.5 x 1.0, turned 90 deg: long side along y.
    assert objs["table"]["at"] == pytest.approx([2.0, 2.0], abs=0.01)
    assert objs["table"]["half_extents"] == pytest.approx([0.5, 0.75], abs=0.01)


def test_gt_occupancy_marks_walls_objects_and_free_space(open_world, example_spec):
    _, truth = open_world(example_spec, [1.0, 1.0])
    occ = truth.gt_occupancy(0.05)
    assert (occ["width"], occ["height"]) == (184, 84)  # 9.1 x 4.1 m of walls + one cell each side
    assert occ["origin"] == pytest.approx([-0.1, -0.1])
    grid = np.frombuffer(occ["data"], dtype=np.uint8).reshape(occ["height"], occ["width"])

    def at(x, y):
        return int(grid[int((y - occ["origin"][1]) // 0.05), int((x - occ["origin"][0]) // 0.05)])

    assert at(4.97, 1.0) == 1 and at(5.03, 1.0) == 1  # the shared wall x 4.95..5.05
    assert at(4.93, 1.0) == 0 and at(5.07, 1.0) == 0  # cells that only touch it are free
    assert at(5.0, 2.0) == 0  # the door
    assert at(0.0, 2.0) == 1 and at(2.0, 4.0) == 1  # outer walls
    assert at(3.5, 0.5) == 0  # open floor
    assert at(7.5, 3.0) == 1 and at(7.17, 3.0) == 0  # chair x 7.25..7.75
    assert at(2.0, 2.7) == 1 and at(2.62, 2.0) == 0  # rotated table: y 1.25..2.75, x 1.5..2.5
    assert at(1.0, 3.5) == 1  # plant
    assert grid[0].sum() == 0 and grid[:, 0].sum() == 0  # the margin is outside every wall
    with pytest.raises(ValueError, match="cell_m must be a positive number"):
        truth.gt_occupancy(0)


def test_worlds_are_independent_and_deterministic(open_world, make_world, example_spec):
    a, truth = open_world(example_spec, [1.0, 1.0], yaw=30)
    b = make_world(example_spec, [1.0, 1.0], yaw=30)
    first = a.render()
    assert b.render() == first
    b.close()
    assert a.render() == first  # closing one client leaves the other intact
    assert all(type(v) is float for o in truth.gt_objects() for v in o["at"] + o["half_extents"])


def test_the_agents_world_holds_no_ground_truth(open_world, example_spec):
    w, truth = open_world(example_spec, [1.0, 1.0])
    assert [a for a in dir(w) if a.startswith("gt_")] == []
    assert not hasattr(w, "layout"), "the parsed layout lists every object with its position"
    assert all(not isinstance(v, type(truth)) for v in vars(w).values())
    # Nothing the World keeps lists categories with positions (labels map body ids only).
    assert all(not (isinstance(v, list) and v and isinstance(v[0], dict)) for v in vars(w).values())
    assert {o["category"] for o in truth.gt_objects()} == {"chair", "plant", "table"}


def test_render_returns_when_the_eye_lies_in_the_plane_of_a_face():
    # TinyRenderer loops forever when the eye sits exactly in the plane of a face it sees
    # edge-on; here the chair's back face is the plane y = 2.025 through the eye (a pose of
    # the generated val suite hung like this). Run in a child so a hang fails, not blocks.
    import subprocess
    import textwrap

    code = textwrap.dedent(
        """
        from world import World
        spec = {"rooms": [{"name": "bedroom", "type": "bedroom", "min": [0.0, 0.0], "max": [4.6, 2.7]}],
                "objects": [{"category": "chair", "shape": "box", "size": [0.45, 0.45, 0.9],
                             "at": [1.15, 1.8], "yaw": 0.0}]}
        w = World(spec, {"at": [4.25, 2.025], "yaw": -90.0}, {})
        f = w.render()
        print("rendered", f["width"], f["height"])
        """
    )
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=here, capture_output=True, text=True, timeout=60
    )
    assert out.returncode == 0, out.stderr
    assert "rendered 640 480" in out.stdout


def test_map_depth_frames_are_every_fourth_pixel_of_the_full_frame(make_world, example_spec):
    w = make_world(example_spec, [6.0, 3.0], yaw=150)
    _, full, _ = decode(w.render())
    f = w.render_depth(4)
    assert (f["width"], f["height"], f["scale"]) == (160, 120, 4) and len(f["depth"]) == 160 * 120 * 4
    small = np.frombuffer(f["depth"], dtype="<f4").reshape(120, 160)
    assert np.abs(full[::4, ::4] - small).max() < 1e-3
    for bad in (0, 3, 2.0, True):
        with pytest.raises(ValueError, match="scale must be a positive integer dividing 640x480"):
            w.render_depth(bad)
    with pytest.raises(ValueError, match="EGL is not active"):
        w.render_depth(4, egl=True)


def test_renderer_choice_is_checked_and_reported(make_world, example_spec):
    assert make_world(example_spec, [1.0, 1.0]).renderer_status() == {
        "requested": "tiny", "active": "tiny", "reason": "sim.renderer: tiny"}
    with pytest.raises(ValueError, match=r"sim\.renderer: expected one of auto, tiny, egl, got 'gpu'"):
        make_world(example_spec, [1.0, 1.0], renderer="gpu")


def test_egl_draws_what_tinyrenderer_draws_and_prints_nothing(make_world, example_spec, capfd):
    import renderer

    if renderer.plugin_path() is None:
        pytest.skip("this pybullet wheel has no EGL plugin")
    w = make_world(example_spec, [6.0, 2.0], yaw=180, renderer="auto")
    status = w.renderer_status()
    if status["active"] != "egl":
        pytest.skip(status["reason"])  # no libEGL/Mesa here: auto fell back, which is the point
    t = make_world(example_spec, [6.0, 2.0], yaw=180)
    (_, de, se), (_, dt, st) = decode(w.render()), decode(t.render())
    depth_ok, seg_ok = renderer.agreement((dt, st), (de, se), 5.0)
    assert depth_ok >= 0.99 and seg_ok >= 0.99, (depth_ok, seg_ok)
    assert set(w.labels()) & set(np.unique(se).tolist()), "an object is in view"
    w.close()
    out, _ = capfd.readouterr()
    assert out == "", "the EGL plugin's messages must not reach stdout"
