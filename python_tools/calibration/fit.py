"""The `calibrated` profile: `noisy` with its miss (close and far), look-alike and
false-positive rates and its score range fitted so the sensor model's statistics match
NanoDet's on the fit frames.

The model's decisions are thresholds on draws that do not depend on the fitted parameters
(a miss is `u < p_miss(d, o)`, a confusion `u < lookalike_rate`, a structure false positive
`u < false_positive_rate`), so the draws are taken once per frame, object and query with the
model's own functions, and each parameter is a 1-D bisection over them. The table then runs
the real model with the fitted profile.
"""

from __future__ import annotations

import json
import math
import types

import numpy as np

import perception
from vocabulary import canonical, is_lookalike

from .matching import classify
from .measure import MODEL_SEEDS, distance_bin, episode_seed, pose_logs

FITTED = ("miss_rate", "miss_far_rate", "lookalike_rate", "false_positive_rate", "score_min", "score_span")
# Significant digits of a fitted value.
DIGITS = 3


class Draws:
    """The model's parameter-free draws on a set of frames, for `seeds` episodes per house."""

    def __init__(self, frames, truths, objects, queries, base="noisy", seeds=MODEL_SEEDS):
        self.base = dict(perception.PROFILES[base])
        # (bin, reportable, dist, occluded, u_miss, area share, wave, structure boxes)
        self.targets = []
        # (reportable, dist, occluded, u_miss, u_confusable, affinity, structure boxes)
        self.pairs = []
        self.fp_candidates = 0
        self.n_frames = len(frames) * seeds
        self.queries = list(queries)
        logs = pose_logs(frames)
        b = self.base
        by_frame = {}
        for o in objects:
            by_frame.setdefault(o[0], []).append(o)
        dets = {}
        for fi, (f, truth) in enumerate(zip(frames, truths)):
            det = dets.get(f.house)
            if det is None:
                det = dets[f.house] = perception.Detector(f.labels, dict(b, profile=base, false_positive_rate=1.0), seed=episode_seed(f.house, 0), world=logs[f.house])
            seg, depth_buf = f.seg(), f.depth_bytes()
            depth = f.depth()
            view = det._view(depth_buf, f.width, f.height)
            for _, body, cat, tdist, _ in by_frame.get(fi, []):
                mask = seg == body
                comps = perception._components(mask, det.min_area_px)
                geo = det._object_geometry(mask, depth, view, perception._bounds([c[0] for c in comps])) if comps else None
                rep = geo is not None
                dist, phi, occ = geo if rep else (tdist, 0.0, 1.0)
                # Boxes of this object the matching counts as structure (a thin part alone).
                struct = sum(1 for c in comps if classify(truth, c[0], cat)[0] == "structure")
                area = max((c[1] for c in comps), default=0)
                for q in queries:
                    if cat != q and not is_lookalike(q, cat):
                        continue
                    qq = canonical(q)
                    for k in range(seeds):
                        seed = episode_seed(f.house, k)
                        u = perception._smooth_uniform(seed, ("miss", body, qq), phi, dist) if rep else 0.0
                        if cat == q:
                            wave = perception._wave(seed, ("score", body, qq), phi) if rep else 0.0
                            self.targets.append((distance_bin(tdist), rep, dist, occ, u, area / seg.size, wave, struct))
                        else:
                            uc = perception._uniform(seed, "confusable", body, qq)
                            aff = b["lookalike_affinity_min"] + (b["lookalike_affinity_max"] - b["lookalike_affinity_min"]) * perception._uniform(seed, "affinity", body, qq)
                            if rep:
                                aff += b["lookalike_view_spread"] * perception._wave(seed, ("affinity", body, qq), phi)
                            self.pairs.append((rep, dist, occ, u, uc, aff, struct))
            # Structure candidates: where they fall does not depend on the query or the
            # episode (only the draw does), so one query's candidates at rate 1 count for
            # every query and seed.
            cands = det._structure_false_positives(seg, depth, queries[0], view)
            n = sum(1 for c in cands if classify(truth, c["box"], queries[0])[0] == "structure")
            self.fp_candidates += n * len(queries) * seeds

    @staticmethod
    def _p_miss(p, dist, occ):
        return perception.Detector._miss_probability(types.SimpleNamespace(params=p), dist, occ)

    def _found(self, p, rep, dist, occ, u):
        if not rep:
            return False
        pm = self._p_miss(p, dist, occ)
        return not (pm > 0 and u < pm)

    def recall(self, p, bins):
        xs = [self._found(p, r, d, o, u) for b, r, d, o, u, _, _, _ in self.targets if b in bins]
        return sum(xs) / len(xs) if xs else None

    def _confused(self, p, r, d, o, u, uc, a):
        return uc < p["lookalike_rate"] and self._found(p, r, d, o, u) and a >= p["lookalike_threshold"]

    def lookalike_rate(self, p):
        xs = [self._confused(p, *x[:6]) for x in self.pairs]
        return sum(xs) / len(xs) if xs else None

    def object_structure_boxes(self, p):
        """Structure false positives that are no hallucination: reported boxes of a thin part
        of an object, which the matching cannot put on the object."""
        n = sum(t[7] for t in self.targets if self._found(p, *t[1:5]))
        return n + sum(x[6] for x in self.pairs if self._confused(p, *x[:6]))

    def fp_per_frame(self, p):
        if not self.n_frames:
            return None
        return (self.object_structure_boxes(p) + p["false_positive_rate"] * self.fp_candidates) / self.n_frames

    def hit_scores(self, p):
        out = []
        for b, r, d, o, u, share, wave, _ in self.targets:
            if self._found(p, r, d, o, u):
                s = p["score_min"] + p["score_span"] * min(1.0, math.sqrt(share / p["score_full_area"]))
                s *= 1.0 + p["score_jitter"] * max(-2.0, min(2.0, wave))
                out.append(min(0.99, max(0.05, s)))
        return out


