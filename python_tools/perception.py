"""Perception tools over rendered frames: an open-vocabulary detector driven by the
segmentation channel, a verifier that double-checks one box, and depth statistics at a pixel.

They are sensor models: they see the frame and `labels` (body id -> category, what a trained
detector "knows"), never the goal or the object list. Their errors follow the profile in
perception_profiles.json (clean | noisy | hard | calibrated; python_tools/README.md documents every
parameter) and fail the way real ones do:
- the detector (GroundingDINO-like) is wrong *persistently*: whether a given look-alike is
  confused with the query is decided once per episode and object, and how it looks from here
  is a smooth function of the viewing direction, so nearby views agree; confidence rises with
  apparent size; structure (walls, floor) yields view-dependent false positives, some far;
  targets are missed more the farther and more occluded they are;
- the verifier (what an MLLM double-check does) is far more precise close up, never perfect;
- depth has range-proportional noise and pixels without a return.
Everything is deterministic under the seed: a draw is a hash of (seed, what, where), not the
next number of a stream, so asking again about the same view gives the same answer.
Views are placed in the world by the camera pose the world remembers for each frame; a frame
the world did not render (hand-made test frames) is treated as taken at the origin, facing +x.

Fault injection reproduces one specific failure on demand, under every profile.

Which detector answers is a separate choice, `detector` (a constructor argument, or a
`detector` key of the `perception:` dict, which resolve_profile accepts and leaves out of
the numeric parameters): `sensor-model` (default, the model above) or `nanodet`, a real
COCO-80 detector (python_tools/detector, set up by `make detector`) run on the RGB frame for
queries a COCO class answers, with a real verifier (NanoDet again on a close-up of the box,
then the object's metric size from depth against the furniture catalog's, size_check.py);
queries outside COCO are still answered by the sensor model, and every box says which one
answered it.
"""

from __future__ import annotations

import collections
import hashlib
import json
import math
import os
import sys

import cv2
import numpy as np

from frame_id import frame_key
from vocabulary import canonical, coco_answers, coco_classes, is_lookalike, matches

# Components smaller than this are not reported: a real detector does not fire on a few pixels.
MIN_AREA_PX = 150

PROFILES_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "perception_profiles.json")
with open(PROFILES_FILE, encoding="utf-8") as _f:
    PROFILES = json.load(_f)["profiles"]

# Parameters that are probabilities or shares in 0..1; every other one is a positive number
# (depth_noise_m may be 0).
_UNIT_PARAMS = {
    "score_min", "score_span", "score_full_area", "score_jitter", "miss_rate", "miss_far_rate",
    "occlusion_miss", "lookalike_rate", "lookalike_affinity_min", "lookalike_affinity_max",
    "lookalike_view_spread", "lookalike_threshold", "false_positive_rate", "fp_score_min",
    "fp_score_max", "depth_invalid_rate", "depth_edge_invalid_rate", "verifier_error_close",
    "verifier_error_far", "verifier_full_size", "verifier_distinct_factor",
}
_ORDERED = (
    ("lookalike_affinity_min", "lookalike_affinity_max"),
    ("fp_score_min", "fp_score_max"),
    ("fp_size_min_m", "fp_size_max_m"),
    ("verifier_error_close", "verifier_error_far"),
)

INJECTIONS = (None, "false_positive", "miss")

# An injected false positive is placed on a surface at least this far away when one is
# visible (the paper's OVON 1297 case: a confident box on a distant wall).
FAR_REGION_M = 4.0
# Without such a surface, the farthest surfaces within this band of the farthest reading.
FAR_BAND_M = 0.3
# Half size of an injected box, in pixels: at least the 5 x 5 stop-check patch.
PATCH_HALF_PX = (2, 60)

DEPTH_RANGE_M = (0.1, 5.0)
# Camera model for frames without a world (the docs/design.md §4 numbers).
DEFAULT_HFOV_DEG = 79.0
DEFAULT_SENSOR_HEIGHT_M = 0.88

# Structure false positives: the image is scanned in a grid of cells (columns, rows); a cell
# mostly showing structure offers one candidate patch. Whether it hosts a hallucination is
# decided per world patch (FP_CELL_M cube) seen from a view bin (azimuth, range), so it stays
# while the agent looks at the same spot from about the same place, and changes elsewhere.
FP_GRID = (4, 3)
FP_STRUCTURE_SHARE = 0.6
FP_CELL_M = 0.75
FP_VIEW_BIN_DEG = 45.0
FP_RANGE_BIN_M = 1.0
FP_HALF_PX = (8, 80)
# A wall closer than this fills the view with blank surface: nothing to hallucinate on.
FP_MIN_RANGE_M = 1.0

# A pixel next to an object that is nearer than the object by this much hides part of it.
OCCLUDER_MARGIN_M = 0.15
# A depth step larger than this between neighbours is an edge, where returns drop out.
DEPTH_EDGE_M = 0.25
# The verifier judges the object covering at least this share of the box (else: structure).
VERIFIER_MIN_COVERAGE = 0.2

_MASK64 = (1 << 64) - 1

# ---- the NanoDet detector (detector: nanodet) ----------------------------------------------

