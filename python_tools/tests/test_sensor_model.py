"""The noisy sensor model on frames rendered by World: persistent look-alike confusion,
confidence rising with apparent size, view-dependent structure false positives, misses that
grow with distance and occlusion, a verifier far better than the detector close up (never
perfect), depth noise and holes, all deterministic under the seed.

Frames are 320 x 240 to keep the many detector calls cheap; the model is resolution-free.
"""

import math

import numpy as np
import pytest

from frames import decode
from perception import PROFILES, Detector

W, H = 320, 240
SIM = {"image_width": W, "image_height": H}
NOISY = {"profile": "noisy"}

ROOM = {"name": "hall", "type": "living_room", "min": [0, 0], "max": [9, 6]}


def obj(category, at, size, color=(0.5, 0.3, 0.2)):
    return {"category": category, "shape": "box", "size": list(size), "at": list(at), "yaw": 0, "color": list(color)}


ARMCHAIR = obj("armchair", [4.5, 3.0], [0.85, 0.85, 0.95], (0.6, 0.25, 0.2))
CHAIR = obj("chair", [4.5, 3.0], [0.45, 0.45, 0.9])
FAR_CHAIR = obj("chair", [6.5, 3.0], [0.45, 0.45, 0.9])


def scene(*objects):
    return {"rooms": [ROOM], "objects": list(objects)}


def view(make_world, spec, at, yaw_deg):
    """(world, frame) with the camera at `at` facing yaw_deg, its pose remembered as it is
    when the episode's noisy sensors exist before the first render."""
    w = make_world(spec, at, yaw=yaw_deg, **SIM)
    w.remember_camera_poses()
    return w, w.render()


def facing(centre, radius, azimuth_deg):
    """A camera pose `radius` from centre at azimuth_deg, looking at it."""
    a = math.radians(azimuth_deg)
    at = [centre[0] + radius * math.cos(a), centre[1] + radius * math.sin(a)]
    return at, (azimuth_deg + 180.0) % 360.0


def detect(world, frame, query, seed, profile=NOISY):
    det = Detector(world.labels(), profile, seed, world=world)
    return det.detect(frame["seg"], frame["rgb"], frame["depth"], W, H, query)


def body_of(world, category):
    return next(i for i, c in world.labels().items() if c == category)


def on_body(dets, seg, body):
    """The boxes whose anchor (a pixel of the mask) lies on `body`."""
    return [d for d in dets if seg[d["anchor"][1], d["anchor"][0]] == body]


def test_the_same_view_gives_the_same_answer_and_the_seed_decides(make_world):
    w, f = view(make_world, scene(ARMCHAIR, obj("chair", [7.0, 1.5], [0.45, 0.45, 0.9])), [1.5, 3.0], 0)
    runs = {seed: [detect(w, f, "chair", seed) for _ in range(2)] for seed in range(12)}
    assert all(a == b for a, b in runs.values())
    # A second detector with the same seed (a rerun of the episode) agrees too.
    assert detect(w, f, "chair", 3) == runs[3][0]
    assert len({repr(a) for a, _ in runs.values()}) > 2  # seeds really differ
    det = Detector(w.labels(), NOISY, 5, world=w)
    box = [100, 80, 220, 200]
    assert det.verify(f["seg"], f["rgb"], f["depth"], W, H, box, "chair") == det.verify(f["seg"], f["rgb"], f["depth"], W, H, box, "chair")
    a = det.depth_stats(f["depth"], W, H, 160, 120)
    assert a == det.depth_stats(f["depth"], W, H, 160, 120)


def test_a_confusable_lookalike_is_the_target_from_most_angles_and_nearby_views_agree(make_world):
    spec = scene(ARMCHAIR)
    views = [view(make_world, spec, *facing(ARMCHAIR["at"], 2.2, az)) for az in range(0, 360, 15)]
    body = body_of(views[0][0], "armchair")
    seen, agree, pairs, confusable = [], 0, 0, 0
    for seed in range(30):
        probe = Detector(views[0][0].labels(), NOISY, seed)
        reported = []
        for w, f in views:
            _, _, seg = decode(f)
            reported.append(bool(on_body(detect(w, f, "chair", seed), seg, body)))
        if not probe._confusable(body, "chair"):
            assert not any(reported), f"seed {seed}: a look-alike the detector does not confuse was reported"
            continue
        confusable += 1
        seen.append(np.mean(reported))
        agree += sum(a == b for a, b in zip(reported, reported[1:] + reported[:1]))
        pairs += len(reported)
    assert confusable >= 12  # lookalike_rate 0.7 of 30 objects-episodes
    assert np.mean(seen) >= 0.6  # "a chair" from most angles
    # Views 15 degrees (0.6 m) apart agree far more than fresh coins would (p^2 + (1-p)^2).
    p = np.mean(seen)
    assert agree / pairs >= 0.85 > p**2 + (1 - p) ** 2


