"""A detection against the segmentation ground truth of its frame.

The object under a box is the labelled object with the largest share of the box's pixels.
- hit: that object covers at least MIN_SHARE of the box, the box's IoU with the object's
  mask bounding box is at least MIN_IOU, and its category is the one the detection reports;
- confusion: the same, for an object of another category ("reported X for object Y");
- structure: no labelled object covers MIN_SHARE of the box (walls, floor, ceiling);
- loose: an object covers enough of the box but the box does not fit it (IoU below MIN_IOU):
  counted against precision, in none of the three rates.
"""

from __future__ import annotations

import numpy as np

from vocabulary import canonical

MIN_SHARE = 0.1
MIN_IOU = 0.3


class FrameTruth:
    """Visible objects of a frame: body -> (category, mask bbox [x1, y1, x2, y2), area px,
    median depth m)."""

    def __init__(self, seg, depth, labels, depth_range=(0.1, 5.0)):
        self.seg = seg
        self.labels = {int(k): canonical(v) for k, v in labels.items()}
        self.objects = {}
        ids, counts = np.unique(seg, return_counts=True)
        lo, hi = (np.float32(x) for x in depth_range)
        for i, c in zip(ids, counts):
            i = int(i)
            if i not in self.labels:
                continue
            ys, xs = np.nonzero(seg == i)
            z = depth[ys, xs]
            z = z[(z > lo) & (z < hi)]
            dist = float(np.median(z)) if z.size else float(depth_range[1])
            self.objects[i] = (self.labels[i], [int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1], int(c), dist)


def iou(a, b):
    ix = max(0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


def classify(truth, box, category):
    """(outcome, body or None, object category or None) for a detection reporting `category`
    (a canonical vocabulary name) at `box` [x1, y1, x2, y2]."""
    h, w = truth.seg.shape
    x1, y1 = max(0, int(np.floor(box[0]))), max(0, int(np.floor(box[1])))
    x2, y2 = min(w, int(np.ceil(box[2]))), min(h, int(np.ceil(box[3])))
    if x2 <= x1 or y2 <= y1:
        return "structure", None, None
    region = truth.seg[y1:y2, x1:x2]
    ids, counts = np.unique(region, return_counts=True)
    best, share = None, 0.0
    for i, c in zip(ids, counts):
        i = int(i)
        if i in truth.objects and c / region.size > share:
            best, share = i, c / region.size
    if best is None or share < MIN_SHARE:
        return "structure", None, None
    cat, bbox, _, _ = truth.objects[best]
    if iou([x1, y1, x2, y2], bbox) < MIN_IOU:
        return "loose", best, cat
    return ("hit" if cat == canonical(category) else "confusion"), best, cat
