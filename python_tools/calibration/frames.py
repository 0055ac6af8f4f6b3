"""Observation views of a suite's worlds, sampled deterministically and rendered.

Per house (the episodes of a house share one world) the episode start views, and per object
`frames_per_object` free poses in the object's room at distance bins 0.5-1.5, 1.5-3, 3-5 m
facing it with a small heading jitter. A frame keeps seg and depth (compressed) and the
camera pose, so the sensor model can be run on it again later with any profile; NanoDet's
raw detections of the RGB are taken once when the frame is rendered (see measure.py).
"""

from __future__ import annotations

import glob
import hashlib
import json
import math
import os
import zlib

import numpy as np
import yaml

DISTANCE_BINS_M = ((0.5, 1.5), (1.5, 3.0), (3.0, 5.0))
HEADING_JITTER_DEG = 8.0
POSE_TRIES = 24
# Keep the camera this far inside a room's walls.
ROOM_MARGIN_M = 0.3


def _u(*key):
    d = hashlib.blake2b(repr(key).encode(), digest_size=8).digest()
    return int.from_bytes(d, "little") / 2.0**64


def scenario_files(suite):
    """Scenario YAML files of a suite: a folder (every *.yaml but suite.yaml) or a suite.yaml
    (its episodes' files)."""
    if os.path.isdir(suite):
        files = sorted(f for f in glob.glob(os.path.join(suite, "*.yaml")) if os.path.basename(f) != "suite.yaml")
    else:
        with open(suite, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
        base = os.path.dirname(os.path.abspath(suite))
        if isinstance(doc, dict) and "episodes" in doc:
            files = [os.path.join(base, e["file"]) for e in doc["episodes"]]
        else:
            files = [suite]
    if not files:
        raise ValueError(f"bench detector: no scenario files in {suite}")
    return files


def houses(suite):
    """[(world dict, [start dicts], name)] of the suite, one entry per distinct world, the world
    furnished with library models (`furniture: library`, drawn by the scenario seed)."""
    out, index = [], {}
    for path in scenario_files(suite):
        with open(path, encoding="utf-8") as f:
            sc = yaml.safe_load(f)
        world = dict(sc["world"])
        if world.get("mesh") is not None:
            continue  # scans carry their own look; the library furnishes generated houses
        world["furniture"] = "library"
        world["furniture_seed"] = int(sc.get("seed", 0) or 0)
        key = json.dumps(world, sort_keys=True)
        start = sc["agent"]["start"]
        if key not in index:
            index[key] = len(out)
            out.append((world, [], sc.get("name", os.path.basename(path))))
        starts = out[index[key]][1]
        if start not in starts:
            starts.append(start)
    return out


class Frame:
    """One rendered view: seg and depth (zlib), size, camera pose, labels, the house index,
    NanoDet's raw detections (filled by measure.py)."""

    __slots__ = ("house", "kind", "width", "height", "pose", "labels", "_seg", "_depth", "raw", "target")

    def __init__(self, house, kind, frame, pose, labels, target=None):
        self.house, self.kind, self.pose, self.labels, self.target = house, kind, pose, labels, target
        self.width, self.height = frame["width"], frame["height"]
        self._seg = zlib.compress(frame["seg"], 1)
        self._depth = zlib.compress(frame["depth"], 1)
        self.raw = None

    def seg(self):
        return np.frombuffer(zlib.decompress(self._seg), "<i4").reshape(self.height, self.width)

    def depth_bytes(self):
        return zlib.decompress(self._depth)

    def depth(self):
        return np.frombuffer(self.depth_bytes(), "<f4").reshape(self.height, self.width)


def _room_of(world, x, y):
    for room in world.get("rooms") or []:
        (x0, y0), (x1, y1) = room["min"], room["max"]
        if x0 <= x <= x1 and y0 <= y <= y1:
            return room
    return None


def view_poses(world, objects, house, frames_per_object):
    """[(x, y, yaw_deg, object id, bin)] candidate poses per object, in a fixed order; the
    caller keeps the first free one of each (object, k)."""
    plans = []
    for i, obj in enumerate(objects):
        room = _room_of(world, *obj["at"])
        if room is None:
            continue
        (rx0, ry0), (rx1, ry1) = room["min"], room["max"]
        for k in range(frames_per_object):
            b = (i + k + house) % len(DISTANCE_BINS_M)
            lo, hi = DISTANCE_BINS_M[b]
            cands = []
            for t in range(POSE_TRIES):
                # Past the object's half extent, so the distance is to what the camera sees.
                reach = max(obj["half_extents"]) * 0.5
                d = lo + (hi - lo) * _u("dist", house, obj["id"], k, t) + reach
                th = 2.0 * math.pi * _u("bearing", house, obj["id"], k, t)
                x, y = obj["at"][0] + d * math.cos(th), obj["at"][1] + d * math.sin(th)
                if not (rx0 + ROOM_MARGIN_M <= x <= rx1 - ROOM_MARGIN_M and ry0 + ROOM_MARGIN_M <= y <= ry1 - ROOM_MARGIN_M):
                    continue
                yaw = math.degrees(math.atan2(obj["at"][1] - y, obj["at"][0] - x))
                yaw += HEADING_JITTER_DEG * (2.0 * _u("jitter", house, obj["id"], k, t) - 1.0)
                cands.append((x, y, yaw))
            plans.append((obj["id"], b, cands))
    return plans


def render_suite(suite, frames_per_object=1, on_frame=None, progress=None, skipped=None):
    """Render the suite's views; on_frame(frame, rgb array) is called on each (NanoDet runs
    there); returns [Frame]. progress(done, house, houses) is called per frame. With a list
    `skipped`, a house whose world fails to open is appended there instead of raising."""
    import world as world_mod

    out = []
    hs = houses(suite)
    # Total is known only per house; estimate from the object count of each house.
    for h, (world, starts, name) in enumerate(hs):
        try:
            w, gt = world_mod.open_world(world, starts[0], {})
        except Exception as err:  # a house the world cannot build is left out, and said so
            if skipped is None:
                raise
            skipped.append(f"{name}: {type(err).__name__}: {err}")
            continue
        try:
            labels = w.labels()
            objects = gt.gt_objects()
            jobs = [("start", (float(s["at"][0]), float(s["at"][1]), float(s.get("yaw", 0.0))), None) for s in starts]
            for oid, b, cands in view_poses(world, objects, h, frames_per_object):
                for x, y, yaw in cands:
                    if w.place_agent(x, y, yaw) is None:
                        jobs.append((f"bin{b}", (x, y, yaw), oid))
                        break
            for kind, (x, y, yaw), oid in jobs:
                if w.place_agent(x, y, yaw) is not None:
                    continue
                frame = w.render()
                s = w.sim
                pose = [x + world_mod.EYE_NUDGE_M[0], y + world_mod.EYE_NUDGE_M[1], float(s["sensor_height_m"]), math.radians(world_mod._wrap_deg(yaw))]
                f = Frame(h, kind, frame, pose, labels, oid)
                if on_frame is not None:
                    rgb = np.frombuffer(frame["rgb"], np.uint8).reshape(frame["height"], frame["width"], 3)
                    on_frame(f, rgb)
                out.append(f)
                if progress is not None:
                    progress(len(out), h, len(hs))
        finally:
            w.close()
    return out
