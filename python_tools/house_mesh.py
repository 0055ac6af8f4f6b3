"""A built house (any scenario `world:` without a mesh, storeys and stairs included) exported as
a scene mesh (.glb), from the same boxes world.py builds: the ground storey's floors, the walls
of every storey, the slabs with their stairwells, the stair blocks, the railings and the box
and cylinder objects. The file is stored the way scans are (glTF, y up, one node with a PBR
material per box), so the mesh-scene importer (mesh_scene.py, `world.mesh`) can load a
generated house and the importer path is tested on one with stairs.

A library model or a mesh object has no box of its own here: an object with a `size` is
exported as that box, others are refused (a clear error), since the export must not invent
geometry the world does not have.

`python house_mesh.py SCENARIO.yaml OUT.glb` writes the scenario's house and prints the
`world.mesh` mapping (labels included) that opens it.
"""

from __future__ import annotations

import json
import sys

import numpy as np

from world_layout import parse_layout

# world.py's floor slab under a ground-storey room (its top is the floor, z = 0).
FLOOR_SLAB_M = 0.02
CYLINDER_SECTIONS = 24
# z-up (ours) -> y-up (the file): (x, y, z) -> (x, z, -y); mesh_scene.py inverts it.
Y_UP_FROM_OURS = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]], dtype=float)
STEP_RGB = (0.62, 0.55, 0.47)
RAILING_RGB = (0.35, 0.3, 0.26)


def _box(lo, hi):
    import trimesh

    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    mesh = trimesh.creation.box(extents=hi - lo)
    mesh.apply_translation((lo + hi) / 2.0)
    return mesh


def _object_mesh(obj):
    import trimesh

    if obj.kind == "cylinder":
        mesh = trimesh.creation.cylinder(radius=obj.radius, height=obj.height, sections=CYLINDER_SECTIONS)
        mesh.apply_translation((obj.x, obj.y, obj.z + obj.height / 2.0))
        return mesh
    size = obj.extents()
    if size is None:
        raise ValueError(
            f"house_mesh: world.objects[{obj.index}] ({obj.category}) is a {obj.kind} without a size; "
            "only boxes, cylinders and sized models export"
        )
    sx, sy, sz = size
    mesh = trimesh.creation.box(extents=(sx, sy, sz))
    rot = trimesh.transformations.rotation_matrix(obj.yaw_rad, (0, 0, 1))
    mesh.apply_transform(rot)
    mesh.apply_translation((obj.x, obj.y, obj.z + sz / 2.0))
    return mesh


def parts(layout):
    """(node name, mesh in our z-up frame, RGB 0..1, label or None) for every box of the
    house, in world.py's build order."""
    out = []
    for i, r in enumerate(layout.rooms):
        if r.storey == 0:
            out.append((f"floor_{i}", _box((r.x0, r.y0, r.z - FLOOR_SLAB_M), (r.x1, r.y1, r.z)), r.floor_color, None))
    for i, w in enumerate(layout.walls):
        mesh = _box((w.x0, w.y0, w.z), (w.x1, w.y1, w.z + layout.wall_height))
        out.append((f"wall_{i}", mesh, layout.wall_color, None))
    for i, s in enumerate(layout.solids):
        rgb = layout.rooms[s.room].floor_color if s.kind == "slab" else RAILING_RGB if s.kind == "railing" else STEP_RGB
        out.append((f"{s.kind}_{i}", _box((s.x0, s.y0, s.z0), (s.x1, s.y1, s.z1)), rgb, None))
    for obj in layout.objects:
        mesh = _object_mesh(obj)
        lo, hi = mesh.bounds
        label = {
            "category": obj.category,
            "at": [obj.x, obj.y],
            "z": float((lo[2] + hi[2]) / 2.0),
            "half_extents": [float(v) for v in (hi - lo) / 2.0],
        }
        out.append((f"object_{obj.index}", mesh, obj.color or (0.5, 0.5, 0.5), label))
    return out


def export(spec, path, data_dir=None):
    """Write the house of `spec` (a scenario `world:` dict) to `path` (.glb); returns
    {"triangles", "labels"}: labels as `world.mesh.labels` wants them (z: the centre's
    height above the ground floor)."""
    import pybullet_data
    import trimesh
    from trimesh.visual import TextureVisuals
    from trimesh.visual.material import PBRMaterial

    if isinstance(spec, dict) and spec.get("mesh") is not None:
        raise ValueError("house_mesh: world.mesh is already a mesh; export builds houses from rooms")
    layout = parse_layout(spec, data_dir or pybullet_data.getDataPath())
    scene = trimesh.Scene()
    labels, triangles = [], 0
    for name, mesh, rgb, label in parts(layout):
        mesh = mesh.copy()
        mesh.apply_transform(Y_UP_FROM_OURS)
        rgba = [int(round(c * 255)) for c in rgb] + [255]
        mesh.visual = TextureVisuals(material=PBRMaterial(name=name, baseColorFactor=rgba))
        scene.add_geometry(mesh, node_name=name, geom_name=name)
        triangles += len(mesh.faces)
        if label is not None:
            labels.append(label)
    scene.export(path)
    return {"triangles": triangles, "labels": labels}


def mesh_spec(path, labels, floor=0.0):
    """The `world.mesh` mapping that opens an exported house at the storey whose floor is at
    height `floor` (the labels' heights are measured from that floor)."""
    return {
        "file": path,
        "up": "y",
        "floor": float(floor),
        "labels": [dict(lb, z=lb["z"] - floor) for lb in labels],
    }


def main():
    import yaml

    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[-2].strip(), file=sys.stderr)
        return 2
    with open(sys.argv[1], encoding="utf-8") as f:
        world = yaml.safe_load(f)["world"]
    out = export(world, sys.argv[2])
    print(json.dumps({"triangles": out["triangles"], "mesh": mesh_spec(sys.argv[2], out["labels"])}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
