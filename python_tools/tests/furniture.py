"""Real furniture models rendered in pybullet, for the NanoDet tests.

The models are Sweet Home 3D catalog OBJs (Debian's sweethome3d-furniture, Blend Swap CC-0 /
CC-BY): one is extracted from its .sh3f zip, split into its materials with trimesh (each part
drawn in its MTL diffuse colour), stood on a floor in front of a wall and shot with the
world's camera model (640 x 480, 79 degree HFOV, 0.88 m high) by TinyRenderer. Returns rgb,
depth (metres) and a segmentation where the object is OBJECT_ID, floor and wall WALL_ID.
"""

from __future__ import annotations

import math
import os
import zipfile

import numpy as np

CATALOG_DIR = "/usr/share/sweethome3d/furniture"
OBJECT_ID = 1
WALL_ID = 100
W, H, HFOV_DEG, EYE_M = 640, 480, 79.0, 0.88
NEAR, FAR = 0.1, 5.0

# name -> (catalog, folder in the zip, height in metres, yaw in degrees that shows its front)
MODELS = {
    "chair": ("BlendSwap-CC-0.sh3f", "blendswap-cc-0/chair", 0.9, -60.0),
    "couch": ("BlendSwap-CC-0.sh3f", "blendswap-cc-0/couch", 0.85, -60.0),
    "toilet": ("BlendSwap-CC-BY.sh3f", "blendswap-cc-by/modernToilet", 0.8, -60.0),
    "bed": ("BlendSwap-CC-0.sh3f", "blendswap-cc-0/bed1", 0.6, -60.0),
    "bench": ("BlendSwap-CC-0.sh3f", "blendswap-cc-0/bench", 0.45, -60.0),
    "plant": ("BlendSwap-CC-0.sh3f", "blendswap-cc-0/plant", 1.0, -60.0),
}


def available():
    return os.path.isdir(CATALOG_DIR)


def extract(name, cache_dir):
    """Path of the model's .obj, extracted under cache_dir."""
    catalog, folder, _, _ = MODELS[name]
    with zipfile.ZipFile(os.path.join(CATALOG_DIR, catalog)) as z:
        members = [m for m in z.namelist() if m.startswith(folder + "/")]
        z.extractall(cache_dir, members)
    obj = [m for m in members if m.endswith(".obj")][0]
    return os.path.join(cache_dir, obj)


def _parts(obj_path, height_m):
    """[(vertices z-up metres standing on z=0 centred at the origin, faces, rgba)]."""
    import trimesh

    scene = trimesh.load(obj_path, force="scene", process=False)
    parts = []
    for geom in scene.dump():
        v = np.asarray(geom.vertices, dtype=np.float64)
        v = np.stack([v[:, 0], -v[:, 2], v[:, 1]], axis=1)  # y up -> z up
        rgba = [0.6, 0.6, 0.6, 1.0]
        mat = getattr(geom.visual, "material", None)
        colour = getattr(mat, "diffuse", None)
        if colour is None:
            colour = getattr(mat, "main_color", None)
        if colour is not None:
            rgba = [float(c) / 255.0 for c in colour[:3]] + [1.0]
        parts.append((v, np.asarray(geom.faces, dtype=np.int64), rgba))
    allv = np.concatenate([p[0] for p in parts])
    lo, hi = allv.min(axis=0), allv.max(axis=0)
    scale = height_m / (hi[2] - lo[2])
    centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]])
    return [((v - centre) * scale, f, c) for v, f, c in parts]


def render(obj_path, name, distance_m=2.0, yaw_deg=None, wall_m=3.5, wall_rgb=(0.82, 0.8, 0.74), floor_rgb=(0.55, 0.45, 0.35)):
    """(rgb uint8 HxWx3, depth float32 m, seg int32) of the model `distance_m` in front of
    the camera (looking along +x), a wall `wall_m` away. With wall_m only the wall and
    floor are seen when name is None."""
    import pybullet as p

    client = p.connect(p.DIRECT)
    try:
        ids = []
        if name is not None:
            _, _, height, yaw0 = MODELS[name]
            yaw = math.radians(yaw0 if yaw_deg is None else yaw_deg)
            for v, f, rgba in _parts(obj_path, height):
                vis = p.createVisualShape(p.GEOM_MESH, vertices=v.tolist(), indices=f.reshape(-1).tolist(), rgbaColor=rgba, physicsClientId=client)
                ids.append(p.createMultiBody(0, -1, vis, [distance_m, 0, 0], p.getQuaternionFromEuler([0, 0, yaw]), physicsClientId=client))
        floor = p.createVisualShape(p.GEOM_BOX, halfExtents=[5, 5, 0.01], rgbaColor=list(floor_rgb) + [1], physicsClientId=client)
        floor_id = p.createMultiBody(0, -1, floor, [0, 0, -0.01], physicsClientId=client)
        wall = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.05, 5, 1.25], rgbaColor=list(wall_rgb) + [1], physicsClientId=client)
        wall_id = p.createMultiBody(0, -1, wall, [wall_m + 0.05, 0, 1.25], physicsClientId=client)
        view = p.computeViewMatrix([0, 0, EYE_M], [1, 0, EYE_M], [0, 0, 1])
        vfov = math.degrees(2 * math.atan(math.tan(math.radians(HFOV_DEG) / 2) * H / W))
        proj = p.computeProjectionMatrixFOV(vfov, W / H, NEAR, FAR)
        _, _, rgba, zbuf, seg = p.getCameraImage(W, H, view, proj, renderer=p.ER_TINY_RENDERER, lightDirection=[-1, -0.5, 2], physicsClientId=client)
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(H, W, 4)[:, :, :3].copy()
        z = np.asarray(zbuf, dtype=np.float64).reshape(H, W)
        depth = (FAR * NEAR / (FAR - (FAR - NEAR) * z)).astype(np.float32)
        depth = np.clip(depth, NEAR, FAR).astype(np.float32)
        raw = np.asarray(seg, dtype=np.int64).reshape(H, W)
        out = np.full((H, W), -1, dtype=np.int32)
        out[np.isin(raw, [floor_id, wall_id])] = WALL_ID
        out[np.isin(raw, ids)] = OBJECT_ID
        return rgb, depth, out
    finally:
        p.disconnect(client)
