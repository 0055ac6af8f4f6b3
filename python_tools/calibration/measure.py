"""NanoDet and the sensor model on the same frames, counted the same way (matching.py).

A record per detection: (frame index, query, outcome, body, object category, score); the
visible objects per frame: (frame index, body, category, distance m, area px). stats() turns
them into the table: per class recall by distance bin, precision, look-alike rate, hit score
quantiles; structure false positives per frame; the confusion table.
"""

from __future__ import annotations

import collections
import math

import numpy as np

import perception
from frame_id import frame_key
from vocabulary import COCO, LOOKALIKES, canonical, coco_classes, is_lookalike

from .frames import DISTANCE_BINS_M
from .matching import FrameTruth, classify

QUANTILES = (0.1, 0.5, 0.9)
# The sensor model decides a look-alike's confusion once per episode and object, so on a few
# hundred frames one seed is a small sample: its statistics are pooled over this many
# episode seeds per house (the measured detector is deterministic and counted once).
MODEL_SEEDS = 3


def episode_seed(house, k):
    return house + 1000 * k


def query_set(label_sets):
    """The queries asked on every frame: COCO-answerable categories present in the worlds, and
    COCO-answerable categories some present category is a look-alike of (sorted)."""
    present = {canonical(c) for labels in label_sets for c in labels.values()}
    coco_cats = {canonical(v) for v in COCO.values()}
    q = {c for c in present if c in coco_cats}
    q |= {k for k, vs in LOOKALIKES.items() if k in coco_cats and present & set(vs)}
    return sorted(q)


def distance_bin(dist_m):
    for i, (lo, hi) in enumerate(DISTANCE_BINS_M):
        if dist_m < hi:
            return i
    return len(DISTANCE_BINS_M) - 1


def truth_of(frame):
    return FrameTruth(frame.seg(), frame.depth(), frame.labels)


def visible(fi, truth, queries, min_area=perception.MIN_AREA_PX):
    """Objects a query of the set could find or confuse, big enough to be reported."""
    out = []
    for body, (cat, _, area, dist) in sorted(truth.objects.items()):
        if area < min_area:
            continue
        if cat in queries or any(is_lookalike(q, cat) for q in queries):
            out.append((fi, body, cat, dist, area))
    return out


def nanodet_records(fi, frame, truth, queries):
    """NanoDet's detections of the frame as the perception layer reports them (score at
    least NANODET_DETECT_SCORE, box at least MIN_AREA_PX), for the classes answering a query."""
    out = []
    for d in frame.raw or []:
        if d["score"] < perception.NANODET_DETECT_SCORE or d["label"] not in COCO:
            continue
        q = canonical(COCO[d["label"]])
        if q not in queries:
            continue
        x1, y1, x2, y2 = d["box"]
        if (x2 - x1) * (y2 - y1) < perception.MIN_AREA_PX:
            continue
        outcome, body, cat = classify(truth, d["box"], q)
        out.append((fi, q, outcome, body, cat, float(d["score"])))
    return out


class PoseLog:
    """What the sensor model asks a world for: the pose each frame was taken from."""

    sim = {}

    def __init__(self):
        self._poses = {}

    def add(self, frame):
        self._poses[frame_key(frame.depth_bytes())] = list(frame.pose)

    def remember_camera_poses(self):
        pass

    def camera_pose_of(self, key):
        pose = self._poses.get(key)
        return list(pose) if pose is not None else None


def pose_logs(frames):
    logs = collections.defaultdict(PoseLog)
    for f in frames:
        logs[f.house].add(f)
    return logs


def model_records(frames, truths, queries, profile, logs=None, seeds=1):
    """The sensor model under `profile` (a perception: dict) on every frame and query: one
    Detector per house and episode seed (episode_seed(house, k), k < seeds). Episode k's
    records carry frame index fi + k * len(frames) (see replicate)."""
    logs = logs or pose_logs(frames)
    out = []
    n = len(frames)
    for k in range(seeds):
        dets = {}
        for fi, (f, truth) in enumerate(zip(frames, truths)):
            det = dets.get(f.house)
            if det is None:
                det = dets[f.house] = perception.Detector(f.labels, profile, seed=episode_seed(f.house, k), world=logs[f.house])
            seg, depth = f.seg(), f.depth_bytes()
            rgb = bytes(f.width * f.height * 3)
            for q in queries:
                for d in det.detect(seg, rgb, depth, f.width, f.height, q):
                    outcome, body, cat = classify(truth, d["box"], q)
                    out.append((fi + k * n, q, outcome, body, cat, float(d["score"])))
    return out


