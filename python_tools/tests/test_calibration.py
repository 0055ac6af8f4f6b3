"""bench detector's calibration: matching detections to the segmentation on a hand-built
frame (counts by hand), the sensor model counted the same way, and the `calibrated` profile."""

import json

import numpy as np
import pytest

import perception
from calibration import fit as fitting
from calibration.frames import Frame
from calibration.matching import FrameTruth, classify
from calibration.measure import model_records, nanodet_records, stats, visible

W, H = 160, 120
WALL = 100  # unlabelled: walls and floor
LABELS = {1: "chair", 2: "armchair"}


def hand_frame():
    """A chair at 1 m (bin 0.5-1.5 m), an armchair at 2 m (bin 1.5-3 m), wall elsewhere."""
    seg = np.full((H, W), WALL, dtype="<i4")
    depth = np.full((H, W), 3.0, dtype="<f4")
    seg[10:60, 10:50], depth[10:60, 10:50] = 1, 1.0
    seg[10:60, 70:110], depth[10:60, 70:110] = 2, 2.0
    rendered = {"width": W, "height": H, "rgb": bytes(W * H * 3), "depth": depth.tobytes(), "seg": seg.tobytes()}
    return Frame(0, "start", rendered, [0.0, 0.0, 0.88, 0.0], LABELS)


NANODET = [
    {"label": "chair", "score": 0.6, "box": [10.0, 10.0, 50.0, 60.0]},  # hit: the chair
    {"label": "chair", "score": 0.4, "box": [70.5, 12.0, 108.0, 58.0]},  # confusion: the armchair
    {"label": "couch", "score": 0.5, "box": [120.0, 70.0, 155.0, 110.0]},  # structure: the wall
    {"label": "chair", "score": 0.3, "box": [0.0, 0.0, 60.0, 120.0]},  # loose: on the chair, too big
    {"label": "chair", "score": 0.2, "box": [10.0, 10.0, 50.0, 60.0]},  # under the reporting score
    {"label": "airplane", "score": 0.9, "box": [10.0, 10.0, 50.0, 60.0]},  # answers no query
]


def test_matching_on_a_hand_built_frame():
    f = hand_frame()
    truth = FrameTruth(f.seg(), f.depth(), f.labels)
    assert classify(truth, [10, 10, 50, 60], "chair")[:2] == ("hit", 1)
    assert classify(truth, [70, 12, 108, 58], "chair") == ("confusion", 2, "armchair")
    assert classify(truth, [120, 70, 155, 110], "sofa") == ("structure", None, None)
    assert classify(truth, [0, 0, 60, 120], "chair")[0] == "loose"

    f.raw = NANODET
    queries = ["chair", "sofa"]
    objects = visible(0, truth, queries)
    assert [(o[1], o[2]) for o in objects] == [(1, "chair"), (2, "armchair")]
    recs = nanodet_records(0, f, truth, queries)
    assert sorted(r[1:5] for r in recs) == sorted([
        ("chair", "hit", 1, "chair"), ("chair", "confusion", 2, "armchair"),
        ("sofa", "structure", None, None), ("chair", "loose", 1, "chair"),
    ])
    s = stats(1, objects, recs, queries)
    chair, sofa, pooled = s["classes"]["chair"], s["classes"]["sofa"], s["all"]
    assert chair["objects_by_bin"] == [1, 0, 0] and chair["recall_by_bin"] == [1.0, None, None]
    assert chair["detections"] == 3 and chair["precision"] == pytest.approx(1 / 3, abs=1e-4)
    assert chair["lookalike_rate"] == 1.0 and chair["lookalike_pairs"] == 1  # the armchair, as a chair
    assert chair["structure_fp"] == 0 and chair["score_quantiles"] == [0.6, 0.6, 0.6]
    assert sofa["detections"] == 1 and sofa["precision"] == 0.0 and sofa["structure_fp"] == 1
    assert sofa["lookalike_rate"] == 0.0 and sofa["lookalike_pairs"] == 1  # the armchair, never a sofa
    assert pooled["fp_per_frame"] == 1.0 and pooled["lookalike_rate"] == 0.5 and pooled["loose"] == 1
    assert pooled["recall_close"] == 1.0 and pooled["recall_far"] is None
    assert s["confusions"] == [{"reported": "chair", "object": "armchair", "count": 1, "lookalike": True}]


def test_the_sensor_model_is_counted_the_same_way():
    f = hand_frame()
    truth = FrameTruth(f.seg(), f.depth(), f.labels)
    queries = ["chair", "sofa"]
    recs = model_records([f], [truth], queries, {"profile": "clean"})
    assert [r[1:5] for r in recs] == [("chair", "hit", 1, "chair")]
    # Under `hard` every answer is still one of the four outcomes, on the same objects.
    recs = model_records([f], [truth], queries, {"profile": "hard", "lookalike_rate": 1.0, "miss_rate": 0.0, "miss_far_rate": 0.0, "occlusion_miss": 0.0})
    assert {(r[1], r[2], r[3]) for r in recs if r[2] != "structure"} >= {("chair", "hit", 1), ("chair", "confusion", 2)}


def test_calibrated_profile_is_noisy_with_fitted_rates():
    noisy, cal = perception.PROFILES["noisy"], perception.PROFILES["calibrated"]
    assert list(cal) == list(noisy)
    kind, params = perception.resolve_profile({"profile": "calibrated"})  # every range check
    assert kind == "calibrated" and params == cal
    for key, value in cal.items():
        if key in fitting.FITTED:
            assert 0.0 <= value <= 1.0, key
        else:
            assert value == noisy[key], key
    assert cal["score_min"] + cal["score_span"] <= 1.0


def test_writing_the_profile_keeps_the_file_and_other_profiles(tmp_path):
    with open(perception.PROFILES_FILE, encoding="utf-8") as f:
        text = f.read()
    path = tmp_path / "profiles.json"
    path.write_text(text, encoding="utf-8")
    # Writing the profile it already holds changes nothing.
    assert fitting.profiles_text(perception.PROFILES["calibrated"], path=str(path)) == text
    changed = dict(perception.PROFILES["calibrated"], miss_rate=0.123)
    out = fitting.profiles_text(changed, path=str(path))
    cut = text.index('    "calibrated": {')
    assert out[:cut] == text[:cut]  # clean, noisy, hard byte for byte
    assert json.loads(out)["profiles"]["calibrated"]["miss_rate"] == 0.123
    with pytest.raises(ValueError, match="lacks"):
        fitting.profiles_text({"miss_rate": 0.1}, path=str(path))


def test_bisection_finds_the_rate():
    assert fitting.bisect(lambda x: x * x, 0.25) == pytest.approx(0.5, abs=1e-6)
    assert fitting.bisect(lambda x: 1 - x, 0.3, increasing=False) == pytest.approx(0.7, abs=1e-6)
    assert fitting.bisect(lambda x: x, None) is None
