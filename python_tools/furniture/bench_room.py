"""Render time of a furnished room: a 5 x 4 m room (floor, four walls) with six textured
models, drawn at 640 x 480 from the world's camera height and field of view by TinyRenderer
and by the EGL plugin (the median of several frames after a warm-up frame each), next to the
same room empty.

    python furniture/bench_room.py [--frames N]      (from python_tools/)
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time

_TOOLS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if _TOOLS not in sys.path:
    sys.path.insert(0, _TOOLS)

import pybullet as p  # noqa: E402

import renderer  # noqa: E402
from furniture import library, load  # noqa: E402

W, H, HFOV, EYE_Z = 640, 480, 79.0, 0.88
# (category, x, y, yaw deg): along the walls of a 5 x 4 m room, the camera in the corner at
# (0.3, 0.3) looking at the far corner.
LAYOUT = [("bed", 3.9, 2.9, 0), ("sofa", 2.6, 0.5, 180), ("chair", 4.3, 0.8, -90),
          ("table", 2.6, 2.2, 0), ("plant", 4.5, 3.6, 0), ("cabinet", 1.2, 3.7, 0)]


def build(client, furnished=True):
    box = lambda half, pos, rgb: p.createMultiBody(  # noqa: E731
        0, p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client),
        p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[*rgb, 1], physicsClientId=client),
        pos, physicsClientId=client)
    box([2.5, 2.0, 0.01], [2.5, 2.0, -0.01], [0.7, 0.6, 0.5])
    for half, pos in (([2.5, 0.05, 1.25], [2.5, -0.05, 1.25]), ([2.5, 0.05, 1.25], [2.5, 4.05, 1.25]),
                      ([0.05, 2.0, 1.25], [-0.05, 2.0, 1.25]), ([0.05, 2.0, 1.25], [5.05, 2.0, 1.25])):
        box(half, pos, [0.85, 0.85, 0.8])
    placed = []
    for k, (cat, x, y, yaw) in enumerate(LAYOUT if furnished else []):
        e = textured_choice(cat, k)
        placed.append(load.load_model(client, e, x, y, math.radians(yaw)))
    return placed


def textured_choice(category, salt):
    pool = [e for e in library.entries(category) if any(part["texture"] for part in e["parts"])]
    if not pool:
        return library.choose(category, seed=0, salt=salt)
    pool.sort(key=lambda e: e["id"])
    return pool[salt % len(pool)]


def frame(client, gl):
    vfov = math.degrees(2.0 * math.atan(math.tan(math.radians(HFOV) / 2.0) * H / W))
    view = p.computeViewMatrix([0.3, 0.3001, EYE_Z], [1.3, 1.05, EYE_Z - 0.15], [0, 0, 1], physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(vfov, W / H, 0.05, 11.0, physicsClientId=client)
    t = time.perf_counter()
    p.getCameraImage(W, H, view, proj, lightDirection=[0.4, 0.6, 1.0],
                     renderer=p.ER_BULLET_HARDWARE_OPENGL if gl else p.ER_TINY_RENDERER, physicsClientId=client)
    return time.perf_counter() - t


def run(frames=5):
    out = {}
    for name, gl in (("tiny", False), ("egl", True)):
        client = p.connect(p.DIRECT)
        try:
            if gl:
                ok, detail = renderer.load_egl(client)
                if not ok:
                    out[name] = {"error": detail}
                    continue
            t = time.perf_counter()
            placed = build(client)
            load_s = time.perf_counter() - t
            with renderer.captured_c_output():
                frame(client, gl)
                times = [frame(client, gl) for _ in range(frames)]
            empty = p.connect(p.DIRECT)
            try:
                if gl:
                    renderer.load_egl(empty)
                build(empty, furnished=False)
                with renderer.captured_c_output():
                    frame(empty, gl)
                    bare = [frame(empty, gl) for _ in range(frames)]
            finally:
                renderer.disconnect_quietly(empty)
            out[name] = {"empty_room_median_s": round(statistics.median(bare), 4), "median_s": round(statistics.median(times), 4), "min_s": round(min(times), 4),
                         "load_s": round(load_s, 3), "models": [x.model_id for x in placed],
                         "triangles": sum(library.entry(x.model_id)["triangles"] for x in placed)}
        finally:
            renderer.disconnect_quietly(client)
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=5)
    print(json.dumps(run(ap.parse_args().frames), indent=1))
