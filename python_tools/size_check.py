"""The metric size of a detected object, from depth, against the furniture catalog's sizes.

NanoDet confuses look-alikes the way it does because it sees only appearance: an armchair,
a sofa or a table reads as "chair". Depth gives what appearance lacks, the object's size in
metres. `measure` turns a box and the depth frame into the object's visible width (the
horizontal extent across the view) and height; `judge` compares them with what the
catalog's models of the queried category can look like from some side:
- width: a model of footprint w x d seen from any side spans between min(w, d) (seen
  edge-on) and hypot(w, d) (seen across the diagonal);
- height: its catalog height.
The ranges come from the real catalog (furniture/library.py size_ranges, the index's
`dimensions_m`) widened by a tolerance measured on calibration frames
(calibration/size_measure.py; python_tools/README.md has the table).

Only evidence that cannot come from a partial view refuses: a box cut by the image's side
edges or top/bottom measures a lower bound of the width or height, and an object hidden
behind another looks smaller, so a refusal for "too small" needs the whole object in view,
and a lower bound refuses only when it already exceeds the category's largest.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

# The object is the box's pixels with a return within this band beyond the box's near
# reading (its 20th percentile): what shows behind it is farther (the same rule as
# perception's NanoDet footprint).
FOREGROUND_BAND_M = 0.5
NEAR_PERCENTILE = 20
# The object's extent is read over the columns (rows) holding at least this share of the
# fullest column's (row's) object pixels.
LINE_SHARE = 0.05
# A box edge within this many pixels of the image border is cut by it.
EDGE_PX = 2
# Fewer object pixels than this: no measurement (nothing refused).
MIN_PIXELS = 50
# The tolerance the verifier applies, chosen on the furnished val suite's calibration frames
# (calibration/size_measure.py: the best pooled precision keeping at least 97 % of the
# true hits): refused wider or taller than the catalog's largest, or, whole in view, below
# 0.8 times its smallest.
TOLERANCE = {"over": 0.0, "under": 0.2}
# A category with fewer catalog models than this is not judged: two TVs (0.56 and 0.78 m
# wide) say little about how wide TVs are, and the furnished houses' TVs are 1.0-1.2 m.
MIN_MODELS = 5


def focal_px(width_px, hfov_deg):
    """Pinhole focal length in pixels from the image width and horizontal field of view."""
    return (width_px / 2.0) / math.tan(math.radians(hfov_deg) / 2.0)


def width_from_depth(span_px, depth_m, fx):
    """Metric width of something `span_px` pixels wide at planar depth `depth_m`."""
    return span_px * depth_m / fx


def _foreground(patch, depth_range):
    """Mask of the nearest surface cluster in a depth patch (largest connected component of
    the returns within FOREGROUND_BAND_M of the near reading), or None."""
    lo, hi = (np.float32(x) for x in depth_range)
    valid = (patch > lo) & (patch < hi)
    if int(valid.sum()) < MIN_PIXELS:
        return None
    near = float(np.percentile(patch[valid], NEAR_PERCENTILE))
    fg = valid & (patch <= np.float32(near + FOREGROUND_BAND_M))
    n, lab, stats, _ = cv2.connectedComponentsWithStats(fg.astype(np.uint8), connectivity=8)
    if n < 2:
        return None
    biggest = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    comp = lab == biggest
    return comp if int(comp.sum()) >= MIN_PIXELS else None


def _kept(counts):
    """(first, last) index of the columns / rows holding at least LINE_SHARE of the fullest
    one's object pixels: a few stray pixels do not widen the object."""
    idx = np.flatnonzero(counts >= LINE_SHARE * counts.max())
    return int(idx[0]), int(idx[-1])