DETECTORS = ("sensor-model", "nanodet")
DEFAULT_DETECTOR = "sensor-model"
# Boxes of a class answering the query are reported from this score. On renders of real
# furniture models (tests/test_nanodet.py) true chair, bed and sofa boxes score 0.25-0.4 and
# toilets and plants up to 0.7, so the usual 0.35 would drop half the true furniture; the
# query filter (only classes answering it) keeps the other classes' low-score noise out.
NANODET_DETECT_SCORE = 0.25
# The verifier: the box grown by this share of its size on every side, made square (the net
# sees a 416 x 416 input), is run through NanoDet again; what covers the crop's centre is
# what the close-up shows. Measured on the renders (tests/test_nanodet.py): a margin of
# 0.15 loses chairs (the close-up of a lone chair reads as a toilet), 0.8 loses beds; at 0.5
# true chair, bed, toilet and plant boxes score 0.32-0.64 for their class and boxes on bare
# walls and floor give nothing that answers any query. NANODET_VERIFY_SCORE sits just under
# the weakest true chair; over 12 renders x 8 queries it confirms 8 of the 12 true pairs
# (not the couch and bench models, which the net barely knows) and 2 of the 84 false ones
# (a chair close-up also reads as a toilet 0.39, a couch as a bed 0.31: look-alikes).
NANODET_VERIFY_MARGIN = 0.5
NANODET_VERIFY_SCORE = 0.3
# What else the close-up shows is named from this score.
NANODET_PROBE_SCORE = 0.15
# Raw detections are kept for this many recent frames (several queries on one frame run
# the net once).
NANODET_FRAME_CACHE = 8
# A detection's anchor and area come from the depth frame: the box's pixels with a return
# within this band beyond the box's near reading (its 20th percentile) are the object.
NANODET_FOREGROUND_BAND_M = 0.5
# A NanoDet box whose foreground lies on the floor plane is the floor: a parquet floor reads
# as a "dining table" or a "bed" (0.5-0.65 on the renders of furnished rooms). Objects stand
# up from it; the map's obstacle band starts at the same height (config.map).
NANODET_FLOOR_BAND_M = 0.1
NANODET_MIN_RAISED_SHARE = 0.5

_DETECTOR_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "detector")
_NANODET = {}


def _nanodet_module():
    if _DETECTOR_DIR not in sys.path:
        sys.path.insert(0, _DETECTOR_DIR)
    import nanodet

    return nanodet


def _nanodet(model_dir=None):
    """The process's NanoDet for model_dir (loaded once); a clear error naming `make
    detector` when it is not set up."""
    mod = _nanodet_module()
    key = os.path.abspath(model_dir or mod.model_dir_default())
    if key not in _NANODET:
        _NANODET[key] = mod.NanoDet(key)
    return _NANODET[key]


def resolve_detector(profile=None, detector=None):
    """Which detector answers: `detector` if given, else the profile dict's `detector`
    key, else sensor-model."""
    kind = detector if detector is not None else dict(profile or {}).get("detector")
    if kind is None:
        return DEFAULT_DETECTOR
    if kind not in DETECTORS:
        raise ValueError(f"perception.detector: unknown detector {kind!r} (expected {' | '.join(DETECTORS)})")
    return kind


def detector_provenance(kind=DEFAULT_DETECTOR, model_dir=None):
    """What answered detections, for run.json: the sensor model's data file, or NanoDet's
    package, hashes and licences (an error naming `make detector` when not set up)."""
    kind = resolve_detector(detector=kind)
    if kind == "sensor-model":
        with open(PROFILES_FILE, "rb") as f:
            digest = hashlib.sha256(f.read()).hexdigest()
        return {"detector": "sensor-model", "profiles_file": "python_tools/perception_profiles.json", "profiles_sha256": digest}
    return _nanodet(model_dir).provenance()


def resolve_profile(profile):
    """(kind, parameters) for a `perception:` dict: the profile's row of
    perception_profiles.json with the dict's values on top. `clean` stays exact whatever a
    config carries along; unknown keys and out-of-range values are errors."""
    profile = dict(profile or {})
    resolve_detector(profile)  # `detector` is a name, not a parameter: checked, then skipped
    kind = profile.get("profile", "clean")
    if kind not in PROFILES:
        raise ValueError(f"perception.profile: unknown profile {kind!r} (expected {' | '.join(PROFILES)})")
    params = dict(PROFILES[kind])
    for key, value in profile.items():
        if key in ("profile", "detector") or value is None:
            continue
        if key not in params:
            raise ValueError(f"perception.{key}: unknown parameter (expected one of {', '.join(sorted(params))})")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ValueError(f"perception.{key}: expected a finite number, got {value!r}")
        if kind != "clean":
            params[key] = float(value)
    for key, value in params.items():
        if key in _UNIT_PARAMS and not 0.0 <= value <= 1.0:
            raise ValueError(f"perception.{key}: must be in 0..1, got {value}")
        if key not in _UNIT_PARAMS and value < 0.0:
            raise ValueError(f"perception.{key}: must be >= 0, got {value}")
    for lo, hi in _ORDERED:
        if params[lo] > params[hi]:
            raise ValueError(f"perception.{lo}: must be <= {hi}, got {params[lo]} > {params[hi]}")
    if params["score_min"] + params["score_span"] > 1.0:
        raise ValueError("perception.score_min + score_span: must be <= 1")
    return kind, params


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


# ---- deterministic draws ---------------------------------------------------------------


def _uniform(seed, *key):
    """A uniform number in [0, 1) fixed by (seed, key)."""
    digest = hashlib.blake2b(repr((int(seed),) + key).encode(), digest_size=8).digest()
    return int.from_bytes(digest, "little") / 2.0**64


