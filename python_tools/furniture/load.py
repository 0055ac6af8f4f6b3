"""Put an indexed furniture model into a pybullet client.

One static multibody per model: the base carries the collision shape (the convex hull
computed at index time, never the render mesh) and the first visual part; every further
part (one per texture or colour) is a fixed link with its own visual shape and no collision.
Segmentation without the link flag shows the body id on every link, so the model is one
label. Each part's OBJ names its texture (map_Kd, a PNG) in its MTL; pybullet picks it up
for the visual shape, and both TinyRenderer and the EGL plugin draw it (no separate
`loadTexture` is needed: `getVisualShapeData` reports a texture id on every textured link).
"""

from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass

import pybullet as p

_TOOLS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if _TOOLS not in sys.path:
    sys.path.insert(0, _TOOLS)

from footprint import Rect  # noqa: E402


@dataclass(frozen=True)
class Loaded:
    """What a world needs of a placed model."""

    bodies: tuple  # body ids the segmentation shows for the model (label all of them)
    footprint: Rect  # the rotated bounding box on the floor (as world.py's _mesh returns)
    category: str | None  # our vocabulary category (None for an unmapped model)
    model_id: str
    size_m: tuple  # full extents [sx, sy, sz] it was scaled to (in its own frame)


def _abs(root, path):
    return path if os.path.isabs(path) else os.path.join(root, path)


def load_model(client, entry, x, y, yaw_rad, size=None):
    """Place `entry` (an index record from `library.entry`/`choose`, or a model id) with its
    footprint centred at (x, y), base on the floor, turned by `yaw_rad` counter-clockwise.
    `size` = full extents [sx, sy, sz] in metres in the model's frame (at yaw 0: width along
    x, depth along y, height along z), default the catalog's dimensions. Returns `Loaded`."""
    from furniture import library

    if isinstance(entry, str):
        entry = library.entry(entry)
    root = entry.get("root") or library.cache_dir()
    dims = [float(d) for d in entry["dimensions_m"]]
    if size is None:
        size = dims
    size = [float(s) for s in size]
    if len(size) != 3 or not all(math.isfinite(s) and s > 0 for s in size):
        raise ValueError(f"load_model {entry['id']}: size must be three positive extents [sx, sy, sz], got {size!r}")
    scale = [s / d if d > 0 else 1.0 for s, d in zip(size, dims)]
    parts = entry["parts"]
    col = p.createCollisionShape(p.GEOM_MESH, fileName=_abs(root, entry["hull"]), meshScale=scale, physicsClientId=client)
    visuals = [
        p.createVisualShape(p.GEOM_MESH, fileName=_abs(root, part["obj"]), meshScale=scale,
                            rgbaColor=part["rgba"], physicsClientId=client)
        for part in parts
    ]
    if col < 0 or min(visuals) < 0:
        raise ValueError(f"load_model {entry['id']}: pybullet could not load its meshes under {root}")
    n = len(parts) - 1
    quat = p.getQuaternionFromEuler([0.0, 0.0, float(yaw_rad)])
    body = p.createMultiBody(
        baseMass=0.0,
        baseCollisionShapeIndex=col,
        baseVisualShapeIndex=visuals[0],
        basePosition=[float(x), float(y), 0.0],
        baseOrientation=quat,
        linkMasses=[0.0] * n,
        linkCollisionShapeIndices=[-1] * n,
        linkVisualShapeIndices=visuals[1:],
        linkPositions=[[0.0, 0.0, 0.0]] * n,
        linkOrientations=[[0.0, 0.0, 0.0, 1.0]] * n,
        linkInertialFramePositions=[[0.0, 0.0, 0.0]] * n,
        linkInertialFrameOrientations=[[0.0, 0.0, 0.0, 1.0]] * n,
        linkParentIndices=[0] * n,
        linkJointTypes=[p.JOINT_FIXED] * n,
        linkJointAxis=[[0.0, 0.0, 1.0]] * n,
        physicsClientId=client,
    )
    return Loaded(
        bodies=(body,),
        footprint=Rect(float(x), float(y), size[0] / 2.0, size[1] / 2.0, float(yaw_rad)),
        category=entry.get("category"),
        model_id=entry["id"],
        size_m=tuple(size),
    )