def measure(depth, box, hfov_deg, sensor_height_m, depth_range=(0.1, 5.0)):
    """The object in `box` ([x1, y1, x2, y2] pixels, end exclusive) of a level camera's planar
    depth frame (H x W metres): {width_m, height_m, top_m, depth_m, width_cut, height_cut,
    pixels}, or None when the box holds too few returns. The object is the nearest surface
    cluster of the box. width_m: its column span at the median depth of its pixels; top_m
    and the bottom: the heights above the floor of its top and bottom rows' outer edges, each
    at the median depth of that row's object pixels; height_m = top - bottom. *_cut: the box
    touches the image's side edges (width) or top / bottom (height), so that value is only a
    lower bound."""
    h, w = depth.shape
    x1, y1, x2, y2 = (int(v) for v in box)
    x1, y1, x2, y2 = max(0, x1), max(0, y1), min(w, x2), min(h, y2)
    if x2 <= x1 or y2 <= y1:
        return None
    patch = np.asarray(depth[y1:y2, x1:x2], dtype=np.float32)
    comp = _foreground(patch, depth_range)
    if comp is None:
        return None
    fx = focal_px(w, hfov_deg)
    z_med = float(np.median(patch[comp]))
    c0, c1 = _kept(comp.sum(axis=0))
    r0, r1 = _kept(comp.sum(axis=1))
    width_m = width_from_depth(c1 - c0 + 1, z_med, fx)

    def above_floor(row_edge, row):
        z = float(np.median(patch[row][comp[row]]))
        return sensor_height_m - (y1 + row_edge - h / 2.0) * z / fx

    top_m, bottom_m = above_floor(r0, r0), above_floor(r1 + 1, r1)
    return {
        "width_m": round(width_m, 3), "height_m": round(top_m - bottom_m, 3), "top_m": round(top_m, 3),
        "depth_m": round(z_med, 3), "width_cut": x1 <= EDGE_PX or x2 >= w - EDGE_PX,
        "height_cut": y1 <= EDGE_PX or y2 >= h - EDGE_PX, "pixels": int(comp.sum()),
    }


_RANGES = {}


def catalog_ranges():
    """The furniture library's size ranges (furniture.library.size_ranges), read once; a
    RuntimeError naming `make furniture` when the library is not set up."""
    if "ranges" not in _RANGES:
        from furniture import library

        _RANGES["ranges"] = library.size_ranges()
    return _RANGES["ranges"]


def check(depth, box, category, hfov_deg, sensor_height_m, depth_range=(0.1, 5.0), ranges=None, tolerance=None):
    """{size (measure's output or None), refused (reason or None), ranges_from} for a box
    said to show `category`: the size check the NanoDet verifier runs."""
    ranges = catalog_ranges() if ranges is None else ranges
    size = measure(depth, box, hfov_deg, sensor_height_m, depth_range)
    return {"size": size, "refused": judge(size, category, ranges, TOLERANCE if tolerance is None else tolerance)}


def _label(category):
    return {"sofa": "sofas", "tv": "TVs", "bench": "benches"}.get(category, category + "s")


def judge(size, category, ranges, tolerance):
    """None when `size` (from measure) fits `category`, else the reason, e.g. "the object is
    1.92 m wide; chairs in the catalog are 0.38-0.71 m wide". `ranges` is size_ranges'
    output (the catalog's own extents, quoted in the reason; a category with fewer than
    MIN_MODELS models passes); `tolerance` {"over": share,
    "under": share or None} widens them: refused above max * (1 + over), and, with the whole
    object in view and `under` set, below min * (1 - under). Categories without a range, and
    no measurement, pass."""
    r = ranges.get(category) if size is not None else None
    if r is None or r["models"] < MIN_MODELS:
        return None
    name = _label(category)
    over, under = tolerance["over"], tolerance.get("under")
    for key, word, cut in (("width_m", "wide", "width_cut"), ("height_m", "tall", "height_cut")):
        lo, hi = r[key]
        got = size[key]
        if got > hi * (1.0 + over):
            bound = "at least " if size[cut] else ""
            return f"the object is {bound}{got:.2f} m {word}; {name} in the catalog are {lo:.2f}-{hi:.2f} m {word}"
    if under is not None and not size["width_cut"] and not size["height_cut"]:
        for key, word in (("width_m", "wide"), ("height_m", "tall")):
            lo, hi = r[key]
            if size[key] < lo * (1.0 - under):
                return f"the object is only {size[key]:.2f} m {word}; {name} in the catalog are {lo:.2f}-{hi:.2f} m {word}"
    return None
