"""The example user tool on synthetic depth: what the harness passes as `context`."""

import importlib.util
import os

import numpy as np

TOOL = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools", "free_space_ahead.py")


def load():
    spec = importlib.util.spec_from_file_location("free_space_ahead", TOOL)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def context(depth, fresh=True):
    depth = np.asarray(depth, dtype="<f4")
    depth.setflags(write=False)  # the harness hands over read-only arrays
    return {"observation_id": "ob-000001", "observation_fresh": fresh, "step": 12, "depth": depth}


def test_a_wall_at_one_metre_is_clear_for_less_and_blocked_for_more():
    tool = load()
    wall = np.full((480, 640), 1.0)
    out = tool.run({"within_m": 0.8}, context(wall))
    m = out["measurements"]
    assert m["median_depth_m"] == 1.0 and m["clear"] is True
    assert out["evidence_ids"] == ["ob-000001"]
    assert tool.run({"within_m": 1.5}, context(wall))["measurements"]["clear"] is False


def test_a_small_obstacle_in_the_window_blocks_the_way_but_not_the_median():
    tool = load()
    depth = np.full((480, 640), 4.0)
    depth[230:250, 300:340] = 0.6  # 20 x 40 px inside the central 96 x 128 window
    m = tool.run({"within_m": 1.0}, context(depth))["measurements"]
    assert m["median_depth_m"] == 4.0
    assert abs(m["near_depth_m"] - 0.6) < 1e-6
    assert m["clear"] is False
    # Outside the window it does not matter.
    depth = np.full((480, 640), 4.0)
    depth[0:20, 0:40] = 0.6
    assert tool.run({"within_m": 1.0}, context(depth))["measurements"]["clear"] is True


def test_no_frame_or_a_stale_frame_is_a_failure_not_a_guess():
    tool = load()
    out = tool.run({}, {"observation_id": None, "observation_fresh": False})
    assert out["status"] == "failed" and out["failure"]["type"] == "no_observation"
    out = tool.run({}, context(np.ones((48, 64)), fresh=False))
    assert out["failure"]["type"] == "stale_observation"
