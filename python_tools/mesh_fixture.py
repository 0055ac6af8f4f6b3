"""A small four-room house as a scene mesh (.glb), for tests and the render benchmark.

It is built the way scans are stored: one glTF file, y up (the habitat frame), every wall,
floor and piece of furniture a mesh node with a PBR material, the floor raised off the file's
origin (scans never sit at 0). Layout in our frame (z up, metres, floor top at z = 0):

    bedroom [0,5]x[5,9]    | bathroom [5,10]x[5,9]
    -----door x 2..3-------+------door x 7.5..8.5----
    living room [0,6]x[0,5] | kitchen [6,10]x[0,5]     (door x = 6, y 2..3)

bedroom/bathroom share x = 5 with a door at y 6.5..7.5.

`python mesh_fixture.py OUT.glb [--triangles N]` writes it; with N the surfaces are
tessellated until the scene has about N triangles (the render benchmark's 100k / 1M scenes).
"""

from __future__ import annotations

import argparse
import math

import numpy as np
import trimesh
from trimesh.visual import TextureVisuals
from trimesh.visual.material import PBRMaterial

# Height of the floor's top in the file (metres along the file's up axis).
FLOOR_ELEVATION_M = 0.3
WALL_HEIGHT_M = 2.5
WALL_M = 0.1
SIZE_M = (10.0, 9.0)

# Wall segments (x0, y0, x1, y1) on their centre lines, door gaps left out.
WALLS = [
    (0.0, 0.0, 10.0, 0.0),
    (0.0, 9.0, 10.0, 9.0),
    (0.0, 0.0, 0.0, 9.0),
    (10.0, 0.0, 10.0, 9.0),
    (6.0, 0.0, 6.0, 2.0),
    (6.0, 3.0, 6.0, 5.0),
    (0.0, 5.0, 2.0, 5.0),
    (3.0, 5.0, 7.5, 5.0),
    (8.5, 5.0, 10.0, 5.0),
    (5.0, 5.0, 5.0, 6.5),
    (5.0, 7.5, 5.0, 9.0),
]

# name -> (category or None, shape, centre [x, y], size (sx, sy, sz) or (radius, height),
# base height above the floor, RGB 0..255). Categories are HM3D ObjectNav's.
OBJECTS = {
    "sofa_0": ("sofa", "box", (2.0, 0.8), (2.0, 0.9, 0.8), 0.0, (120, 60, 160)),
    "chair_0": ("chair", "box", (8.0, 1.5), (0.5, 0.5, 0.9), 0.0, (150, 80, 30)),
    "chair_1": ("chair", "box", (8.6, 3.8), (0.5, 0.5, 0.9), 0.0, (150, 80, 30)),
    "table_0": (None, "box", (8.2, 2.6), (1.2, 0.8, 0.75), 0.0, (190, 160, 110)),
    "cabinet_0": (None, "box", (0.35, 3.5), (0.5, 1.2, 0.5), 0.0, (90, 70, 50)),
    "tv_0": ("tv_monitor", "box", (0.35, 3.5), (0.1, 1.0, 0.6), 0.5, (20, 20, 25)),
    "bed_0": ("bed", "box", (2.0, 7.5), (2.0, 1.6, 0.6), 0.0, (200, 200, 230)),
    "toilet_0": ("toilet", "box", (9.4, 8.4), (0.45, 0.6, 0.45), 0.0, (240, 240, 240)),
    "plant_0": ("plant", "cylinder", (5.5, 4.4), (0.2, 0.9), 0.0, (40, 150, 50)),
}

FLOOR_RGB = (150, 120, 90)
WALL_RGB = (215, 215, 205)
CEILING_RGB = (235, 235, 235)

# z-up (ours) -> y-up (the file): (x, y, z) -> (x, z, -y).
Y_UP_FROM_OURS = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]], dtype=float)


def _box(size, centre):
    mesh = trimesh.creation.box(extents=size)
    mesh.apply_translation(centre)
    return mesh