def replicate(objects, n_frames, seeds):
    """The visible objects of `seeds` episodes over the same frames (frame indices as
    model_records numbers them)."""
    return [(o[0] + k * n_frames,) + tuple(o[1:]) for k in range(seeds) for o in objects]


def _quantiles(xs):
    if not xs:
        return [None] * len(QUANTILES)
    return [round(float(v), 3) for v in np.quantile(np.asarray(xs, float), QUANTILES)]


def _rate(n, d):
    return round(n / d, 4) if d else None


def stats(n_frames, objects, records, queries):
    """The statistics of one detector on a set of frames."""
    hit_on = {(fi, q, body) for fi, q, o, body, _, _ in records if o == "hit"}
    conf_on = {(fi, q, body) for fi, q, o, body, _, _ in records if o == "confusion"}
    per = {}
    for q in queries:
        bins = [[0, 0] for _ in DISTANCE_BINS_M]
        look = [0, 0]
        for fi, body, cat, dist, _ in objects:
            if cat == q:
                b = bins[distance_bin(dist)]
                b[1] += 1
                b[0] += (fi, q, body) in hit_on
            elif is_lookalike(q, cat):
                look[1] += 1
                look[0] += (fi, q, body) in conf_on
        mine = [r for r in records if r[1] == q]
        hits = [r[5] for r in mine if r[2] == "hit"]
        per[q] = {
            "recall_by_bin": [_rate(h, n) for h, n in bins],
            "objects_by_bin": [n for _, n in bins],
            "recall": _rate(sum(h for h, _ in bins), sum(n for _, n in bins)),
            "detections": len(mine),
            "precision": _rate(len(hits), len(mine)),
            "lookalike_rate": _rate(*look),
            "lookalike_pairs": look[1],
            "structure_fp": sum(1 for r in mine if r[2] == "structure"),
            "score_quantiles": _quantiles(hits),
        }
    # Pooled over classes.
    bins = [[0, 0] for _ in DISTANCE_BINS_M]
    look = [0, 0]
    for fi, body, cat, dist, _ in objects:
        for q in queries:
            if cat == q:
                b = bins[distance_bin(dist)]
                b[1] += 1
                b[0] += (fi, q, body) in hit_on
            elif is_lookalike(q, cat):
                look[1] += 1
                look[0] += (fi, q, body) in conf_on
    hits = [r[5] for r in records if r[2] == "hit"]
    close = [sum(bins[i][k] for i in (0, 1)) for k in (0, 1)]
    confusions = collections.Counter((r[1], r[4]) for r in records if r[2] == "confusion")
    structure = [r[5] for r in records if r[2] == "structure"]
    pooled = {
        "recall_by_bin": [_rate(h, n) for h, n in bins],
        "objects_by_bin": [n for _, n in bins],
        "recall_close": _rate(*close),
        "recall_far": _rate(*bins[2]),
        "precision": _rate(len(hits), len(records)),
        "lookalike_rate": _rate(*look),
        "lookalike_pairs": look[1],
        "fp_per_frame": round(len(structure) / n_frames, 4) if n_frames else None,
        "fp_score_quantiles": _quantiles(structure),
        "score_quantiles": _quantiles(hits),
        "detections": len(records),
        "loose": sum(1 for r in records if r[2] == "loose"),
    }
    return {
        "frames": n_frames,
        "classes": per,
        "all": pooled,
        "confusions": [
            {"reported": q, "object": c, "count": n, "lookalike": is_lookalike(q, c)}
            for (q, c), n in sorted(confusions.items(), key=lambda kv: (-kv[1], kv[0]))
        ],
    }