def test_confidence_rises_with_apparent_size(make_world):
    spec = scene(CHAIR)
    # Walking straight at the chair: the same side of it, only the distance changes.
    frames = [view(make_world, spec, [CHAIR["at"][0] - d, CHAIR["at"][1]], 0) for d in (4.0, 3.2, 2.5, 1.9, 1.4)]
    body = body_of(frames[0][0], "chair")
    checked = 0
    for seed in range(15):
        hits = []
        for w, f in frames:
            _, _, seg = decode(f)
            mine = on_body(detect(w, f, "chair", seed), seg, body)
            if mine:
                hits.append((mine[0]["area_px"], mine[0]["score"]))
        if len(hits) >= 3:
            checked += 1
            areas, scores = zip(*hits)
            assert list(areas) == sorted(areas)
            # Strictly rising until the box covers score_full_area of the frame, then flat.
            full = PROFILES["noisy"]["score_full_area"] * W * H
            for (a0, s0), (a1, s1) in zip(hits, hits[1:]):
                assert s1 > s0 if a0 < full else s1 == s0, f"seed {seed}: {hits}"
    assert checked >= 10


def test_misses_grow_with_distance_and_occlusion(make_world):
    spec = scene(FAR_CHAIR)
    rate = {}
    for d in (1.5, 3.0, 4.8):
        w, f = view(make_world, spec, [FAR_CHAIR["at"][0] - d, FAR_CHAIR["at"][1] + 0.3], 0)
        body = body_of(w, "chair")
        _, _, seg = decode(f)
        rate[d] = np.mean([bool(on_body(detect(w, f, "chair", s), seg, body)) for s in range(100)])
    assert rate[1.5] >= 0.8
    assert rate[3.0] > rate[4.8] and rate[1.5] > rate[4.8]
    assert rate[4.8] <= rate[1.5] - 0.25
    # A cabinet hiding the chair's left part from 2.6 m: missed more often than in the open.
    cabinet = obj("cabinet", [CHAIR["at"][0] - 0.9, CHAIR["at"][1] + 0.25], [0.3, 0.45, 1.2], (0.3, 0.3, 0.3))
    open_w, open_f = view(make_world, scene(CHAIR), [CHAIR["at"][0] - 2.6, CHAIR["at"][1]], 0)
    hid_w, hid_f = view(make_world, scene(CHAIR, cabinet), [CHAIR["at"][0] - 2.6, CHAIR["at"][1]], 0)
    body = body_of(open_w, "chair")
    assert body_of(hid_w, "chair") == body
    _, _, open_seg = decode(open_f)
    _, _, hid_seg = decode(hid_f)
    assert 0.2 < (hid_seg == body).sum() / (open_seg == body).sum() < 0.8  # really partly hidden
    seen_open = np.mean([bool(on_body(detect(open_w, open_f, "chair", s), open_seg, body)) for s in range(80)])
    seen_hidden = np.mean([bool(on_body(detect(hid_w, hid_f, "chair", s), hid_seg, body)) for s in range(80)])
    assert seen_hidden < seen_open - 0.1