def bisect(f, target, lo=0.0, hi=1.0, increasing=True, iters=40):
    """x in [lo, hi] with f(x) closest to target, f monotone."""
    if target is None:
        return None
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        v = f(mid)
        if v is None:
            return None
        if (v < target) == increasing:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def fit(draws, measured, base="noisy"):
    """The calibrated parameters: `base` with FITTED replaced. `measured` is stats()['all']
    of NanoDet on the draws' frames. Returns (params, notes)."""
    p = dict(perception.PROFILES[base])
    notes = []
    for _ in range(4):  # the close rate also drives far misses and back: a few rounds
        x = bisect(lambda v: draws.recall(dict(p, miss_rate=v), (0, 1)), measured["recall_close"], increasing=False)
        if x is not None:
            p["miss_rate"] = x
        x = bisect(lambda v: draws.recall(dict(p, miss_far_rate=v), (2,)), measured["recall_far"], increasing=False)
        if x is not None:
            p["miss_far_rate"] = x
    x = bisect(lambda v: draws.lookalike_rate(dict(p, lookalike_rate=v)), measured["lookalike_rate"])
    if x is not None:
        p["lookalike_rate"] = x
    if draws.fp_candidates and measured["fp_per_frame"] is not None:
        # Linear in the rate: each candidate patch hosts a box when its draw is under it.
        extra = measured["fp_per_frame"] * draws.n_frames - draws.object_structure_boxes(p)
        p["false_positive_rate"] = min(1.0, max(0.0, extra / draws.fp_candidates))
        if extra <= 0:
            notes.append("object boxes alone give the measured structure false positives: false_positive_rate 0")
    q_lo, _, q_hi = measured["score_quantiles"]
    if q_lo is not None:
        for _ in range(8):
            p["score_min"] = bisect(lambda v: float(np.quantile(draws.hit_scores(dict(p, score_min=v)), 0.1)), q_lo, 0.0, 1.0 - p["score_span"])
            p["score_span"] = bisect(lambda v: float(np.quantile(draws.hit_scores(dict(p, score_span=v)), 0.9)), q_hi, 0.0, 1.0 - p["score_min"])
    for k in FITTED:
        p[k] = float(f"{p[k]:.{DIGITS}g}")
    if p["score_min"] + p["score_span"] > 1.0:  # rounding must keep the profile valid
        p["score_span"] = float(f"{1.0 - p['score_min']:.{DIGITS}g}")
    for k in ("lookalike_rate", "miss_rate", "miss_far_rate"):
        if p[k] in (0.0, 1.0):
            notes.append(f"{k} hit the bound {p[k]}")
    return p, notes


def profiles_text(params, name="calibrated", path=perception.PROFILES_FILE):
    """perception_profiles.json with profile `name` set to `params` (keys in the order of
    `noisy`), every other profile and the layout as they were."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    doc = json.loads(text)
    if json.dumps(doc, indent=2, ensure_ascii=False) + "\n" != text:
        raise ValueError(f"{path}: not in the json.dumps(indent=2) layout; refusing to rewrite it")
    order = list(doc["profiles"]["noisy"])
    missing = [k for k in order if k not in params]
    if missing:
        raise ValueError(f"calibrated profile lacks {missing}")
    doc["profiles"][name] = {k: params[k] for k in order}
    out = json.dumps(doc, indent=2, ensure_ascii=False) + "\n"
    before = json.loads(text)["profiles"]
    after = json.loads(out)["profiles"]
    for other in before:
        if other != name and json.dumps(before[other], indent=2) != json.dumps(after[other], indent=2):
            raise AssertionError(f"profile {other} would change")
    return out


def write_profile(params, name="calibrated", path=perception.PROFILES_FILE):
    text = profiles_text(params, name, path)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path