def _wave(seed, key, phi, dist_m=None):
    """A smooth pseudo-random function of the viewing azimuth phi (radians) and, when given,
    of the log range: about N(0, 1) at any view, fixed per (seed, key). Three harmonics in
    phi make features some 60 degrees wide; the range term turns over about once between
    1 m and 5 m."""
    th = [2.0 * math.pi * _uniform(seed, *key, "phase", i) for i in range(4)]
    g = math.cos(phi + th[0]) + 0.8 * math.cos(2.0 * phi + th[1]) + 0.6 * math.cos(3.0 * phi + th[2])
    var = 0.5 * (1.0 + 0.64 + 0.36)
    if dist_m is not None:
        g += math.cos(3.0 * math.log(max(dist_m, 0.1)) + th[3])
        var += 0.5
    return g / math.sqrt(var)


def _smooth_uniform(seed, key, phi, dist_m):
    """_wave mapped through the normal CDF: about uniform in (0, 1) over objects and seeds,
    but smooth over nearby views."""
    return 0.5 * (1.0 + math.erf(_wave(seed, key, phi, dist_m) / math.sqrt(2.0)))


def _mix64(x):
    """splitmix64 finaliser over a uint64 array (wrapping arithmetic)."""
    with np.errstate(over="ignore"):
        x = x + np.uint64(0x9E3779B97F4A7C15)
        x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        return x ^ (x >> np.uint64(31))


def _pixel_uniforms(seed, frame, stream, index):
    """Uniforms in (0, 1) per pixel index (array) of one frame, fixed by (seed, frame, stream)."""
    base = np.uint64(int.from_bytes(hashlib.blake2b(repr((int(seed), frame, stream)).encode(), digest_size=8).digest(), "little") & _MASK64)
    bits = _mix64(_mix64(index.astype(np.uint64)) ^ base)
    return ((bits >> np.uint64(11)).astype(np.float64) + 0.5) / 2.0**53


def _wrap(rad):
    return math.atan2(math.sin(rad), math.cos(rad))


class _View:
    """Where a frame was taken: pinhole intrinsics and the camera pose in the world."""

    def __init__(self, pose, width, height, hfov_deg, sensor_height_m):
        self.known = pose is not None
        self.x, self.y, self.z, self.yaw = pose if self.known else (0.0, 0.0, sensor_height_m, 0.0)
        self.fx = (width / 2.0) / math.tan(math.radians(hfov_deg) / 2.0)
        self.cx, self.cy = width / 2.0, height / 2.0

    def azimuth_to_camera(self, u):
        """World azimuth from a point seen at column u back to the camera: which side of an
        object the camera sees it from."""
        return _wrap(self.yaw + math.atan2(self.cx - u, self.fx) + math.pi)

    def world_point(self, u, v, depth_m):
        right = (u - self.cx) * depth_m / self.fx
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (self.x + depth_m * c + right * s, self.y + depth_m * s - right * c, self.z - (v - self.cy) * depth_m / self.fx)


def _occluded_share(mask, depth, bbox):
    """Share of an object's outline that is hidden: outline pixels next to something nearer
    than the object, or cut by the image border. A cheap stand-in for visible / full extent.
    bbox [x0, y0, x1, y1) bounds the mask."""
    h, w = mask.shape
    x0, y0, x1, y1 = max(0, bbox[0] - 1), max(0, bbox[1] - 1), min(w, bbox[2] + 1), min(h, bbox[3] + 1)
    m = mask[y0:y1, x0:x1]
    dz = depth[y0:y1, x0:x1]
    k = np.ones((3, 3), np.uint8)
    ring = cv2.dilate(m.astype(np.uint8), k).astype(bool) & ~m
    nearest = cv2.erode(np.where(m, dz, np.float32(np.inf)).astype(np.float32), k)
    front = int((ring & (dz < nearest - np.float32(OCCLUDER_MARGIN_M))).sum())
    border = 0
    if y0 == 0:
        border += int(m[0, :].sum())
    if y1 == h:
        border += int(m[-1, :].sum())
    if x0 == 0:
        border += int(m[:, 0].sum())
    if x1 == w:
        border += int(m[:, -1].sum())
    outline = int(ring.sum()) + border
    return (front + border) / outline if outline else 0.0


def _bounds(boxes):
    return [min(b[0] for b in boxes), min(b[1] for b in boxes), max(b[2] for b in boxes), max(b[3] for b in boxes)]


def _mask_bounds(mask):
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    return [int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1]


def _article(word):
    return ("an " if word[:1] in "aeiou" else "a ") + word