def test_structure_false_positives_exist_vary_with_the_view_and_some_are_far(make_world):
    # Nothing in the room looks like a tv, so every "tv" box is a hallucination on structure.
    room = {"name": "den", "type": "living_room", "min": [0, 0], "max": [6, 4.5]}
    spec = {"rooms": [room], "objects": [obj("sofa", [3.0, 3.95], [2.0, 0.9, 0.85]), obj("table", [4.5, 1.5], [1.2, 0.8, 0.75])]}
    poses = [([0.8, 2.2], 0), ([0.8, 2.2], 30), ([1.5, 1.0], 60), ([3.0, 2.0], 180), ([5.3, 3.5], 200), ([5.2, 0.7], 150)]
    views = [view(make_world, spec, at, yaw) for at, yaw in poses]
    seeds = range(60)
    fps, far, on_objects, varied = 0, 0, 0, 0
    for seed in seeds:
        per_view = []
        for w, f in views:
            _, depth, seg = decode(f)
            dets = detect(w, f, "tv", seed)
            per_view.append(len(dets))
            for d in dets:
                u, v = d["anchor"]
                fps += 1
                far += depth[v, u] >= 3.0
                on_objects += int(seg[v, u]) in w.labels()
        varied += len(set(per_view)) > 1  # some views of this episode hallucinate, some not
    assert 0.05 < fps / (len(seeds) * len(views)) < 1.0
    assert on_objects == 0 and far >= 3
    assert varied >= 10
    # The same patch seen from (almost) the same place: the hallucination stays.
    w1, f1 = views[0]
    w2, f2 = view(make_world, spec, [0.82, 2.21], 0)
    same = [detect(w1, f1, "tv", s) == [] for s in seeds]
    near = [detect(w2, f2, "tv", s) == [] for s in seeds]
    assert np.mean([a == b for a, b in zip(same, near)]) >= 0.85


def test_verifier_is_far_better_than_the_detector_close_up_and_never_perfect(make_world):
    close = {
        "armchair": view(make_world, scene(ARMCHAIR), [ARMCHAIR["at"][0] - 1.3, ARMCHAIR["at"][1]], 0),
        "chair": view(make_world, scene(CHAIR), [CHAIR["at"][0] - 1.2, CHAIR["at"][1]], 0),
    }
    far = {
        "armchair": view(make_world, scene(ARMCHAIR), [ARMCHAIR["at"][0] - 4.3, ARMCHAIR["at"][1]], 0),
        "chair": view(make_world, scene(CHAIR), [CHAIR["at"][0] - 4.3, CHAIR["at"][1]], 0),
    }

    def accuracy(frames, seeds):
        verifier_ok, detector_ok, n = 0, 0, 0
        for category, (w, f) in frames.items():
            _, _, seg = decode(f)
            body = body_of(w, category)
            vs, us = np.nonzero(seg == body)
            box = [int(us.min()), int(vs.min()), int(us.max()) + 1, int(vs.max()) + 1]
            truth = category == "chair"
            for s in seeds:
                det = Detector(w.labels(), NOISY, s, world=w)
                verdict = det.verify(f["seg"], f["rgb"], f["depth"], W, H, box, "chair")
                assert 0.0 < verdict["confidence"] < 1.0 and verdict["reason"]
                verifier_ok += verdict["is_target"] == truth
                reported = bool(on_body(det.detect(f["seg"], f["rgb"], f["depth"], W, H, "chair"), seg, body))
                detector_ok += reported == truth
                n += 1
        return verifier_ok / n, detector_ok / n

    v_close, d_close = accuracy(close, range(150))
    assert 0.93 <= v_close < 1.0  # never perfect
    assert v_close >= d_close + 0.2
    v_far, _ = accuracy(far, range(150))
    assert v_far < v_close


def test_verifier_names_what_it_sees_and_rejects_structure(make_world):
    w, f = view(make_world, scene(ARMCHAIR), [ARMCHAIR["at"][0] - 1.3, ARMCHAIR["at"][1]], 0)
    _, _, seg = decode(f)
    vs, us = np.nonzero(seg == body_of(w, "armchair"))
    box = [int(us.min()), int(vs.min()), int(us.max()) + 1, int(vs.max()) + 1]
    right = [Detector(w.labels(), NOISY, s, world=w).verify(f["seg"], f["rgb"], f["depth"], W, H, box, "chair") for s in range(20)]
    assert any(v["reason"] == "the box shows an armchair, not a chair" and not v["is_target"] for v in right)
    wall = [0, 90, 50, 130]  # left of the armchair: wall only
    assert not np.isin(seg[90:130, 0:50], list(w.labels())).any()
    answers = [Detector(w.labels(), NOISY, s, world=w).verify(f["seg"], f["rgb"], f["depth"], W, H, wall, "chair") for s in range(40)]
    assert sum(not a["is_target"] for a in answers) >= 36
    clean = Detector(w.labels(), {"profile": "clean"}, 0, world=w)
    assert clean.verify(f["seg"], f["rgb"], f["depth"], W, H, box, "armchair") == {"is_target": True, "confidence": 1.0, "reason": "the box shows an armchair"}
    with pytest.raises(ValueError, match="is empty inside"):
        clean.verify(f["seg"], f["rgb"], f["depth"], W, H, [400, 10, 500, 20], "chair")
    with pytest.raises(ValueError, match="box must be"):
        clean.verify(f["seg"], f["rgb"], f["depth"], W, H, [1, 2, 3], "chair")


