"""The size check's arithmetic on hand-made depth frames (values computed by hand), its
verdicts and reasons, and the catalog ranges it reads (the real furniture index)."""

import math

import numpy as np
import pytest

import size_check
from size_check import focal_px, judge, measure, width_from_depth

W, H = 640, 480
HFOV_90 = 90.0  # fx = 320 px: easy to compute by hand
EYE_M = 0.88


def plane_frame(box, near_m=2.0, far_m=4.0):
    """A wall at far_m with a fronto-parallel block at near_m over box [x1, y1, x2, y2)."""
    d = np.full((H, W), far_m, np.float32)
    x1, y1, x2, y2 = box
    d[y1:y2, x1:x2] = near_m
    return d


def test_focal_length_and_width_from_depth_by_hand():
    assert focal_px(640, 90.0) == pytest.approx(320.0)
    assert focal_px(640, 79.0) == pytest.approx(320.0 / math.tan(math.radians(39.5)))
    # 100 px at 2 m with fx 320: 100 * 2 / 320 = 0.625 m.
    assert width_from_depth(100, 2.0, 320.0) == pytest.approx(0.625)


def test_measure_a_block_by_hand():
    # Block over columns 270..369 and rows 200..299 at 2 m; the box is looser (the wall
    # shows around it) and the wall is not the object.
    depth = plane_frame((270, 200, 370, 300))
    m = measure(depth, [250, 180, 390, 320], HFOV_90, EYE_M)
    assert m["width_m"] == pytest.approx(0.625, abs=1e-3)  # 100 px * 2 m / 320 px
    # Top edge, row 200: 0.88 - (200 - 240) * 2 / 320 = 1.13 m; bottom edge, row 300:
    # 0.88 - (300 - 240) * 2 / 320 = 0.505 m.
    assert m["top_m"] == pytest.approx(1.13, abs=1e-3)
    assert m["height_m"] == pytest.approx(0.625, abs=1e-3)
    assert m["depth_m"] == pytest.approx(2.0)
    assert not m["width_cut"] and not m["height_cut"] and m["pixels"] == 100 * 100


def test_a_box_at_the_side_edge_measures_a_lower_bound():
    depth = plane_frame((0, 200, 100, 300))
    m = measure(depth, [0, 190, 110, 310], HFOV_90, EYE_M)
    assert m["width_cut"] and not m["height_cut"]
    assert m["width_m"] == pytest.approx(0.625, abs=1e-3)


def test_a_box_without_returns_is_not_measured():
    depth = np.full((H, W), 5.0, np.float32)  # all at the clip: no return
    assert measure(depth, [100, 100, 200, 200], HFOV_90, EYE_M) is None
    assert judge(None, "chair", {"chair": {"width_m": [0.3, 1.0], "height_m": [0.5, 1.0], "models": 9}}, size_check.TOLERANCE) is None


RANGES = {
    "chair": {"width_m": [0.38, 0.71], "height_m": [0.47, 1.18], "models": 39},
    "tv": {"width_m": [0.14, 0.79], "height_m": [0.5, 0.51], "models": 2},
}


def size(width, height, width_cut=False, height_cut=False):
    return {"width_m": width, "height_m": height, "top_m": height, "depth_m": 2.0, "width_cut": width_cut, "height_cut": height_cut, "pixels": 999}


def test_judge_refuses_what_no_model_of_the_category_measures_and_says_why():
    tol = {"over": 0.1, "under": 0.2}
    assert judge(size(1.92, 0.8), "chair", RANGES, tol) == "the object is 1.92 m wide; chairs in the catalog are 0.38-0.71 m wide"
    assert judge(size(0.6, 1.4), "chair", RANGES, tol) == "the object is 1.40 m tall; chairs in the catalog are 0.47-1.18 m tall"
    # Within the tolerance: 0.77 <= 0.71 * 1.1.
    assert judge(size(0.77, 0.8), "chair", RANGES, tol) is None
    # Too small refuses only with the whole object in view, below min * (1 - under).
    assert judge(size(0.29, 0.8), "chair", RANGES, tol) == "the object is only 0.29 m wide; chairs in the catalog are 0.38-0.71 m wide"
    assert judge(size(0.29, 0.8, width_cut=True), "chair", RANGES, tol) is None
    assert judge(size(0.29, 0.8), "chair", RANGES, {"over": 0.1, "under": None}) is None


def test_a_cut_box_refuses_only_when_its_lower_bound_is_too_big():
    tol = {"over": 0.0, "under": 0.2}
    assert judge(size(1.5, 0.8, width_cut=True), "chair", RANGES, tol) == "the object is at least 1.50 m wide; chairs in the catalog are 0.38-0.71 m wide"
    assert judge(size(0.6, 0.8, width_cut=True), "chair", RANGES, tol) is None


def test_categories_with_few_models_or_no_range_are_not_judged():
    assert RANGES["tv"]["models"] < size_check.MIN_MODELS
    assert judge(size(1.2, 1.0), "tv", RANGES, size_check.TOLERANCE) is None
    assert judge(size(9.0, 9.0), "lamp", RANGES, size_check.TOLERANCE) is None


def test_catalog_ranges_come_from_the_index_dimensions():
    from furniture import library

    if not library.status()["ready"]:
        pytest.fail(library.status()["message"], pytrace=False)
    ranges = library.size_ranges({"chair", "sofa"})
    assert set(ranges) == {"chair", "sofa"}
    chairs = library.entries("chair")
    assert ranges["chair"]["models"] == len(chairs)
    lo = min(min(m["dimensions_m"][:2]) for m in chairs)
    hi = max(math.hypot(*m["dimensions_m"][:2]) for m in chairs)
    assert ranges["chair"]["width_m"] == [round(lo, 3), round(hi, 3)]
    assert ranges["chair"]["height_m"] == [round(min(m["dimensions_m"][2] for m in chairs), 3), round(max(m["dimensions_m"][2] for m in chairs), 3)]
    # What the check relies on: sofas are wider than the widest chair seen edge-on.
    assert max(m["dimensions_m"][0] for m in library.entries("sofa")) > ranges["chair"]["width_m"][1]
