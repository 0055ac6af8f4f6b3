"""Detector (clean, noisy, injected faults), profiles, vocabulary and depth_stats on hand-made frames."""

import json

import numpy as np
import pytest

from perception import PROFILES, PROFILES_FILE, Detector, depth_stats, resolve_profile
from vocabulary import ALIASES, LOOKALIKES, VOCABULARY_FILE, canonical, is_lookalike, matches

W, H = 160, 120
WALL = 100  # an unlabelled structure id (what World gives walls)


def frame(blocks, wall_depth=3.0):
    """seg/rgb/depth bytes: wall everywhere, each block (id, x1, y1, x2, y2, depth) painted on."""
    seg = np.full((H, W), WALL, dtype="<i4")
    depth = np.full((H, W), wall_depth, dtype="<f4")
    for body, x1, y1, x2, y2, d in blocks:
        seg[y1:y2, x1:x2] = body
        depth[y1:y2, x1:x2] = d
    rgb = np.zeros((H, W, 3), dtype=np.uint8)
    return seg.tobytes(), rgb.tobytes(), depth.tobytes(), W, H


def test_clean_box_covers_exactly_the_object_pixels():
    det = Detector({1: "chair", 2: "plant"}, {"profile": "clean"}, seed=0)
    out = det.detect(*frame([(1, 30, 40, 60, 90, 1.5), (2, 100, 10, 130, 50, 2.0)]), "chair")
    assert len(out) == 1
    assert out[0]["category"] == "chair"
    assert out[0]["box"] == [30, 40, 60, 90]  # x2, y2 exclusive
    assert out[0]["area_px"] == 30 * 50
    assert 0.5 <= out[0]["score"] <= 0.95


def test_small_and_split_objects():
    det = Detector({1: "chair"}, {"profile": "clean"}, seed=0)
    assert det.detect(*frame([(1, 10, 10, 20, 20, 1.0)]), "chair") == []  # 100 px < 150
    out = det.detect(*frame([(1, 10, 10, 30, 30, 1.0), (1, 80, 10, 110, 40, 1.0)]), "chair")
    assert sorted(d["box"] for d in out) == [[10, 10, 30, 30], [80, 10, 110, 40]]
    assert out[0]["area_px"] == 900  # bigger component, higher score, first


@pytest.mark.parametrize(
    "query, category",
    [("sofa", "couch"), ("Couch", "sofa"), ("tv", "television"), ("monitor", "tv"), ("potted plant", "plant"),
     ("painting", "picture"), ("picture frame", "painting"), ("the chairs", "chair"), ("red chair", "chair"),
     ("Dining_Table", "table"), ("fridge", "refrigerator")],
)
def test_aliases_match(query, category):
    assert matches(query, category)
    det = Detector({7: category}, {"profile": "clean"}, seed=0)
    out = det.detect(*frame([(7, 20, 20, 60, 60, 1.0)]), query)
    assert [d["box"] for d in out] == [[20, 20, 60, 60]] and out[0]["category"] == query


@pytest.mark.parametrize("query, category", [("chair", "armchair"), ("arm chair", "chair"), ("tv", "picture"), ("table", "desk"), ("plant", "chair")])
def test_non_matches(query, category):
    assert not matches(query, category)
    det = Detector({7: category}, {"profile": "clean"}, seed=0)
    assert det.detect(*frame([(7, 20, 20, 60, 60, 1.0)]), query) == []


def test_lookalike_table():
    assert canonical("arm chair") == "armchair"
    assert is_lookalike("chair", "armchair") and is_lookalike("television", "painting")
    assert not is_lookalike("chair", "plant")


def test_noisy_lookalike_is_reported_as_the_query():
    profile = {"profile": "noisy", "miss_rate": 0.0, "false_positive_rate": 0.0, "lookalike_rate": 1.0}
    f = frame([(1, 30, 30, 70, 80, 2.0), (2, 100, 30, 120, 80, 2.0)])
    outs = [Detector({1: "armchair", 2: "plant"}, profile, seed).detect(*f, "chair") for seed in range(20)]
    # Every look-alike is confusable at rate 1; only a view that gives it away hides it.
    assert sum(bool(o) for o in outs) >= 12
    for out in outs:
        assert all(d["box"] == [30, 30, 70, 80] and d["category"] == "chair" for d in out)
    none = {"profile": "noisy", "miss_rate": 0.0, "false_positive_rate": 0.0, "lookalike_rate": 0.0}
    assert all(Detector({1: "armchair"}, none, seed).detect(*f, "chair") == [] for seed in range(20))