def _parts():
    """(node name, mesh in our frame with the floor top at z = 0, RGB)."""
    sx, sy = SIZE_M
    parts = [
        ("floor", _box((sx + WALL_M, sy + WALL_M, 0.05), (sx / 2, sy / 2, -0.025)), FLOOR_RGB),
        ("ceiling", _box((sx + WALL_M, sy + WALL_M, 0.05), (sx / 2, sy / 2, WALL_HEIGHT_M + 0.025)), CEILING_RGB),
    ]
    for i, (x0, y0, x1, y1) in enumerate(WALLS):
        size = (abs(x1 - x0) + WALL_M, abs(y1 - y0) + WALL_M, WALL_HEIGHT_M)
        parts.append((f"wall_{i}", _box(size, ((x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT_M / 2)), WALL_RGB))
    for name, (_, shape, (x, y), size, base, rgb) in OBJECTS.items():
        if shape == "box":
            mesh = _box(size, (x, y, base + size[2] / 2))
        else:
            radius, height = size
            mesh = trimesh.creation.cylinder(radius=radius, height=height, sections=24)
            mesh.apply_translation((x, y, base + height / 2))
        parts.append((name, mesh, rgb))
    return parts


def labelled_objects():
    """[(node name, category, centre [x, y, z above the floor])] of the goal objects."""
    out = []
    for name, (category, shape, (x, y), size, base, _) in OBJECTS.items():
        if category is None:
            continue
        height = size[2] if shape == "box" else size[1]
        out.append((name, category, [x, y, base + height / 2]))
    return out


def scenario_labels():
    """The goal objects as `world.mesh.labels` entries (category, centre, height)."""
    return [{"category": c, "id": name, "at": [x, y], "z": z} for name, c, (x, y, z) in labelled_objects()]


def _tessellate(parts, triangles):
    """Split every surface into small triangles until the scene has about `triangles`."""
    area = sum(mesh.area for _, mesh, _ in parts)
    # A right triangle with legs e has area e^2 / 2; subdivide_to_size lands below that, so
    # the edge is calibrated on the result, keeping the largest split that stays under.
    edge = math.sqrt(2.0 * area / max(triangles, 1))
    out = list(parts)
    for _ in range(6):
        trial = []
        for name, mesh, rgb in parts:
            v, f = trimesh.remesh.subdivide_to_size(mesh.vertices, mesh.faces, max_edge=edge, max_iter=30)
            trial.append((name, trimesh.Trimesh(v, f, process=False), rgb))
        count = sum(len(m.faces) for _, m, _ in trial)
        if count <= triangles:
            out = trial
            if count >= 0.5 * triangles:
                break
        edge *= math.sqrt(count / triangles) * (1.1 if count > triangles else 0.9)
    count = sum(len(m.faces) for _, m, _ in out)
    # Edge halving moves in steps of 4x; top up by splitting the smallest parts once more
    # (each split makes a part's triangle count 4x) while that stays within 10 % of the aim.
    order = sorted(range(len(out)), key=lambda k: len(out[k][1].faces))
    for k in order:
        name, mesh, rgb = out[k]
        while count + 3 * len(mesh.faces) <= 1.1 * triangles:
            count += 3 * len(mesh.faces)
            v, f = trimesh.remesh.subdivide(mesh.vertices, mesh.faces)
            mesh = trimesh.Trimesh(v, f, process=False)
        out[k] = (name, mesh, rgb)
    return out


def build(path, triangles=0, up="y"):
    """Write the house to `path` (.glb, or .obj for a single mesh) with the file's up axis
    `up` (y as glTF and habitat, z as MP3D); returns its triangle count."""
    parts = _parts()
    if triangles:
        parts = _tessellate(parts, triangles)
    scene = trimesh.Scene()
    lift = np.eye(4)
    lift[1 if up == "y" else 2, 3] = FLOOR_ELEVATION_M  # along the file's up axis
    to_file = lift @ (Y_UP_FROM_OURS if up == "y" else np.eye(4))
    for name, mesh, rgb in parts:
        mesh = mesh.copy()
        mesh.apply_transform(to_file)
        mesh.visual = TextureVisuals(material=PBRMaterial(name=name, baseColorFactor=[*rgb, 255]))
        scene.add_geometry(mesh, node_name=name, geom_name=name)
    scene.export(path)
    return sum(len(m.faces) for _, m, _ in parts)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--triangles", type=int, default=0)
    parser.add_argument("--up", choices=("y", "z"), default="y")
    args = parser.parse_args()
    print(build(args.out, args.triangles, args.up))


if __name__ == "__main__":
    main()
