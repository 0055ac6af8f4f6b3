"""Detector on frames rendered by World: the box lands where the pinhole model puts the object."""

import numpy as np
import pytest

from frames import decode, intrinsics
from perception import Detector, depth_stats


def test_rendered_box_is_detected_around_the_right_pixels(make_world, example_spec):
    w = make_world(example_spec, [6.0, 3.0], yaw=0)  # chair front face 1.25 m ahead, centred
    f = w.render()
    _, depth, seg = decode(f)
    det = Detector(w.labels(), {"profile": "clean"}, seed=0)
    (d,) = det.detect(f["seg"], f["rgb"], f["depth"], 640, 480, "chair")
    chair = next(i for i, c in w.labels().items() if c == "chair")
    vs, us = np.nonzero(seg == chair)
    assert d["box"] == [us.min(), vs.min(), us.max() + 1, vs.max() + 1]
    fx, cx, cy = intrinsics()
    z = 1.25  # 0.5 wide, 0.9 tall box; its top is 0.02 m above the camera
    expected = [cx - fx * 0.25 / z, cy - fx * 0.02 / z, cx + fx * 0.25 / z, 480]
    assert d["box"] == pytest.approx(expected, abs=3)
    u, v = (d["box"][0] + d["box"][2]) / 2, (d["box"][1] + d["box"][3]) / 2
    assert depth_stats(f["depth"], 640, 480, u, v)["median"] == pytest.approx(1.25, abs=0.02)
    assert det.detect(f["seg"], f["rgb"], f["depth"], 640, 480, "wall") == []
    assert det.detect(f["seg"], f["rgb"], f["depth"], 640, 480, "floor") == []


def test_rendered_injected_false_positive_is_far_and_off_target(make_world, example_spec):
    w = make_world(example_spec, [1.0, 1.0], yaw=30)  # the chair is visible through the door
    f = w.render()
    _, depth, seg = decode(f)
    det = Detector(w.labels(), {"profile": "clean"}, seed=0)
    (fp,) = det.detect(f["seg"], f["rgb"], f["depth"], 640, 480, "chair", inject="false_positive")
    u, v = int((fp["box"][0] + fp["box"][2]) / 2), int((fp["box"][1] + fp["box"][3]) / 2)
    assert w.labels().get(int(seg[v, u])) != "chair"
    stats = depth_stats(f["depth"], 640, 480, u, v)
    assert stats["valid"] == 25 and stats["median"] > 4.0 and stats["std"] < 0.5
