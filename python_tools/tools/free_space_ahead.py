"""User tool: is the way ahead free? Reads the depth of the latest forward frame.

Measures a central window of the depth image (the columns the agent's body sweeps when it
walks straight, the rows around the horizon) and reports its median and its near
(5th-percentile) depth, and whether nothing in it is closer than `within_m`.

A user tool only measures: it never gets the world, so it cannot move the agent or stop the
episode; the planner decides what to do with the numbers and the harness sends actions.
"""

import numpy as np

SPEC = {
    "name": "free_space_ahead",
    "description": (
        "Median and near (5th percentile) depth of a central window of the latest forward "
        "view, and whether the path ahead is clear within `within_m` metres."
    ),
    "parameters": {
        "type": "object",
        "properties": {
            "within_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 5, "description": "clearance wanted, metres (default 1.0)"},
            "band": {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "description": "window size as a fraction of width and height (default 0.2)"},
        },
        "additionalProperties": False,
    },
    "needs": ["depth"],
}


def run(args, context):
    within_m = float(args.get("within_m", 1.0))
    band = float(args.get("band", 0.2))
    ob = context.get("observation_id")
    depth = context.get("depth")
    if ob is None or depth is None:
        return failed("no_observation", "no frame yet: observe first")
    if not context.get("observation_fresh", False):
        return failed("stale_observation", f"{ob} was taken at another pose: observe first")
    h, w = depth.shape
    bw, bh = max(1, round(w * band)), max(1, round(h * band))
    x0, y0 = (w - bw) // 2, (h - bh) // 2
    window = depth[y0 : y0 + bh, x0 : x0 + bw]
    valid = window[np.isfinite(window) & (window > 0)]
    if valid.size == 0:
        return failed("no_depth", f"no valid depth in the window of {ob}")
    median = float(np.median(valid))
    near = float(np.percentile(valid, 5))
    return {
        "measurements": {
            "observation_id": ob,
            "median_depth_m": round(median, 3),
            "near_depth_m": round(near, 3),
            "within_m": within_m,
            "clear": near >= within_m,
            "window_px": [x0, y0, x0 + bw, y0 + bh],
        },
        "evidence_ids": [ob],
    }


def failed(kind, detail):
    return {"status": "failed", "failure": {"type": kind, "detail": detail}, "measurements": {}}