def test_noisy_rates_at_the_extremes():
    blocks = [(1, 30, 30, 70, 80, 2.0), (2, 100, 70, 130, 110, 2.0)]
    miss_all = Detector({1: "chair", 2: "plant"}, {"profile": "noisy", "miss_rate": 1.0, "false_positive_rate": 0.0, "lookalike_rate": 0.0}, 0)
    assert miss_all.detect(*frame(blocks), "chair") == []
    fp_all = Detector({1: "chair", 2: "plant"}, {"profile": "noisy", "miss_rate": 0.0, "false_positive_rate": 1.0, "lookalike_rate": 0.0}, 0)
    seg = np.frombuffer(frame(blocks)[0], dtype="<i4").reshape(H, W)
    out = fp_all.detect(*frame(blocks), "chair")
    assert [d["box"] for d in out].count([30, 30, 70, 80]) == 1
    fps = [d for d in out if d["box"] != [30, 30, 70, 80]]
    assert len(fps) >= 4  # the wall offers a candidate patch in most grid cells
    for fp in fps:
        u, v = fp["anchor"]
        assert fp["category"] == "chair" and seg[v, u] == WALL  # on structure, never an object


def test_noisy_answers_are_a_function_of_seed_and_view_not_of_call_order():
    profile = {"profile": "noisy", "miss_rate": 0.3, "false_positive_rate": 0.2, "lookalike_rate": 0.5}
    labels = {1: "chair", 2: "armchair", 3: "plant"}
    f = frame([(1, 10, 10, 50, 60, 2.0), (2, 60, 10, 100, 60, 2.5), (3, 110, 70, 150, 110, 1.0)])
    det = Detector(labels, profile, 7)
    first = det.detect(*f, "chair")
    assert all(det.detect(*f, "chair") == first for _ in range(5))  # looking again: same answer
    runs = [Detector(labels, profile, seed).detect(*f, "chair") for seed in range(30)]
    assert runs[7] == first
    # Across episodes (seeds) the noise really happens: misses, extra boxes, and both kinds.
    assert any(all(d["box"] != [10, 10, 50, 60] for d in x) for x in runs)
    assert any(len(x) > 1 for x in runs)


def test_profiles_come_from_the_shared_data_file():
    with open(PROFILES_FILE, encoding="utf-8") as fh:
        table = json.load(fh)["profiles"]
    assert PROFILES == table and set(table) == {"clean", "noisy", "hard", "calibrated"}
    assert all(set(p) == set(table["clean"]) for p in table.values())
    kind, params = resolve_profile({"profile": "noisy", "miss_rate": 0.5, "depth_noise_m": None})
    assert kind == "noisy" and params == dict(table["noisy"], miss_rate=0.5)
    assert resolve_profile({"profile": "clean", "miss_rate": 0.5}) == ("clean", table["clean"])
    assert resolve_profile(None) == ("clean", table["clean"])
    with pytest.raises(ValueError, match="perception.blur: unknown parameter"):
        resolve_profile({"profile": "noisy", "blur": 1.0})
    with pytest.raises(ValueError, match="perception.lookalike_rate: expected a finite number"):
        resolve_profile({"profile": "noisy", "lookalike_rate": "high"})
    with pytest.raises(ValueError, match="perception.verifier_error_close: must be <= verifier_error_far"):
        resolve_profile({"profile": "noisy", "verifier_error_close": 0.9})


def test_vocabulary_comes_from_the_shared_data_file():
    with open(VOCABULARY_FILE, encoding="utf-8") as fh:
        data = json.load(fh)
    assert ALIASES == data["aliases"] and LOOKALIKES == data["lookalikes"]
    # What the generator draws targets from resolves, here, to the category it means.
    for name, canon in data["open_vocabulary"]:
        assert canonical(name) == canon, name
    for canon in data["objectnav_categories"]:
        assert canonical(canon) == canon


def test_clean_ignores_rates():
    det = Detector({1: "chair"}, {"profile": "clean", "miss_rate": 1.0, "false_positive_rate": 1.0}, 0)
    assert len(det.detect(*frame([(1, 30, 30, 70, 80, 2.0)]), "chair")) == 1