class Detector:
    def __init__(self, labels, profile=None, seed=0, min_area_px=MIN_AREA_PX, world=None, detector=None, detector_dir=None):
        try:
            self.labels = {int(k): str(v) for k, v in dict(labels or {}).items()}
        except (TypeError, ValueError) as err:
            raise ValueError(f"labels: expected {{body_id: category}}, got {labels!r} ({err})") from None
        self.kind, self.params = resolve_profile(profile)
        self.seed = int(seed)
        self.min_area_px = int(min_area_px)
        self.world = world
        sim = dict(getattr(world, "sim", None) or {})
        self.hfov_deg = float(sim.get("hfov_deg", DEFAULT_HFOV_DEG))
        self.sensor_height_m = float(sim.get("sensor_height_m", DEFAULT_SENSOR_HEIGHT_M))
        self.depth_range = (float(sim.get("depth_min_m", DEPTH_RANGE_M[0])), float(sim.get("depth_max_m", DEPTH_RANGE_M[1])))
        p = self.params
        self._views_matter = any(
            p[k] > 0
            for k in ("score_jitter", "miss_rate", "miss_far_rate", "occlusion_miss", "lookalike_rate", "false_positive_rate", "verifier_error_close", "verifier_error_far")
        )
        if world is not None and self._views_matter:
            world.remember_camera_poses()
        self.detector = resolve_detector(profile, detector)
        self._net = _nanodet(detector_dir) if self.detector == "nanodet" else None
        self._raw = collections.OrderedDict()  # rgb digest -> (raw detections, latency ms)

    # ---- detector ------------------------------------------------------------------------

    def detect(self, seg, rgb, depth, width, height, query, inject=None):
        w, h = _size(width, height)
        seg = _frame(seg, "<i4", (h, w), "seg")
        _frame(rgb, np.uint8, (h, w, 3), "rgb")
        depth_buf = depth
        depth = _frame(depth, "<f4", (h, w), "depth")
        if not isinstance(query, str) or not canonical(query):
            raise ValueError(f"detect: query must name an object category, got {query!r}")
        if inject not in INJECTIONS:
            raise ValueError(f"detect: unknown inject {inject!r} (expected false_positive | miss)")
        if inject == "miss":
            return []
        if self._net is not None:
            rgb_arr = _frame(rgb, np.uint8, (h, w, 3), "rgb")
            if inject is None and coco_classes(query):
                return self._nanodet_detect(rgb_arr, depth, query)
            dets = self._sensor_detect(seg, depth, depth_buf, w, h, query, inject)
            for d in dets:
                d["answered_by"] = "injected" if inject else "sensor-model"
            return dets
        return self._sensor_detect(seg, depth, depth_buf, w, h, query, inject)

    def _sensor_detect(self, seg, depth, depth_buf, w, h, query, inject):
        visible = {int(i) for i in np.unique(seg) if int(i) in self.labels}
        targets = sorted(i for i in visible if matches(query, self.labels[i]))
        if inject == "false_positive":
            return [self._far_false_positive(seg, depth, targets, query)]

        view = self._view(depth_buf, w, h) if self._views_matter else None
        dets = [d for i in targets for d in self._object_boxes(seg, depth, i, query, view, lookalike=False)]
        p = self.params
        if p["lookalike_rate"] > 0:
            q = canonical(query)
            for i in sorted(visible):
                if i not in targets and is_lookalike(query, self.labels[i]) and self._confusable(i, q):
                    dets.extend(self._object_boxes(seg, depth, i, query, view, lookalike=True))
        if p["false_positive_rate"] > 0:
            dets.extend(self._structure_false_positives(seg, depth, query, view))
        dets.sort(key=lambda d: -d["score"])
        return dets

    # ---- NanoDet --------------------------------------------------------------------------

    def _raw_detections(self, rgb_arr):
        """(NanoDet's detections at NANODET_PROBE_SCORE, latency ms of the run) for a frame,
        run once per frame."""
        key = frame_key(rgb_arr.tobytes())
        hit = self._raw.get(key)
        if hit is None:
            dets = self._net.detect(rgb_arr, score_threshold=NANODET_PROBE_SCORE)
            hit = (dets, self._net.last_latency_ms)
            self._raw[key] = hit
            while len(self._raw) > NANODET_FRAME_CACHE:
                self._raw.popitem(last=False)
        else:
            self._raw.move_to_end(key)
        return hit

    def _nanodet_detect(self, rgb_arr, depth, query):
        raw, latency = self._raw_detections(rgb_arr)
        h, w = depth.shape
        out = []
        for d in raw:
            if d["score"] < NANODET_DETECT_SCORE or not coco_answers(d["label"], query):
                continue
            x1, y1, x2, y2 = d["box"]
            box = [max(0, int(math.floor(x1))), max(0, int(math.floor(y1))), min(w, int(math.ceil(x2))), min(h, int(math.ceil(y2)))]
            if (box[2] - box[0]) * (box[3] - box[1]) < self.min_area_px:
                continue
            area, anchor, raised = self._depth_footprint(depth, box)
            if raised < NANODET_MIN_RAISED_SHARE:
                continue  # what the box shows lies on the floor plane: it is the floor
            out.append({
                "category": query, "score": round(float(d["score"]), 4), "box": box, "area_px": area, "anchor": anchor,
                "answered_by": "nanodet", "coco_label": d["label"], "latency_ms": latency,
            })
        out.sort(key=lambda d: -d["score"])
        return out

    def _depth_footprint(self, depth, box):
        """(area px, anchor [u, v], raised share) of what a box shows, from depth: the pixels
        with a return near the box's nearer readings are the object (what shows behind it is
        farther); the anchor is their most interior pixel, so a depth patch there reads the
        object; the raised share is how many of them stand above the floor band."""
        x1, y1, x2, y2 = box
        patch = depth[y1:y2, x1:x2]
        lo, hi = (np.float32(x) for x in self.depth_range)
        valid = (patch > lo) & (patch < hi)
        if not valid.any():
            return int(patch.size), [(x1 + x2) // 2, (y1 + y2) // 2], 1.0
        near = float(np.percentile(patch[valid], 20))
        fg = valid & (patch <= np.float32(near + NANODET_FOREGROUND_BAND_M))
        n, lab, stats, _ = cv2.connectedComponentsWithStats(fg.astype(np.uint8), connectivity=8)
        biggest = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
        comp = (lab == biggest).astype(np.uint8)
        dist = cv2.distanceTransform(np.pad(comp, 1), cv2.DIST_L2, 5)[1:-1, 1:-1]
        v, u = np.unravel_index(int(np.argmax(dist)), dist.shape)
        # Height above the floor of each foreground pixel (level camera, square pixels).
        h, w = depth.shape
        f = (w / 2.0) / math.tan(math.radians(self.hfov_deg) / 2.0)
        rows = np.arange(y1, y2, dtype=np.float32)[:, None] - np.float32((h - 1) / 2.0)
        height = np.float32(self.sensor_height_m) - rows * patch / np.float32(f)
        raised = float((height[fg] > NANODET_FLOOR_BAND_M).mean())
        return int(fg.sum()), [x1 + int(u), y1 + int(v)], raised

    def _nanodet_verify(self, rgb_arr, depth, box, query):
        """NanoDet on a square close-up of the box: is a detection of a class answering the
        query, covering the close-up's centre, at least NANODET_VERIFY_SCORE? And, what the
        net cannot see, is the object's metric size (from depth over the box) one that
        the catalog's models of the query have (size_check.py)? A confirmed box of the wrong
        size is refused with the measured size and the catalog's range."""
        h, w = rgb_arr.shape[:2]
        x1, y1, x2, y2 = box
        bw, bh = x2 - x1, y2 - y1
        side = max(bw, bh) * (1.0 + 2.0 * NANODET_VERIFY_MARGIN)
        cx, cy = (x1 + x2) / 2.0, (y1 + y2) / 2.0
        cx0, cy0 = max(0, int(round(cx - side / 2))), max(0, int(round(cy - side / 2)))
        cx1, cy1 = min(w, int(round(cx + side / 2))), min(h, int(round(cy + side / 2)))
        crop = np.ascontiguousarray(rgb_arr[cy0:cy1, cx0:cx1])
        dets = self._net.detect(crop, score_threshold=NANODET_PROBE_SCORE)
        latency = self._net.last_latency_ms
        u, v = cx - cx0, cy - cy0
        covering = [d for d in dets if d["box"][0] <= u <= d["box"][2] and d["box"][1] <= v <= d["box"][3]]
        answering = [d for d in covering if coco_answers(d["label"], query)]
        others = [d for d in covering if not coco_answers(d["label"], query)]
        q = canonical(query)
        best = max(answering, key=lambda d: d["score"], default=None)
        other = max(others, key=lambda d: d["score"], default=None)
        # Whether another class outscores the query at the centre does not decide: NanoDet's
        # close-ups of true sofas and toilets often score a bed or a cup higher (measured on
        # scenarios/furnished/), and refusing them cost more episodes than the look-alikes
        # it caught. What else was seen is in `seen`.
        if best is not None and best["score"] >= NANODET_VERIFY_SCORE:
            is_target, confidence = True, best["score"]
            reason = f"the close-up shows {_article(q)} ({best['label']}, {best['score']:.2f})"
        else:
            is_target = False
            confidence = 1.0 - (best["score"] if best else 0.0)
            if other is not None:
                reason = f"the close-up shows {_article(other['label'])} ({other['score']:.2f}), not {_article(q)}"
            elif best is not None:
                reason = f"the close-up shows {_article(q)} only faintly ({best['score']:.2f} < {NANODET_VERIFY_SCORE})"
            else:
                reason = f"the close-up shows nothing the detector knows: no {q}"
        out = {
            "is_target": is_target, "confidence": round(float(confidence), 4), "reason": reason,
            "answered_by": "nanodet", "latency_ms": latency,
            "seen": [{"label": d["label"], "score": d["score"]} for d in covering[:5]],
        }
        if is_target:
            out.update(self._size_verdict(depth, box, q, reason, confidence))
        return out

    def _size_verdict(self, depth, box, q, reason, confidence):
        """The size check's part of a confirmed verdict: {size} when it passes, {is_target:
        False, reason, size} when the size is no catalog model's; without the furniture
        library the check is skipped and `size_check` says why."""
        import size_check

        try:
            got = size_check.check(depth, box, q, self.hfov_deg, self.sensor_height_m, self.depth_range)
        except RuntimeError as err:  # the furniture library is not set up: no ranges
            return {"size_check": f"skipped: {err}"}
        if got["refused"] is None:
            return {"size": got["size"], "size_check": "passed"}
        # Stated like the net's own refusals: 1 - the query's close-up score.
        return {
            "is_target": False, "confidence": round(1.0 - float(confidence), 4), "reason": f"{got['refused']} (though {reason})",
            "size": got["size"], "size_check": "refused",
        }

    def _score(self, area_px, frame_px):
        # Bigger visible extent -> more confident, as with real detectors; saturates at
        # score_full_area of the frame so a close object is not more than "certain".
        p = self.params
        return p["score_min"] + p["score_span"] * min(1.0, math.sqrt(area_px / (p["score_full_area"] * frame_px)))

    def _view(self, depth_buf, width, height):
        pose = None
        if self.world is not None:
            pose = self.world.camera_pose_of(frame_key(depth_buf))
        return _View(pose, width, height, self.hfov_deg, self.sensor_height_m)

    def _confusable(self, body, q):
        """Decided once per episode (seed), object and query: this armchair is a "chair" to the
        detector or it is not."""
        return _uniform(self.seed, "confusable", body, q) < self.params["lookalike_rate"]

    def _object_geometry(self, mask, depth, view, bbox):
        """(range m, azimuth to camera, occluded share) of a visible object inside bbox."""
        x0, y0, x1, y1 = bbox
        m = mask[y0:y1, x0:x1]
        vs, us = np.nonzero(m)
        lo, hi = (np.float32(x) for x in self.depth_range)
        z = depth[y0:y1, x0:x1][vs, us]
        z = z[(z > lo) & (z < hi)]
        dist = float(np.median(z)) if z.size else self.depth_range[1]
        return dist, view.azimuth_to_camera(x0 + float(us.mean())), _occluded_share(mask, depth, bbox)

    def _miss_probability(self, dist_m, occluded):
        p = self.params
        far = 1.0 / (1.0 + math.exp(-(dist_m - p["miss_distance_m"]) / p["miss_distance_width_m"]))
        seen = (1.0 - p["miss_rate"]) * (1.0 - p["miss_far_rate"] * far) * (1.0 - p["occlusion_miss"] * occluded)
        return 1.0 - seen

    def _object_boxes(self, seg, depth, body, query, view, lookalike):
        frame_px = seg.size
        mask = seg == body
        comps = _components(mask, self.min_area_px)
        if not comps:
            return []
        factor = 1.0
        if view is not None:
            p, q = self.params, canonical(query)
            dist, phi, occluded = self._object_geometry(mask, depth, view, _bounds([c[0] for c in comps]))
            p_miss = self._miss_probability(dist, occluded)
            if p_miss > 0 and _smooth_uniform(self.seed, ("miss", body, q), phi, dist) < p_miss:
                return []
            if p["score_jitter"] > 0:
                factor = 1.0 + p["score_jitter"] * max(-2.0, min(2.0, _wave(self.seed, ("score", body, q), phi)))
            if lookalike:
                base = p["lookalike_affinity_min"] + (p["lookalike_affinity_max"] - p["lookalike_affinity_min"]) * _uniform(self.seed, "affinity", body, q)
                affinity = base + p["lookalike_view_spread"] * _wave(self.seed, ("affinity", body, q), phi)
                if affinity < p["lookalike_threshold"]:
                    return []  # from this side it is plainly not the query
                factor *= min(1.0, affinity)
        out = []
        for box, area, anchor in comps:
            s = self._score(area, frame_px)
            if factor != 1.0:
                s = min(0.99, max(0.05, s * factor))
            out.append({"category": query, "score": round(s, 4), "box": box, "area_px": area, "anchor": anchor})
        return out

    def _structure_false_positives(self, seg, depth, query, view):
        """Hallucinated boxes on walls and floor (GroundingDINO fires on texture and clutter),
        decided per world patch and view bin."""
        p, q = self.params, canonical(query)
        h, w = seg.shape
        lo, hi = (np.float32(x) for x in self.depth_range)
        labelled = np.isin(seg, list(self.labels)) if self.labels else np.zeros_like(seg, dtype=bool)
        structure = (seg >= 0) & ~labelled & (depth > lo) & (depth < hi)
        cols, rows = FP_GRID
        out, seen = [], set()
        for r in range(rows):
            for c in range(cols):
                x0, x1, y0, y1 = c * w // cols, (c + 1) * w // cols, r * h // rows, (r + 1) * h // rows
                cell = structure[y0:y1, x0:x1]
                if cell.size == 0 or cell.mean() < FP_STRUCTURE_SHARE:
                    continue
                # The cell's most interior structure pixel, found on a 4x coarser grid.
                coarse = np.pad(cell[2::4, 2::4].astype(np.uint8), 1)
                dist = cv2.distanceTransform(coarse, cv2.DIST_L2, 3)[1:-1, 1:-1]
                dv, du = np.unravel_index(int(np.argmax(dist)), dist.shape)
                u, v = x0 + 2 + 4 * int(du), y0 + 2 + 4 * int(dv)
                z = float(depth[v, u])
                if z < FP_MIN_RANGE_M:
                    continue
                patch = tuple(int(math.floor(x / FP_CELL_M)) for x in view.world_point(u, v, z))
                azimuth = math.degrees(view.azimuth_to_camera(u)) % 360.0
                key = ("fp", q, patch, int(azimuth // FP_VIEW_BIN_DEG), int(z // FP_RANGE_BIN_M))
                if key in seen:
                    continue
                seen.add(key)
                if _uniform(self.seed, *key) >= p["false_positive_rate"]:
                    continue
                size_m = p["fp_size_min_m"] + (p["fp_size_max_m"] - p["fp_size_min_m"]) * _uniform(self.seed, *key, "size")
                half = int(np.clip(size_m / 2.0 * view.fx / z, *FP_HALF_PX))
                box = _patch_box(u, v, half, w, h)
                area = int(structure[box[1] : box[3], box[0] : box[2]].sum())
                if area < self.min_area_px:
                    continue
                rel = p["fp_score_min"] + (p["fp_score_max"] - p["fp_score_min"]) * _uniform(self.seed, *key, "score")
                score = round(min(0.99, max(0.05, self._score(area, seg.size) * rel)), 4)
                out.append({"category": query, "score": score, "box": box, "area_px": area, "anchor": [u, v]})
        return out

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

    # ---- verifier ------------------------------------------------------------------------

    def verify(self, seg, rgb, depth, width, height, box, query):
        """Does `box` ([x1, y1, x2, y2] pixels, end exclusive) show `query`? What an MLLM
        double-check answers: {is_target, confidence, reason}. Its error grows as the object
        looks smaller (farther, more hidden) and varies smoothly with the view; close up it
        is far better than the detector, yet never perfect outside `clean`. The stated
        confidence is the same whether the answer is right or wrong, as a model's would be."""
        w, h = _size(width, height)
        seg = _frame(seg, "<i4", (h, w), "seg")
        _frame(rgb, np.uint8, (h, w, 3), "rgb")
        depth_buf = depth
        depth = _frame(depth, "<f4", (h, w), "depth")
        if not isinstance(query, str) or not canonical(query):
            raise ValueError(f"verify: query must name an object category, got {query!r}")
        x1, y1, x2, y2 = _box_pixels(box, w, h)
        if self._net is not None:
            if coco_classes(query):
                return self._nanodet_verify(_frame(rgb, np.uint8, (h, w, 3), "rgb"), depth, (x1, y1, x2, y2), query)
            return dict(self._sensor_verify(seg, depth, depth_buf, w, h, x1, y1, x2, y2, query), answered_by="sensor-model")
        return self._sensor_verify(seg, depth, depth_buf, w, h, x1, y1, x2, y2, query)

    def _sensor_verify(self, seg, depth, depth_buf, w, h, x1, y1, x2, y2, query):
        q = canonical(query)
        region = seg[y1:y2, x1:x2]
        box_px = region.size
        ids, counts = np.unique(region, return_counts=True)
        objects = [(int(c), int(i)) for i, c in zip(ids, counts) if int(i) in self.labels and c >= VERIFIER_MIN_COVERAGE * box_px]
        targets = [o for o in objects if matches(query, self.labels[o[1]])]
        truth = bool(targets)
        subject = max(targets or objects, default=None)
        p = self.params
        view = self._view(depth_buf, w, h) if self._views_matter else None
        if subject is not None:
            count, body = subject
            category = self.labels[body]
            lookalike = is_lookalike(query, category)
            subject_mask = seg == body
            in_box = np.zeros_like(subject_mask)
            in_box[y1:y2, x1:x2] = subject_mask[y1:y2, x1:x2]
            apparent = math.sqrt(count / seg.size)
        else:
            body, category, lookalike = None, None, False
            in_box = np.zeros_like(seg, dtype=bool)
            in_box[y1:y2, x1:x2] = True
            apparent = math.sqrt(box_px / seg.size)
        wrong, p_err = False, 0.0
        if view is not None and p["verifier_error_far"] > 0:
            lo, hi = (np.float32(x) for x in self.depth_range)
            vs, us = np.nonzero(in_box)
            z = depth[vs, us]
            z = z[(z > lo) & (z < hi)]
            dist = float(np.median(z)) if z.size else self.depth_range[1]
            u_mid = float(us.mean())
            phi = view.azimuth_to_camera(u_mid)
            occluded = _occluded_share(subject_mask, depth, _mask_bounds(subject_mask)) if body is not None else 0.0
            size = apparent * (1.0 - 0.5 * occluded)
            p_err = p["verifier_error_close"] + (p["verifier_error_far"] - p["verifier_error_close"]) * (1.0 - min(1.0, size / p["verifier_full_size"])) ** 2
            if not truth and not lookalike:
                p_err *= p["verifier_distinct_factor"]  # a wall or a plant is easy to rule out
            if body is not None:
                subject_key = ("object", body)
            else:
                v_mid = float(vs.mean())
                subject_key = ("structure",) + tuple(int(math.floor(x / FP_CELL_M)) for x in view.world_point(u_mid, v_mid, dist))
            wrong = _smooth_uniform(self.seed, ("verify", subject_key, q), phi, dist) < p_err
        is_target = truth != wrong
        if wrong:
            reason = f"the box shows {_article(q)}" if is_target else f"the box does not clearly show {_article(q)}"
        elif truth:
            reason = f"the box shows {_article(q)}"
        elif category is not None:
            reason = f"the box shows {_article(canonical(category))}, not {_article(q)}"
        else:
            floor = (y1 + y2) / 2.0 > h / 2.0  # the floor is seen below the horizon
            reason = f"no {q} in the box: it shows {'the floor' if floor else 'a wall'}"
        return {"is_target": bool(is_target), "confidence": round(1.0 - p_err, 4), "reason": reason}

    # ---- depth ---------------------------------------------------------------------------

    def depth_stats(self, depth, width, height, u, v, k=5, noise_m=0.0, seed=0):
        """depth_stats on what this profile's depth sensor returns for the frame: range-
        proportional noise (depth_noise_m at 1 m) and pixels without a return (at random, and
        more at depth edges), fixed per frame so reading it again gives the same values."""
        p = self.params
        lo, hi = self.depth_range
        if p["depth_noise_m"] == 0 and p["depth_invalid_rate"] == 0 and p["depth_edge_invalid_rate"] == 0:
            return depth_stats(depth, width, height, u, v, k, noise_m, seed, lo, hi)
        w, h = _size(width, height)
        d = _frame(depth, "<f4", (h, w), "depth")
        cu, cv, r = _patch_centre(u, v, k, w, h, noise_m)
        y0, y1, x0, x1 = max(0, cv - r), min(h, cv + r + 1), max(0, cu - r), min(w, cu + r + 1)
        raw = d[y0:y1, x0:x1].astype(np.float64)
        # Neighbours one pixel out, to find depth edges inside the patch.
        ey0, ey1, ex0, ex1 = max(0, y0 - 1), min(h, y1 + 1), max(0, x0 - 1), min(w, x1 + 1)
        ext = d[ey0:ey1, ex0:ex1].astype(np.float64)
        step = np.zeros_like(ext)
        step[1:, :] = np.maximum(step[1:, :], np.abs(ext[1:, :] - ext[:-1, :]))
        step[:-1, :] = np.maximum(step[:-1, :], np.abs(ext[1:, :] - ext[:-1, :]))
        step[:, 1:] = np.maximum(step[:, 1:], np.abs(ext[:, 1:] - ext[:, :-1]))
        step[:, :-1] = np.maximum(step[:, :-1], np.abs(ext[:, 1:] - ext[:, :-1]))
        edge = step[y0 - ey0 : y0 - ey0 + raw.shape[0], x0 - ex0 : x0 - ex0 + raw.shape[1]] > DEPTH_EDGE_M
        rows, cols = np.mgrid[y0:y1, x0:x1]
        index = (rows * w + cols).ravel()
        frame = frame_key(depth)
        valid = (raw > np.float32(lo)) & (raw < np.float32(hi))
        u1 = _pixel_uniforms(self.seed, frame, "depth-a", index).reshape(raw.shape)
        u2 = _pixel_uniforms(self.seed, frame, "depth-b", index).reshape(raw.shape)
        u3 = _pixel_uniforms(self.seed, frame, "depth-hole", index).reshape(raw.shape)
        gauss = np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * np.pi * u2)
        sensed = np.where(valid, np.clip(raw + p["depth_noise_m"] * raw * gauss, lo, hi), raw)
        hole = valid & (u3 < np.where(edge, p["depth_edge_invalid_rate"], p["depth_invalid_rate"]))
        sensed = np.where(hole, hi, sensed)
        return _patch_stats(sensed, noise_m, seed, lo, hi)


def _box_pixels(box, width, height):
    try:
        x1, y1, x2, y2 = (float(b) for b in box)
    except (TypeError, ValueError):
        raise ValueError(f"verify: box must be [x1, y1, x2, y2] pixels, got {box!r}") from None
    if not all(math.isfinite(b) for b in (x1, y1, x2, y2)):
        raise ValueError(f"verify: box must be finite, got {box!r}")
    x1, x2 = max(0, int(math.floor(x1))), min(width, int(math.ceil(x2)))
    y1, y2 = max(0, int(math.floor(y1))), min(height, int(math.ceil(y2)))
    if x2 <= x1 or y2 <= y1:
        raise ValueError(f"verify: box {box!r} is empty inside the {width} x {height} frame")
    return x1, y1, x2, y2


def _patch_centre(u, v, k, w, h, noise_m):
    if isinstance(k, bool) or int(k) != k or k < 1 or k % 2 == 0:
        raise ValueError(f"depth_stats: k must be a positive odd integer, got {k!r}")
    if not (math.isfinite(float(u)) and math.isfinite(float(v))):
        raise ValueError(f"depth_stats: pixel must be finite, got ({u!r}, {v!r})")
    if noise_m < 0:
        raise ValueError(f"depth_stats: noise_m must be >= 0, got {noise_m}")
    cu = min(max(int(math.floor(float(u))), 0), w - 1)
    cv = min(max(int(math.floor(float(v))), 0), h - 1)
    return cu, cv, int(k) // 2


def _patch_stats(raw, noise_m, seed, depth_min, depth_max):
    # Compare in float32: a reading clipped to float32(0.1) is "at the limit", not inside it.
    valid = (raw > np.float32(depth_min)) & (raw < np.float32(depth_max))
    patch = raw.astype(np.float64)
    if noise_m > 0 and valid.any():
        rng = np.random.default_rng(int(seed))
        patch[valid] = np.clip(patch[valid] + rng.normal(0.0, noise_m, int(valid.sum())), depth_min, depth_max)
    return {"median": float(np.median(patch)), "std": float(np.std(patch)), "valid": int(valid.sum())}


def depth_stats(depth, width, height, u, v, k=5, noise_m=0.0, seed=0, depth_min=DEPTH_RANGE_M[0], depth_max=DEPTH_RANGE_M[1]):
    """Median and (population) std of the k x k depth patch centred at pixel (u, v).

    (u, v) may be fractional (a box centre) and is clamped into the image; the patch is
    cropped at the borders. `valid` counts raw readings strictly inside (depth_min,
    depth_max): a reading at the clip means "no return". Noise, when asked (an injected
    fault), is added to valid readings only and clipped back into the range.
    """
    w, h = _size(width, height)
    d = _frame(depth, "<f4", (h, w), "depth")
    cu, cv, r = _patch_centre(u, v, k, w, h, noise_m)
    raw = d[max(0, cv - r) : cv + r + 1, max(0, cu - r) : cu + r + 1]
    return _patch_stats(raw, noise_m, seed, depth_min, depth_max)
