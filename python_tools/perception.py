"""Perception tools over rendered frames: an open-vocabulary detector driven by the
segmentation channel, and depth statistics at a pixel.

The detector is a sensor model: it sees only the frame and `labels` (body id -> category,
what a trained detector "knows"), never poses or the goal. The "noisy" profile degrades it
the ways real open-vocabulary detectors fail (misses, false positives, look-alikes); fault
injection reproduces one specific failure on demand.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from vocabulary import canonical, is_lookalike, matches

# Components smaller than this are not reported: a real detector does not fire on a few pixels.
MIN_AREA_PX = 150

PROFILES = {
    "clean": {"miss_rate": 0.0, "false_positive_rate": 0.0, "lookalike_rate": 0.0, "depth_noise_m": 0.0},
    "noisy": {"miss_rate": 0.15, "false_positive_rate": 0.1, "lookalike_rate": 0.1, "depth_noise_m": 0.05},
}
INJECTIONS = (None, "false_positive", "miss")

# An injected false positive is placed on a surface at least this far away when one is
# visible (the paper's OVON 1297 case: a confident box on a distant wall).
FAR_REGION_M = 4.0
# Without such a surface, the farthest surfaces within this band of the farthest reading.
FAR_BAND_M = 0.3
# Half size of an injected box, in pixels: at least the 5 x 5 stop-check patch.
PATCH_HALF_PX = (2, 60)

DEPTH_RANGE_M = (0.1, 5.0)


def _frame(buf, dtype, shape, name):
    if isinstance(buf, np.ndarray):
        arr = buf
    else:
        try:
            arr = np.frombuffer(buf, dtype=dtype)
        except TypeError:
            raise ValueError(f"{name}: expected bytes, got {type(buf).__name__}") from None
    need = int(np.prod(shape))
    if arr.size != need:
        raise ValueError(f"{name}: expected {need} values for shape {shape}, got {arr.size}")
    return arr.astype(dtype, copy=False).reshape(shape)


def _size(width, height):
    if isinstance(width, bool) or isinstance(height, bool):
        raise ValueError("width/height: expected integers")
    w, h = int(width), int(height)
    if w <= 0 or h <= 0 or w != width or h != height:
        raise ValueError(f"width/height: expected positive integers, got {width!r} x {height!r}")
    return w, h


def _score_for_area(area_px, frame_px):
    # Bigger visible extent -> more confident, as with real detectors; saturates at ~3% of
    # the frame so a close object is not more than "certain".
    return round(0.5 + 0.45 * min(1.0, math.sqrt(area_px / (0.03 * frame_px))), 4)


def _components(mask, min_area):
    """[(box [x1,y1,x2,y2) exclusive end, area, anchor [u, v])] of the 8-connected
    components of mask. The anchor is the component's most interior pixel, so a depth patch
    there reads the object and not what shows through it (a box centre can fall between a
    teddy's arms or a chair's legs), as a segmentation mask would give."""
    n, lab, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    out = []
    for i in range(1, n):
        x, y, w, h, area = (int(v) for v in stats[i])
        if area >= min_area:
            comp = (lab[y : y + h, x : x + w] == i).astype(np.uint8)
            dist = cv2.distanceTransform(np.pad(comp, 1), cv2.DIST_L2, 5)[1:-1, 1:-1]
            v, u = np.unravel_index(int(np.argmax(dist)), dist.shape)
            out.append(([x, y, x + w, y + h], area, [x + int(u), y + int(v)]))
    return out


def _patch_box(u, v, half, width, height):
    return [max(0, u - half), max(0, v - half), min(width, u + half + 1), min(height, v + half + 1)]


class Detector:
    def __init__(self, labels, profile=None, seed=0, min_area_px=MIN_AREA_PX):
        try:
            self.labels = {int(k): str(v) for k, v in dict(labels or {}).items()}
        except (TypeError, ValueError) as err:
            raise ValueError(f"labels: expected {{body_id: category}}, got {labels!r} ({err})") from None
        profile = dict(profile or {})
        kind = profile.get("profile", "clean")
        if kind not in PROFILES:
            raise ValueError(f"perception.profile: unknown profile {kind!r} (expected clean | noisy)")
        self.kind = kind
        rates = dict(PROFILES[kind])
        if kind != "clean":  # clean means exact, whatever rates a config carries along
            for key in rates:
                if key in profile and profile[key] is not None:
                    rates[key] = float(profile[key])
        for key in ("miss_rate", "false_positive_rate", "lookalike_rate"):
            if not 0.0 <= rates[key] <= 1.0:
                raise ValueError(f"perception.{key}: must be in 0..1, got {rates[key]}")
        if rates["depth_noise_m"] < 0.0:
            raise ValueError(f"perception.depth_noise_m: must be >= 0, got {rates['depth_noise_m']}")
        self.rates = rates
        self.min_area_px = int(min_area_px)
        self.rng = np.random.default_rng(int(seed))

    def detect(self, seg, rgb, depth, width, height, query, inject=None):
        w, h = _size(width, height)
        seg = _frame(seg, "<i4", (h, w), "seg")
        _frame(rgb, np.uint8, (h, w, 3), "rgb")
        depth = _frame(depth, "<f4", (h, w), "depth")
        if not isinstance(query, str) or not canonical(query):
            raise ValueError(f"detect: query must name an object category, got {query!r}")
        if inject not in INJECTIONS:
            raise ValueError(f"detect: unknown inject {inject!r} (expected false_positive | miss)")
        if inject == "miss":
            return []
        visible = {int(i) for i in np.unique(seg) if int(i) in self.labels}
        targets = sorted(i for i in visible if matches(query, self.labels[i]))
        if inject == "false_positive":
            return [self._far_false_positive(seg, depth, targets, query)]

        dets = [d for i in targets for d in self._boxes(seg, i, query)]
        if self.kind == "noisy":
            dets = self._degrade(dets, seg, visible, targets, query)
        dets.sort(key=lambda d: -d["score"])
        return dets

    def _boxes(self, seg, body, query, score=None):
        frame_px = seg.size
        out = []
        for box, area, anchor in _components(seg == body, self.min_area_px):
            s = _score_for_area(area, frame_px) if score is None else score
            out.append({"category": query, "score": s, "box": box, "area_px": area, "anchor": anchor})
        return out

    def _jitter(self, score, lo=0.05, hi=0.99):
        return round(float(np.clip(score + self.rng.normal(0.0, 0.05), lo, hi)), 4)

    def _degrade(self, dets, seg, visible, targets, query):
        r = self.rates
        kept = []
        for d in dets:
            if self.rng.random() >= r["miss_rate"]:
                kept.append(dict(d, score=self._jitter(d["score"])))
        if self.rng.random() < r["lookalike_rate"]:
            similar = sorted(i for i in visible if i not in targets and is_lookalike(query, self.labels[i]))
            if similar:
                body = similar[int(self.rng.integers(len(similar)))]
                kept.extend(self._boxes(seg, body, query, score=self._jitter(0.6)))
        if self.rng.random() < r["false_positive_rate"]:
            others = sorted(i for i in visible if i not in targets)
            options = others + ["wall"]
            pick = options[int(self.rng.integers(len(options)))]
            if pick == "wall":
                fp = self._wall_patch(seg, query)
                kept.extend([fp] if fp else [])
            else:
                boxes = self._boxes(seg, pick, query, score=self._jitter(0.45))
                kept.extend(boxes[:1])
        return kept

    def _wall_patch(self, seg, query):
        """A box on unlabelled structure above the horizon (walls; the floor is always below)."""
        h, w = seg.shape
        labelled = np.isin(seg, list(self.labels)) if self.labels else np.zeros_like(seg, dtype=bool)
        structure = (seg >= 0) & ~labelled
        structure[h // 2 :, :] = False
        vs, us = np.nonzero(structure)
        if len(vs) < self.min_area_px:
            return None
        k = int(self.rng.integers(len(vs)))
        box = _patch_box(int(us[k]), int(vs[k]), 30, w, h)
        area = int(structure[box[1] : box[3], box[0] : box[2]].sum())
        if area < self.min_area_px:
            return None
        anchor = [(box[0] + box[2]) // 2, (box[1] + box[3]) // 2]
        return {"category": query, "score": self._jitter(0.4), "box": box, "area_px": area, "anchor": anchor}

    def _far_false_positive(self, seg, depth, targets, query):
        """One confident box on the farthest surface in view, never on the target.

        Candidates are surfaces with a valid return (not sky, not clipped at max range), so
        the depth check at the box centre reads a real, far distance.
        """
        h, w = seg.shape
        lo, hi = (np.float32(x) for x in DEPTH_RANGE_M)
        not_target = ~np.isin(seg, targets) if targets else np.ones_like(seg, dtype=bool)
        surface = not_target & (seg >= 0) & (depth > lo) & (depth < hi)
        region = surface & (depth > FAR_REGION_M)
        if region.sum() < self.min_area_px and surface.any():
            region = surface & (depth >= depth[surface].max() - FAR_BAND_M)
            if region.sum() < self.min_area_px:
                region = surface & (depth >= np.percentile(depth[surface], 90))
        if region.sum() == 0:
            region = not_target & (depth >= depth[not_target].max()) if not_target.any() else np.ones_like(seg, bool)
        n, lab, stats, _ = cv2.connectedComponentsWithStats(region.astype(np.uint8), connectivity=8)
        biggest = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
        comp = (lab == biggest).astype(np.uint8)
        # The most interior pixel: its neighbourhood (the 5x5 stop-check patch) is all far.
        dist = cv2.distanceTransform(np.pad(comp, 1), cv2.DIST_L2, 5)[1:-1, 1:-1]
        v, u = np.unravel_index(int(np.argmax(dist)), dist.shape)
        # dist is the distance to the nearest outside pixel, so a half size one less keeps
        # the box inside the region.
        half = int(np.clip(int(dist[v, u]) - 1, *PATCH_HALF_PX))
        box = _patch_box(int(u), int(v), half, w, h)
        area = int(comp[box[1] : box[3], box[0] : box[2]].sum())
        return {"category": query, "score": 0.9, "box": box, "area_px": area, "anchor": [int(u), int(v)]}


def depth_stats(depth, width, height, u, v, k=5, noise_m=0.0, seed=0, depth_min=DEPTH_RANGE_M[0], depth_max=DEPTH_RANGE_M[1]):
    """Median and (population) std of the k x k depth patch centred at pixel (u, v).

    (u, v) may be fractional (a box centre) and is clamped into the image; the patch is
    cropped at the borders. `valid` counts raw readings strictly inside (depth_min,
    depth_max): a reading at the clip means "no return". Noise, when asked, is added to valid
    readings only and clipped back into the range.
    """
    w, h = _size(width, height)
    d = _frame(depth, "<f4", (h, w), "depth")
    if isinstance(k, bool) or int(k) != k or k < 1 or k % 2 == 0:
        raise ValueError(f"depth_stats: k must be a positive odd integer, got {k!r}")
    if not (math.isfinite(float(u)) and math.isfinite(float(v))):
        raise ValueError(f"depth_stats: pixel must be finite, got ({u!r}, {v!r})")
    if noise_m < 0:
        raise ValueError(f"depth_stats: noise_m must be >= 0, got {noise_m}")
    cu = min(max(int(math.floor(float(u))), 0), w - 1)
    cv = min(max(int(math.floor(float(v))), 0), h - 1)
    r = int(k) // 2
    raw = d[max(0, cv - r) : cv + r + 1, max(0, cu - r) : cu + r + 1]
    # Compare in float32: a reading clipped to float32(0.1) is "at the limit", not inside it.
    valid = (raw > np.float32(depth_min)) & (raw < np.float32(depth_max))
    patch = raw.astype(np.float64)
    if noise_m > 0 and valid.any():
        rng = np.random.default_rng(int(seed))
        patch[valid] = np.clip(patch[valid] + rng.normal(0.0, noise_m, int(valid.sum())), depth_min, depth_max)
    return {"median": float(np.median(patch)), "std": float(np.std(patch)), "valid": int(valid.sum())}