def test_injected_false_positive_sits_on_the_far_surface():
    # Target near (1 m), a far wall region at 4.6 m on the right, nearer wall (3 m) elsewhere.
    seg, rgb, depth, _, _ = frame([(1, 10, 40, 40, 100, 1.0), (WALL, 90, 0, 160, 60, 4.6)])
    det = Detector({1: "chair"}, {"profile": "clean"}, seed=0)
    (fp,) = det.detect(seg, rgb, depth, W, H, "chair", inject="false_positive")
    assert fp["category"] == "chair" and fp["score"] >= 0.8
    x1, y1, x2, y2 = fp["box"]
    assert 90 <= x1 < x2 <= 160 and 0 <= y1 < y2 <= 60
    u, v = (x1 + x2) / 2, (y1 + y2) / 2
    stats = depth_stats(depth, W, H, u, v)
    assert stats["median"] == pytest.approx(4.6) and stats["std"] == pytest.approx(0.0, abs=1e-6)


def test_injected_false_positive_without_far_wall_uses_farthest_region():
    seg, rgb, depth, _, _ = frame([(1, 10, 40, 40, 100, 1.0), (WALL, 100, 60, 140, 100, 3.4)], wall_depth=2.0)
    (fp,) = Detector({1: "chair"}, {}, 0).detect(seg, rgb, depth, W, H, "chair", inject="false_positive")
    x1, y1, x2, y2 = fp["box"]
    assert 100 <= x1 and x2 <= 140 and 60 <= y1 and y2 <= 100


def test_injected_miss_and_bad_inputs():
    det = Detector({1: "chair"}, {"profile": "clean"}, seed=0)
    f = frame([(1, 30, 30, 70, 80, 2.0)])
    assert det.detect(*f, "chair", inject="miss") == []
    with pytest.raises(ValueError, match="unknown inject 'explode'"):
        det.detect(*f, "chair", inject="explode")
    with pytest.raises(ValueError, match="seg: expected 19200 values"):
        det.detect(f[0][:-4], *f[1:], "chair")
    with pytest.raises(ValueError, match="query must name"):
        det.detect(*f, "  the ")
    with pytest.raises(ValueError, match=r"unknown profile 'fuzzy' \(expected clean \| noisy \| hard \| calibrated\)"):
        Detector({}, {"profile": "fuzzy"}, 0)
    with pytest.raises(ValueError, match="miss_rate: must be in 0..1"):
        Detector({}, {"profile": "noisy", "miss_rate": 2}, 0)


def depth_bytes(arr):
    return np.asarray(arr, dtype="<f4").tobytes()


def test_depth_stats_matches_hand_computation():
    d = np.full((7, 9), 4.0)
    d[1:6, 2:7] = (1.0 + 0.1 * np.arange(25)).reshape(5, 5)  # 1.0 .. 3.4 around (u=4, v=3)
    out = depth_stats(depth_bytes(d), 9, 7, 4, 3)
    assert out["median"] == pytest.approx(2.2, abs=1e-6)
    assert out["std"] == pytest.approx(0.1 * np.sqrt((25**2 - 1) / 12), abs=1e-6)  # 0.72111
    assert out["valid"] == 25
    # Fractional pixel coordinates (a box centre) select the pixel that contains them.
    assert depth_stats(depth_bytes(d), 9, 7, 4.7, 3.2) == out


def test_depth_stats_validity_borders_and_noise():
    d = np.full((5, 5), 2.0)
    d[0, :] = 5.0  # no return
    d[1, 0] = 0.1  # at the minimum: not strictly inside
    out = depth_stats(depth_bytes(d), 5, 5, 2, 2)
    assert out["valid"] == 25 - 5 - 1
    assert out["median"] == pytest.approx(2.0)
    corner = depth_stats(depth_bytes(d), 5, 5, -3, -3, k=3)  # clamped to (0, 0): a 2 x 2 patch
    assert corner["valid"] == 1 and corner["median"] == pytest.approx((2.0 + 5.0) / 2, abs=1e-6)  # 0.1, 2, 5, 5
    noisy = depth_stats(depth_bytes(d), 5, 5, 2, 2, noise_m=0.05, seed=3)
    assert noisy == depth_stats(depth_bytes(d), 5, 5, 2, 2, noise_m=0.05, seed=3)
    assert noisy != out and noisy["valid"] == out["valid"] and 0.0 < abs(noisy["median"] - 2.0) < 0.1
    with pytest.raises(ValueError, match="k must be a positive odd integer"):
        depth_stats(depth_bytes(d), 5, 5, 2, 2, k=4)
    with pytest.raises(ValueError, match="depth: expected 25 values"):
        depth_stats(depth_bytes(d)[:-4], 5, 5, 2, 2)
