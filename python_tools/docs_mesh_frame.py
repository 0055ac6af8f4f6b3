"""The docs' frame of a textured scene mesh: a 5 x 4 m room written as a .glb whose floor,
walls and two cabinets carry the Sweet Home 3D catalog's JPEG textures (set-up fetches them
into .cache/textures), opened as a `world.mesh` scene and rendered from the agent's camera as
any observation is (TinyRenderer, so it matches CI machines without EGL).

`python docs_mesh_frame.py OUT.png` writes the frame and prints what it drew.
"""

from __future__ import annotations

import os
import sys
import tempfile

import cv2
import numpy as np

from glb_writer import Glb, box_faces, merge, quad
import surfaces

ROOM = (5.0, 4.0)
WALL_H, WALL_T = 2.5, 0.1
START = {"at": [0.6, 0.9], "yaw": 32.0}
# (texture file, metres one copy of the image covers): tiled into the image itself, so UVs
# stay in 0..1 whatever a renderer does with wrap modes.
FLOOR = ("woodenFloor.jpg", 1.0)
WALLS = ("wallBeigeTile.jpg", 1.25)
CABINETS = [("oldWoodenFloor.jpg", [3.6, 3.3, 0.0], [4.8, 3.85, 0.9]), ("marbleWall.jpg", [4.3, 0.6, 0.0], [4.85, 2.2, 0.75])]


def tiled_jpeg(name, repeat_u, repeat_v):
    path = os.path.join(surfaces.TEXTURES_DIR, "images", name)
    img = cv2.imread(path)
    if img is None:
        raise RuntimeError(f"{path}: texture missing (run `make textures`)")
    img = cv2.resize(img, (256, 256), interpolation=cv2.INTER_AREA)
    tiled = np.tile(img, (max(1, round(repeat_v)), max(1, round(repeat_u)), 1))
    ok, data = cv2.imencode(".jpg", tiled, [cv2.IMWRITE_JPEG_QUALITY, 90])
    if not ok:
        raise RuntimeError(f"cannot encode {name}")
    return data.tobytes()


def write_room(path):
    g = Glb()
    w, d = ROOM
    floor = g.material(image=g.image(tiled_jpeg(FLOOR[0], w / FLOOR[1], d / FLOOR[1]), "image/jpeg"))
    g.node("floor", [(quad([0, 0, 0], [w, 0, 0], [w, d, 0], [0, d, 0]), floor)])
    t = WALL_T
    for name, lo, hi, along in [("wall_s", [-t, -t, 0], [w + t, 0, WALL_H], w), ("wall_n", [-t, d, 0], [w + t, d + t, WALL_H], w),
                                ("wall_w", [-t, 0, 0], [0, d, WALL_H], d), ("wall_e", [w, 0, 0], [w + t, d, WALL_H], d)]:
        tex = g.material(image=g.image(tiled_jpeg(WALLS[0], along / WALLS[1], WALL_H / WALLS[1]), "image/jpeg"))
        g.node(name, [(merge(box_faces(lo, hi).values()), tex)])
    for i, (name, lo, hi) in enumerate(CABINETS):
        tex = g.material(image=g.image(tiled_jpeg(name, 1, 1), "image/jpeg"))
        g.node(f"cabinet_{i}", [(merge(box_faces(lo, hi).values()), tex)])
    g.write(path)
    return path


def render_frame(glb_path):
    from world import World

    spec = {"rooms": [], "mesh": {"file": glb_path, "up": "z", "floor": 0.0, "labels": []}}
    world = World(spec, dict(START), {"renderer": "tiny"})
    try:
        frame = world.render()
        rgb = np.frombuffer(frame["rgb"], np.uint8).reshape(frame["height"], frame["width"], -1)[:, :, :3]
        return rgb
    finally:
        world.close()


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        rgb = render_frame(write_room(os.path.join(tmp, "room.glb")))
    cv2.imwrite(argv[1], np.ascontiguousarray(rgb[:, :, ::-1]), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    print(f"{argv[1]}: {rgb.shape[1]}x{rgb.shape[0]} frame of a textured .glb room ({FLOOR[0]} floor, {WALLS[0]} walls)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