def test_depth_noise_grows_with_range_and_some_pixels_have_no_return(make_world):
    empty = {"rooms": [ROOM]}
    stats = {}
    for d in (1.0, 3.0):
        w, f = view(make_world, empty, [9.0 - 0.05 - d, 3.0], 0)  # facing the x = 9 wall
        det = Detector(w.labels(), {"profile": "noisy", "depth_invalid_rate": 0.0, "depth_edge_invalid_rate": 0.0}, 1, world=w)
        clean = Detector(w.labels(), {"profile": "clean"}, 1, world=w)
        exact = clean.depth_stats(f["depth"], W, H, 160, 120)
        assert exact["median"] == pytest.approx(d, abs=0.02) and exact["std"] < 1e-3
        stds = [det.depth_stats(f["depth"], W, H, u, 120)["std"] for u in range(20, 300, 10)]
        stats[d] = np.mean(stds)
        assert np.mean(stds) == pytest.approx(0.02 * d, rel=0.35)  # depth_noise_m at 1 m, x range
    assert stats[3.0] > 2 * stats[1.0]
    # Holes: a share of readings has no return (read at the clip, not counted valid).
    w, f = view(make_world, empty, [6.0, 3.0], 0)
    holes = Detector(w.labels(), {"profile": "noisy", "depth_invalid_rate": 0.2}, 2, world=w)
    valid = [holes.depth_stats(f["depth"], W, H, u, v)["valid"] for u in range(10, 310, 12) for v in range(60, 180, 12)]
    assert 1.0 - np.mean(valid) / 25 == pytest.approx(0.2, abs=0.04)
    # At a depth edge (the chair's side against the background) returns drop out more often
    # than the sensor's own clipping explains; inside the chair hardly ever.
    w, f = view(make_world, scene(CHAIR), [CHAIR["at"][0] - 1.5, CHAIR["at"][1]], 0)
    _, depth, seg = decode(f)
    det = Detector(w.labels(), NOISY, 4, world=w)
    clean = Detector(w.labels(), {"profile": "clean"}, 4, world=w)
    vs, us = np.nonzero(seg == body_of(w, "chair"))
    rows = range(int(vs.min()) + 5, int(vs.max()) - 5, 3)

    def lost(u):
        return np.mean([clean.depth_stats(f["depth"], W, H, u, v, k=3)["valid"] - det.depth_stats(f["depth"], W, H, u, v, k=3)["valid"] for v in rows])

    assert lost(int(us.min())) > 0.5 > lost(int(us.mean()))


def test_views_are_placed_by_the_pose_the_world_remembers(make_world):
    from frame_id import frame_key

    w = make_world(scene(ARMCHAIR), [1.5, 2.0], yaw=30, **SIM)
    before = w.render()
    Detector(w.labels(), NOISY, 0, world=w)  # a noisy sensor asks the world to remember
    assert w.camera_pose_of(frame_key(before["depth"])) is None
    w.step("TURN_LEFT")
    w.step("TURN_RIGHT")
    f = w.render()
    x, y, z, yaw = w.camera_pose_of(frame_key(f["depth"]))
    assert (x, y, z) == pytest.approx((1.5, 2.0, 0.88), abs=1e-3) and yaw == pytest.approx(math.radians(30))
    # The engine hands the depth back as float32 values re-encoded little-endian: same key.
    again = np.frombuffer(f["depth"], dtype="<f4").astype(np.float32)
    assert frame_key(again) == frame_key(f["depth"])
    det = Detector(w.labels(), NOISY, 0, world=w)
    assert det._view(again, W, H).known
    assert not Detector(w.labels(), NOISY, 0)._view(again, W, H).known  # no world: origin, +x
    assert w.camera_pose_of(12345) is None
