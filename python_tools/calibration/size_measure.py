"""The size check (size_check.py) on saved calibration frames: NanoDet's detections for the
ObjectNav queries, matched to the segmentation as `bench detector` matches them (hit,
confusion, loose, structure), before and after refusing the boxes whose measured size no
catalog model of the query has. The tolerance is chosen on the first frame set (the best
pooled precision keeping at least KEEP_HITS of its true hits, see choose) and reported on
the others.

    python -m calibration.size_measure TUNE [REPORT ...] [--json OUT]   (from python_tools/)

Each argument is a frames pickle kept by `bench detector` (HARNESSVLN_CALIBRATION_FRAMES)
or a suite folder (rendered, or read from that cache).
"""

from __future__ import annotations

import collections
import json
import math
import pickle
import sys

import perception
import size_check
from furniture import library
from vocabulary import COCO, VOCABULARY_FILE, canonical

from .bench import collect
from .matching import classify
from .measure import truth_of

with open(VOCABULARY_FILE, encoding="utf-8") as _f:
    # HM3D ObjectNav's six goal categories.
    OBJECTNAV = tuple(json.load(_f)["objectnav_categories"])

# Candidate tolerances (relative) tried on the tuning frames.
OVER = (0.0, 0.1, 0.2, 0.3, 0.5)
UNDER = (None, 0.2, 0.4)
# A tolerance is acceptable when the check keeps at least this share of the true hits.
KEEP_HITS = 0.97


def load(path):
    if path.endswith(".pickle"):
        with open(path, "rb") as f:
            frames, _ = pickle.load(f)
        return frames
    return collect(path, 2)[0]


def records(frames):
    """[(query, outcome, object category, size or None)] of the boxes the perception layer
    reports for the ObjectNav queries (nanodet_records' filter, and floor boxes dropped as
    perception drops them), each with its measured size."""
    det = perception.Detector({}, {"profile": "clean"})
    out = []
    for fi, f in enumerate(frames):
        truth = truth_of(f)
        depth = f.depth()
        for d in f.raw or []:
            if d["score"] < perception.NANODET_DETECT_SCORE or d["label"] not in COCO:
                continue
            q = canonical(COCO[d["label"]])
            if q not in OBJECTNAV:
                continue
            x1, y1, x2, y2 = d["box"]
            box = [max(0, math.floor(x1)), max(0, math.floor(y1)), min(f.width, math.ceil(x2)), min(f.height, math.ceil(y2))]
            if (box[2] - box[0]) * (box[3] - box[1]) < perception.MIN_AREA_PX:
                continue
            _, _, raised = det._depth_footprint(depth, box)
            if raised < perception.NANODET_MIN_RAISED_SHARE:
                continue
            outcome, _, cat = classify(truth, d["box"], q)
            size = size_check.measure(depth, box, det.hfov_deg, det.sensor_height_m, det.depth_range)
            out.append((q, outcome, cat, size))
    return out


def score(recs, ranges, tol):
    """Per query and pooled: detections, precision before/after, hits refused, confusions
    refused."""
    rows = collections.OrderedDict()
    for q in list(OBJECTNAV) + ["(all)"]:
        mine = [r for r in recs if q == "(all)" or r[0] == q]
        kept = [r for r in mine if size_check.judge(r[3], r[0], ranges, tol) is None]
        hits = sum(r[1] == "hit" for r in mine)
        khits = sum(r[1] == "hit" for r in kept)
        conf = sum(r[1] == "confusion" for r in mine)
        kconf = sum(r[1] == "confusion" for r in kept)
        rows[q] = {
            "detections": len(mine), "kept": len(kept), "hits": hits, "hits_refused": hits - khits,
            "confusions": conf, "confusions_refused": conf - kconf,
            "precision_before": round(hits / len(mine), 3) if mine else None,
            "precision_after": round(khits / len(kept), 3) if kept else None,
            "recall_lost": round((hits - khits) / hits, 3) if hits else None,
        }
    return rows


def choose(recs, ranges):
    """The tolerance with the best pooled precision among those keeping KEEP_HITS of the
    hits; ties go to the wider tolerance."""
    best = None
    for over in OVER:
        for under in UNDER:
            tol = {"over": over, "under": under}
            s = score(recs, ranges, tol)["(all)"]
            if s["hits"] and (s["hits"] - s["hits_refused"]) / s["hits"] < KEEP_HITS:
                continue
            key = (s["precision_after"] or 0.0, over, -1 if under is None else -under)
            if best is None or key > best[0]:
                best = (key, tol)
    return best[1] if best else {"over": max(OVER), "under": None}


def table(name, rows):
    lines = [f"== {name}", "query  detections  precision before -> after  hits refused  confusions refused"]
    for q, r in rows.items():
        pb = "-" if r["precision_before"] is None else f"{r['precision_before']:.2f}"
        pa = "-" if r["precision_after"] is None else f"{r['precision_after']:.2f}"
        lines.append(f"{q:7s} {r['detections']:4d}  {pb} -> {pa}  {r['hits_refused']}/{r['hits']}  {r['confusions_refused']}/{r['confusions']}")
    return "\n".join(lines)


def main(argv):
    import argparse

    ap = argparse.ArgumentParser(prog="python -m calibration.size_measure")
    ap.add_argument("tune")
    ap.add_argument("report", nargs="*")
    ap.add_argument("--json")
    a = ap.parse_args(argv)
    ranges = library.size_ranges(set(canonical(q) for q in OBJECTNAV))
    tune = records(load(a.tune))
    tol = choose(tune, ranges)
    result = {"ranges": ranges, "tolerance": tol, "keep_hits": KEEP_HITS, "sets": {}}
    print("catalog ranges (min-max over models): " + "; ".join(f"{k} width {v['width_m'][0]:.2f}-{v['width_m'][1]:.2f} m, height {v['height_m'][0]:.2f}-{v['height_m'][1]:.2f} m ({v['models']} models)" for k, v in ranges.items()))
    print(f"tolerance chosen on {a.tune}: {tol}")
    for name, recs in [(a.tune, tune)] + [(p, records(load(p))) for p in a.report]:
        rows = score(recs, ranges, tol)
        result["sets"][name] = rows
        print(table(name, rows))
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=2)
    return result


if __name__ == "__main__":
    main(sys.argv[1:])
