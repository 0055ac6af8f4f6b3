"""A scene mesh (.glb/.gltf/.obj/.ply: an MP3D or HM3D scan, any house mesh) as the world.

The scenario's `world.mesh` is `{file, up, floor, labels}`: `file` an absolute path, `up` the
file's up axis (`y` for glTF and habitat, `z` for MP3D's raw meshes), `floor` the height of the
episode's floor in our z-up frame (the mesh is lowered by it so the world's floor is z = 0, as
the camera height assumes), `labels` the goal objects of the episode file
(`{category, at: [x, y], z, half_extents?}`, z the centre's height above the floor).

Once per scene and label set (cached on disk, see `cache_root`):
  1. trimesh reads the file; every node's triangles go to our frame. A y-up file maps
     (x, y, z) -> (x, -z, y): the inverse of habitat's own rotation of its stage.
  2. The triangles of each label are cut out into a body of their own, so pybullet's
     segmentation names them for the detector: a node whose bounding box holds the label's
     centre and is object-sized is taken whole (a glTF node with all its primitives), else the triangles whose centroid lies in the
     label's box. The rest is grouped by base-colour texture (glTF `baseColorTexture` with
     TEXCOORD_0 UVs, PNG/JPEG, or Basis/KTX2 when a transcoder is installed; see
     `texture_status`), else by colour.
  3. Each group is written as an .obj (with an .mtl naming its texture, a .png with the
     material's base colour factor multiplied in) and loaded as a visual and a concave
     collision shape (both renderers read the texture from the .mtl). pybullet's OBJ loader
     takes one texture per file, so a labelled object whose triangles carry several textures
     is one body: the first texture's mesh its base visual, each further one a fixed link
     without collision (segmentation gives the links the body's id), and one collision mesh
     of all its triangles.
Once per floor: free space on a 5 cm grid. A cell is free when a downward ray from above the
camera first meets a surface within CLIMB_M of the floor, and no wall crosses it: horizontal
slices of the mesh between CLIMB_M and the top of the agent find the walls that vertical rays
run along (and start inside of). The agent's disk collides with the blocked cells, and
`gt_occupancy` reads the same grid, so what blocks the agent and what evaluation calls
occupied stay identical, as for the box worlds.
A scan with more than one floor (a stair to an upper floor; mesh_floors.py finds the floors from
its walkable surfaces) is not sliced at one height: the body moves over mesh_floors.Field (the
support within a climb of the feet, the body band clear), which also gives gt_walkable's layers
and the per-floor gt_occupancy. A scan with one floor keeps the path above unchanged.
"""

from __future__ import annotations

import hashlib
import io
import json
import math
import os
import tempfile

import cv2
import numpy as np
import pybullet as p

import gltf_textures
import mesh_floors
from gltf_textures import texture_status  # noqa: F401  (the scene's texture report, for import/doctor)

# trimesh is imported where a scene is read, so box worlds do not need it.

# Surfaces up to this far above (or below) the floor are walked over (habitat's navmesh
# "max climb" is 0.2 m).
CLIMB_M = 0.2
# The agent is obstructed up to this far above its camera.
HEAD_M = 0.1
# Spacing of the horizontal wall slices.
SLICE_STEP_M = 0.2
FREE_CELL_M = 0.05
# A node at most this large that holds a label's centre is that object.
MAX_OBJECT_NODE_M = 2.5
# Half size of a label's box when neither the file nor a node tells its extent.
DEFAULT_LABEL_HALF_M = 0.35
# pybullet's limit of rays per batch.
RAY_BATCH = 16000
# Colours are grouped at this resolution (0..1) so a scan with thousands of materials stays a
# few dozen bodies.
COLOR_STEP = 1.0 / 8.0
CACHE_ENV = "HARNESSVLN_MESH_CACHE"
CACHE_VERSION = 2
MESH_SUFFIXES = (".glb", ".gltf", ".obj", ".ply")
DEFAULT_RGB = (0.7, 0.7, 0.7)

# Our z-up frame from a y-up file: (x, y, z) -> (x, -z, y).
OURS_FROM_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def cache_root():
    """Where converted scenes are kept: $HARNESSVLN_MESH_CACHE, else a folder in the temp dir."""
    return os.environ.get(CACHE_ENV) or os.path.join(tempfile.gettempdir(), "harnessvln-mesh-cache")


def _number(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: expected a finite number, got {value!r}")
    return float(value)


def _vector(value, n, where):
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ValueError(f"{where}: expected {n} numbers, got {value!r}")
    return [_number(v, f"{where}[{i}]") for i, v in enumerate(value)]


def _parse(spec):
    mesh = spec.get("mesh")
    if not isinstance(mesh, dict):
        raise ValueError(f"world.mesh: expected a mapping, got {mesh!r}")
    path = mesh.get("file")
    if not isinstance(path, str) or not path:
        raise ValueError(f"world.mesh.file: expected a path, got {path!r}")
    if not os.path.isabs(path):
        raise ValueError(f"world.mesh.file: {path} must be absolute (the runner resolves it)")
    if not path.lower().endswith(MESH_SUFFIXES):
        raise ValueError(f"world.mesh.file: {path} is not one of {', '.join(MESH_SUFFIXES)}")
    if not os.path.isfile(path):
        raise ValueError(f"world.mesh.file: {path} does not exist")
    up = mesh.get("up", "y")
    if up not in ("y", "z"):
        raise ValueError(f"world.mesh.up: expected y or z, got {up!r}")
    floor = _number(mesh.get("floor", 0.0), "world.mesh.floor")
    labels = []
    for i, raw in enumerate(mesh.get("labels") or []):
        where = f"world.mesh.labels[{i}]"
        if not isinstance(raw, dict):
            raise ValueError(f"{where}: expected a mapping, got {raw!r}")
        category = raw.get("category")
        if not isinstance(category, str) or not category.strip():
            raise ValueError(f"{where}.category: expected a name, got {category!r}")
        half = raw.get("half_extents")
        labels.append(
            {
                "category": category,
                "at": _vector(raw.get("at"), 2, f"{where}.at"),
                "z": _number(raw.get("z", 0.0), f"{where}.z"),
                "half_extents": None if half is None else _vector(half, 3, f"{where}.half_extents"),
            }
        )
    return path, up, floor, labels


def _rgb_of(geometry):
    """A node's colour in 0..1: its vertex colours, else its material's base colour."""
    visual = geometry.visual
    try:
        if getattr(visual, "kind", None) in ("vertex", "face"):
            return tuple(float(c) / 255.0 for c in visual.main_color[:3])
        material = getattr(visual, "material", None)
        if material is not None:
            return tuple(float(c) / 255.0 for c in material.main_color[:3])
    except Exception:  # a colour is cosmetic; an odd material must not stop the scene
        pass
    return DEFAULT_RGB


def _is_gltf(path):
    return path.lower().endswith((".glb", ".gltf"))


def _load_scene(path):
    """The file as a trimesh Scene; a glTF file's materials renamed to their index first (see
    gltf_textures.tagged_scene_bytes) so each mesh can be matched to its texture."""
    import trimesh

    if not _is_gltf(path):
        return trimesh.load(path, force="scene", process=False)
    data, file_type = gltf_textures.tagged_scene_bytes(path)
    resolver = trimesh.resolvers.FilePathResolver(path)
    return trimesh.load(io.BytesIO(data), file_type=file_type, force="scene", process=False, resolver=resolver)


def _uv_of(geometry):
    """The mesh's TEXCOORD_0 per vertex (OBJ convention: v up from the image's bottom), or None."""
    uv = getattr(geometry.visual, "uv", None)
    if uv is None:
        return None
    uv = np.asarray(uv, dtype=np.float64)
    if uv.shape != (len(geometry.vertices), 2) or not np.all(np.isfinite(uv)):
        return None
    return uv


def _read_nodes(path, up):
    """[(name, vertices (our frame, not lowered), faces, rgb, uv or None, glTF material index
    or None, object)] of every mesh node of the file. `object` is the glTF node a primitive
    belongs to (trimesh makes each primitive of a multi-material mesh a child node of its
    own): a labelled object is cut out with all its primitives."""
    import trimesh

    try:
        scene = _load_scene(path)
    except Exception as err:
        raise ValueError(f"world.mesh.file: trimesh could not read {path}: {err}") from None
    nodes = []
    for node in scene.graph.nodes_geometry:
        transform, geometry_name = scene.graph[node]
        geometry = scene.geometry.get(geometry_name)
        if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
            continue  # point clouds, lines: nothing to see or collide with
        vertices = np.asarray(geometry.vertices, dtype=np.float64) @ transform[:3, :3].T + transform[:3, 3]
        if up == "y":
            vertices = vertices @ OURS_FROM_Y_UP.T
        faces = np.asarray(geometry.faces, dtype=np.int64)
        material = gltf_textures.material_index(geometry)
        obj = str(node)
        if geometry.metadata.get("from_gltf_primitive"):
            obj = str(scene.graph.transforms.parents.get(node, node))
        nodes.append((str(node), vertices, faces, _rgb_of(geometry), _uv_of(geometry), material, obj))
    if not nodes:
        raise ValueError(f"world.mesh.file: {path} holds no triangles")
    return nodes


def _quantise(rgb):
    return tuple(round(round(c / COLOR_STEP) * COLOR_STEP, 4) for c in rgb)


def _write_obj(path, vertices, faces, uv=None, texture=None):
    """An .obj of the faces; with `uv` and `texture` (a .png beside it) also an .mtl naming
    the texture."""
    used, inverse = np.unique(faces, return_inverse=True)
    local = inverse.reshape(faces.shape) + 1
    textured = uv is not None and texture is not None
    with open(path, "w") as f:
        if textured:
            mtl = os.path.splitext(path)[0] + ".mtl"
            with open(mtl, "w") as m:
                m.write(f"newmtl part\nKa 0 0 0\nKd 1 1 1\nKs 0 0 0\nmap_Kd {texture}\n")
            f.write(f"mtllib {os.path.basename(mtl)}\nusemtl part\n")
        f.write("".join(f"v {x:.5f} {y:.5f} {z:.5f}\n" for x, y, z in vertices[used]))
        if textured:
            f.write("".join(f"vt {s:.6f} {t:.6f}\n" for s, t in uv[used]))
            f.write("".join(f"f {a}/{a} {b}/{b} {c}/{c}\n" for a, b, c in local))
        else:
            f.write("".join(f"f {a} {b} {c}\n" for a, b, c in local))


def _label_box(label, floor):
    cx, cy = label["at"]
    cz = label["z"] + floor
    half = label["half_extents"] or [DEFAULT_LABEL_HALF_M] * 3
    return np.array([cx - half[0], cy - half[1], cz - half[2]]), np.array([cx + half[0], cy + half[1], cz + half[2]])


def _write_textures(path, out_dir, wanted):
    """{glTF material index: .png file in out_dir} of the `wanted` materials' base-colour
    textures that decode."""
    written = {}
    if not _is_gltf(path) or not wanted:
        return written
    try:
        for material, image in gltf_textures.material_textures(path, wanted):
            name = f"texture-{material:03d}.png"
            cv2.imwrite(os.path.join(out_dir, name), np.ascontiguousarray(image[:, :, ::-1]), [cv2.IMWRITE_PNG_COMPRESSION, 1])
            written[material] = name
    except Exception:  # textures are cosmetic: a scene whose images cannot be read is drawn in colour
        pass
    return written


def _convert(path, up, floor, labels, out_dir):
    """Write the scene's bodies (.obj, .mtl, .png) and meta.json into out_dir."""
    nodes = _read_nodes(path, up)
    textures = _write_textures(path, out_dir, {n[5] for n in nodes if n[5] is not None and n[4] is not None})
    vertices = np.concatenate([n[1] for n in nodes])
    offsets = np.cumsum([0] + [len(n[1]) for n in nodes])
    faces = np.concatenate([n[2] + offsets[k] for k, n in enumerate(nodes)])
    node_of_face = np.concatenate([np.full(len(n[2]), k) for k, n in enumerate(nodes)])
    uv = np.concatenate([n[4] if n[4] is not None else np.zeros((len(n[1]), 2)) for n in nodes])
    owner = np.full(len(faces), -1, dtype=np.int64)  # label index per face, -1 = scene

    # Label fitting works on objects (a glTF node with all its primitives).
    names = list(dict.fromkeys(n[6] for n in nodes))
    object_of_node = np.array([names.index(n[6]) for n in nodes], dtype=np.int64)
    object_of_face = object_of_node[node_of_face]
    boxes = []
    for k in range(len(names)):
        member = np.concatenate([n[1] for j, n in enumerate(nodes) if object_of_node[j] == k])
        boxes.append((np.min(member, axis=0), np.max(member, axis=0)))
    centroids = vertices[faces].mean(axis=1) if labels else None
    for i, label in enumerate(labels):
        centre = np.array([*label["at"], label["z"] + floor])
        if label["half_extents"] is None:
            fits = [
                k
                for k, (lo, hi) in enumerate(boxes)
                if np.all(lo <= centre) and np.all(centre <= hi) and np.max(hi - lo) <= MAX_OBJECT_NODE_M
            ]
            if fits:
                k = min(fits, key=lambda k: float(np.prod(np.maximum(boxes[k][1] - boxes[k][0], 1e-3))))
                owner[(object_of_face == k) & (owner < 0)] = i
                continue
        lo, hi = _label_box(label, floor)
        inside = np.all((centroids >= lo) & (centroids <= hi), axis=1)
        owner[inside & (owner < 0)] = i

    colours = [_quantise(n[3]) for n in nodes]
    # What a node is drawn with: ("texture", material) when its material's texture decoded and
    # it has UVs, else ("rgb", its quantised colour). Nodes of one look share a body.
    looks = [
        ("texture", n[5]) if n[5] in textures and n[4] is not None else ("rgb", colours[k]) for k, n in enumerate(nodes)
    ]
    distinct = sorted(set(looks))
    look_ids = np.array([distinct.index(look) for look in looks], dtype=np.int64)
    look_of_face = look_ids[node_of_face]

    counter = [0]

    def part(picked, look_id):
        kind, value = distinct[look_id]
        name = f"body-{counter[0]:03d}.obj"
        counter[0] += 1
        if kind == "texture":
            tex = textures[value]
            _write_obj(os.path.join(out_dir, name), vertices, faces[picked], uv=uv, texture=tex)
            return {"file": name, "texture": tex, "rgb": [1.0, 1.0, 1.0]}
        _write_obj(os.path.join(out_dir, name), vertices, faces[picked])
        return {"file": name, "texture": None, "rgb": list(value)}

    groups = []  # (label index or None, [face indices per look])
    scene_faces = np.nonzero(owner < 0)[0]
    for look_id in range(len(distinct)):
        picked = scene_faces[look_of_face[scene_faces] == look_id]
        if len(picked):
            groups.append((None, [(look_id, picked)]))
    for i in range(len(labels)):
        picked = np.nonzero(owner == i)[0]
        if len(picked):
            ids = np.unique(look_of_face[picked])
            groups.append((i, [(int(look_id), picked[look_of_face[picked] == look_id]) for look_id in ids]))
    chunks = []
    for label, looks_picked in groups:
        multi = len(looks_picked) > 1
        parts = [part(picked, look_id) for look_id, picked in looks_picked]
        picked = np.concatenate([picked for _, picked in looks_picked])
        collision = parts[0]["file"]
        if multi:  # one collision mesh of all the label's triangles
            collision = f"body-{counter[0]:03d}.obj"
            counter[0] += 1
            _write_obj(os.path.join(out_dir, collision), vertices, faces[picked])
        if label is None:
            rgb = parts[0]["rgb"]
        else:  # the label's colour: that of the node holding most of its triangles
            rgb = list(colours[int(np.bincount(node_of_face[picked]).argmax())])
        sub = vertices[np.unique(faces[picked])]
        chunks.append(
            {
                "file": collision,
                "parts": parts,
                "label": label,
                "rgb": rgb,
                "triangles": int(len(picked)),
                "min": np.min(sub, axis=0).tolist(),
                "max": np.max(sub, axis=0).tolist(),
            }
        )
    np.savez(os.path.join(out_dir, "triangles.npz"), vertices=vertices.astype(np.float32), faces=faces.astype(np.int32))
    meta = {
        "source": path,
        "triangles": int(len(faces)),
        "textures": len(textures),
        "bounds_min": np.min(vertices, axis=0).tolist(),
        "bounds_max": np.max(vertices, axis=0).tolist(),
        "chunks": chunks,
    }
    with open(os.path.join(out_dir, "meta.json"), "w") as f:
        json.dump(meta, f)
    return meta


def _cache_key(path, up, floor, labels):
    st = os.stat(path)
    # Labels are cut out in the unlowered frame, so the floor only matters through them.
    boxes = [[lab["category"], *np.concatenate(_label_box(lab, floor)).round(3).tolist(), lab["half_extents"] is None] for lab in labels]
    # Installing the Basis transcoder changes what the conversion draws.
    basis = gltf_textures.transcoder_available()
    text = json.dumps([CACHE_VERSION, os.path.realpath(path), st.st_size, st.st_mtime_ns, up, boxes, basis])
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def _converted(path, up, floor, labels):
    """(folder, meta) of the converted scene, converting it on first use."""
    root = cache_root()
    os.makedirs(root, exist_ok=True)
    folder = os.path.join(root, _cache_key(path, up, floor, labels))
    meta_path = os.path.join(folder, "meta.json")
    if not os.path.isfile(meta_path):
        # Convert into a private folder and rename it into place: workers converting the
        # same scene at once each finish theirs, and the first rename wins.
        tmp = tempfile.mkdtemp(prefix=".convert-", dir=root)
        try:
            _convert(path, up, floor, labels, tmp)
            try:
                os.rename(tmp, folder)
            except OSError:
                pass  # another worker's conversion is in place
        finally:
            if os.path.isdir(tmp):
                for name in os.listdir(tmp):
                    os.remove(os.path.join(tmp, name))
                os.rmdir(tmp)
    with open(meta_path) as f:
        return folder, json.load(f)


# Far enough to find what a blocked move touched (agent radius plus one sweep step).
CONTACT_SEARCH_M = 0.5


class FreeSpace:
    """The blocked cells of the floor as a footprint: the agent's disk collides with them and
    `footprint.rasterize` reads them (same interface as footprint.Rect)."""

    def __init__(self, blocked, origin, cell_m):
        self.blocked = blocked
        self.origin = (float(origin[0]), float(origin[1]))
        self.cell = float(cell_m)
        h, w = blocked.shape
        self.cx = self.origin[0] + w * self.cell / 2.0
        self.cy = self.origin[1] + h * self.cell / 2.0
        # Two cells beyond the grid so rasterize also marks the margin around it.
        self._half = (w * self.cell / 2.0 + 2 * self.cell, h * self.cell / 2.0 + 2 * self.cell)

    def world_half_extents(self):
        return self._half

    def _lookup(self, i, j):
        h, w = self.blocked.shape
        inside = (i >= 0) & (i < w) & (j >= 0) & (j < h)
        out = np.ones(np.shape(i), dtype=bool)  # off the grid is off the floor
        out[inside] = self.blocked[j[inside], i[inside]]
        return out

    def cells_overlap(self, x0, y0, x1, y1):
        """Blocked at each query cell's centre (exact when the grids coincide, as at 5 cm)."""
        i = np.floor(((x0 + x1) / 2.0 - self.origin[0]) / self.cell).astype(np.int64)
        j = np.floor(((y0 + y1) / 2.0 - self.origin[1]) / self.cell).astype(np.int64)
        return self._lookup(i, j)

    def _blocked_near(self, x, y, r):
        """Offsets (qx, qy) from (x, y) to the nearest point of each cell within r of it, and
        which of those cells are blocked."""
        c = self.cell
        i0, i1 = math.floor((x - r - self.origin[0]) / c), math.floor((x + r - self.origin[0]) / c)
        j0, j1 = math.floor((y - r - self.origin[1]) / c), math.floor((y + r - self.origin[1]) / c)
        ii, jj = np.meshgrid(np.arange(i0, i1 + 1), np.arange(j0, j1 + 1))
        cx0, cy0 = self.origin[0] + ii * c, self.origin[1] + jj * c
        qx = np.clip(x, cx0, cx0 + c) - x
        qy = np.clip(y, cy0, cy0 + c) - y
        return qx, qy, (qx * qx + qy * qy < r * r) & self._lookup(ii, jj)

    def disk_hits(self, x, y, r):
        return bool(np.any(self._blocked_near(x, y, r)[2]))

    def closest_point(self, x, y):
        """The nearest point of a blocked cell within CONTACT_SEARCH_M of (x, y) (a bump is
        always that close), else (x, y)."""
        qx, qy, hit = self._blocked_near(x, y, CONTACT_SEARCH_M)
        if not np.any(hit):
            return (x, y)
        d = np.where(hit, qx * qx + qy * qy, np.inf)
        k = np.unravel_index(int(np.argmin(d)), d.shape)
        return (float(x + qx[k]), float(y + qy[k]))


def _segment_cells(segments, origin, cell, shape):
    """Boolean grid of the cells the 2-D segments (K, 2, 2) pass through."""
    grid = np.zeros(shape, dtype=bool)
    if len(segments) == 0:
        return grid
    a, b = segments[:, 0, :], segments[:, 1, :]
    n = np.maximum(1, np.ceil(np.linalg.norm(b - a, axis=1) / (cell / 2.0)).astype(np.int64)) + 1
    seg = np.repeat(np.arange(len(segments)), n)
    t = np.concatenate([np.linspace(0.0, 1.0, k) for k in n])
    pts = a[seg] + (b[seg] - a[seg]) * t[:, None]
    i = np.floor((pts[:, 0] - origin[0]) / cell).astype(np.int64)
    j = np.floor((pts[:, 1] - origin[1]) / cell).astype(np.int64)
    ok = (i >= 0) & (i < shape[1]) & (j >= 0) & (j < shape[0])
    grid[j[ok], i[ok]] = True
    return grid


class MeshScene:
    """The layout of a mesh world: what World asks a layout (bounds, room_at) and builds."""

    def __init__(self, spec, sim, start):
        self.path, self.up, self.floor, self.labels = _parse(spec)
        self.sim = sim
        at = start.get("at") if isinstance(start, dict) else None
        self.start = _vector(at, 2, "agent.start.at") if at is not None else None
        self.folder, self.meta = _converted(self.path, self.up, self.floor, self.labels)
        lo, hi = self.meta["bounds_min"], self.meta["bounds_max"]
        self._bounds = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
        self.free = None
        # A scan whose walkable surfaces show more than one floor moves the body over them
        # (mesh_floors.Field, world.py's terrain path); one floor keeps the free-space slices.
        self.multi_storey = False
        self.field = None

    @property
    def triangles(self):
        return self.meta["triangles"]

    def bounds(self):
        return self._bounds

    def room_at(self, x, y):
        """Rooms are not annotated in a scan: every point over the mesh is "the scene"; the
        free-space test decides where the agent may be."""
        x0, y0, x1, y1 = self._bounds
        return "scene" if x0 <= x <= x1 and y0 <= y <= y1 else None

    def build(self, client):
        """Load the bodies and the free space; returns (labels, gt objects, obstacles)."""
        labels, gt = {}, []
        for chunk in self.meta["chunks"]:
            obj = os.path.join(self.folder, chunk["file"])
            try:
                # A textured part is drawn white times its texture (its .mtl names it).
                vis = [
                    p.createVisualShape(
                        p.GEOM_MESH,
                        fileName=os.path.join(self.folder, part["file"]),
                        rgbaColor=[*part["rgb"], 1.0],
                        physicsClientId=client,
                    )
                    for part in chunk["parts"]
                ]
                col = p.createCollisionShape(p.GEOM_MESH, fileName=obj, flags=p.GEOM_FORCE_CONCAVE_TRIMESH, physicsClientId=client)
            except p.error as err:
                raise ValueError(f"world.mesh.file: pybullet could not load the converted {obj}: {err}") from None
            # Further parts (a labelled object of several textures) are fixed links without
            # collision: segmentation gives their pixels the body's id.
            extra = len(vis) - 1
            body = p.createMultiBody(
                baseMass=0.0,
                baseCollisionShapeIndex=col,
                baseVisualShapeIndex=vis[0],
                basePosition=[0.0, 0.0, -self.floor],
                linkMasses=[0.0] * extra,
                linkCollisionShapeIndices=[-1] * extra,
                linkVisualShapeIndices=vis[1:],
                linkPositions=[[0.0, 0.0, 0.0]] * extra,
                linkOrientations=[[0.0, 0.0, 0.0, 1.0]] * extra,
                linkInertialFramePositions=[[0.0, 0.0, 0.0]] * extra,
                linkInertialFrameOrientations=[[0.0, 0.0, 0.0, 1.0]] * extra,
                linkParentIndices=[0] * extra,
                linkJointTypes=[p.JOINT_FIXED] * extra,
                linkJointAxis=[[0.0, 0.0, 1.0]] * extra,
                physicsClientId=client,
            )
            if chunk["label"] is not None:
                label = self.labels[chunk["label"]]
                labels[body] = label["category"]
                lo, hi = chunk["min"], chunk["max"]
                gt.append(
                    {
                        "id": body,
                        "category": label["category"],
                        "at": [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0],
                        "half_extents": [(hi[0] - lo[0]) / 2.0, (hi[1] - lo[1]) / 2.0],
                        "bottom": lo[2] - self.floor,
                    }
                )
        self.field = self._walkable_field()
        if len(self.field.floors) > 1:
            self.multi_storey = True
            for o in gt:  # an object stands on the highest floor below it
                bottom = o.pop("bottom")
                o["z"] = max([f for f in self.field.floors if f <= bottom + mesh_floors.FLOOR_BIN_M], default=self.field.floors[0])
            return labels, gt, []
        for o in gt:
            del o["bottom"]
        self.free = self._reachable(self._free_space(client))
        return labels, gt, [(self.free, "the scene mesh (an obstacle below the camera, or no floor)")]

    def terrain(self):
        """The body's terrain on a multi-floor scan (storey_world.terrain asks for it)."""
        return self.field

    def _triangles(self):
        with np.load(os.path.join(self.folder, "triangles.npz")) as saved:
            vertices = saved["vertices"].astype(np.float64)
            faces = saved["faces"].astype(np.int64)
        vertices[:, 2] -= self.floor
        return vertices, faces

    def _walkable_field(self):
        origin, width, height = self._grid()
        return mesh_floors.cached_field(self.folder, self._triangles, self.floor, origin, width, height, self.sim)

    def _grid(self):
        x0, y0, x1, y1 = self._bounds
        c = FREE_CELL_M
        # The grid of World.gt_occupancy at 5 cm: one cell of margin on each side.
        width = math.ceil((x1 - x0) / c - 1e-6) + 2
        height = math.ceil((y1 - y0) / c - 1e-6) + 2
        return (x0 - c, y0 - c), width, height

    def _free_space(self, client):
        top = float(self.sim["sensor_height_m"]) + HEAD_M
        key = hashlib.sha256(json.dumps([round(self.floor, 4), top, CLIMB_M, FREE_CELL_M]).encode()).hexdigest()[:16]
        path = os.path.join(self.folder, f"free-{key}.npz")
        origin, width, height = self._grid()
        if os.path.isfile(path):
            with np.load(path) as saved:
                blocked = saved["blocked"]
            if blocked.shape == (height, width):
                return FreeSpace(blocked, origin, FREE_CELL_M)
        blocked = self._ray_blocked(client, origin, width, height, top) | self._slice_blocked(origin, width, height, top)
        tmp = f"{path}.{os.getpid()}.tmp.npz"
        np.savez(tmp, blocked=blocked)
        os.replace(tmp, path)
        return FreeSpace(blocked, origin, FREE_CELL_M)

    def _reachable(self, free):
        """Only the free cells connected to the start: a scan's outside, the hollow inside of
        a solid wall (a vertical ray started in it meets its bottom face, which looks like
        floor) and pockets the agent cannot get to are not free space."""
        if self.start is None:
            return free
        open_cells = (~free.blocked).astype(np.uint8)
        h, w = open_cells.shape
        i = math.floor((self.start[0] - free.origin[0]) / free.cell)
        j = math.floor((self.start[1] - free.origin[1]) / free.cell)
        r = math.ceil(float(self.sim["agent_radius_m"]) / free.cell)
        seeds = [(j + dj, i + di) for dj in range(-r, r + 1) for di in range(-r, r + 1)]
        seeds = [(a, b) for a, b in seeds if 0 <= a < h and 0 <= b < w and open_cells[a, b]]
        if not seeds:
            return free  # the start is blocked; World reports the collision
        a, b = min(seeds, key=lambda s: (s[0] - j) ** 2 + (s[1] - i) ** 2)
        mask = np.zeros((h + 2, w + 2), dtype=np.uint8)
        cv2.floodFill(open_cells, mask, (int(b), int(a)), 2, flags=4)
        return FreeSpace(open_cells != 2, free.origin, free.cell)

    def _ray_blocked(self, client, origin, width, height, top):
        """A downward ray per cell centre: blocked unless it first meets the floor."""
        c = FREE_CELL_M
        xs = origin[0] + (np.arange(width) + 0.5) * c
        ys = origin[1] + (np.arange(height) + 0.5) * c
        gx, gy = np.meshgrid(xs, ys)
        n = gx.size
        bottom = -3.0 * CLIMB_M
        starts = np.column_stack([gx.ravel(), gy.ravel(), np.full(n, top)])
        ends = starts.copy()
        ends[:, 2] = bottom
        hit_z = np.full(n, np.nan)
        for k in range(0, n, RAY_BATCH):
            hits = p.rayTestBatch(starts[k : k + RAY_BATCH].tolist(), ends[k : k + RAY_BATCH].tolist(), physicsClientId=client)
            for m, hit in enumerate(hits):
                if hit[0] >= 0:
                    hit_z[k + m] = top + (bottom - top) * hit[2]
        floor_hit = np.abs(hit_z) <= CLIMB_M  # NaN (no hit) compares False
        return ~floor_hit.reshape(height, width)

    def _slice_blocked(self, origin, width, height, top):
        """Cells crossed by the mesh at heights between CLIMB_M and `top` (walls)."""
        import trimesh

        with np.load(os.path.join(self.folder, "triangles.npz")) as saved:
            vertices = saved["vertices"].astype(np.float64)
            faces = saved["faces"].astype(np.int64)
        vertices[:, 2] -= self.floor
        z = vertices[faces][:, :, 2]
        band = (z.max(axis=1) >= CLIMB_M) & (z.min(axis=1) <= top)
        grid = np.zeros((height, width), dtype=bool)
        if not band.any():
            return grid
        mesh = trimesh.Trimesh(vertices, faces[band], process=False)
        heights = np.arange(CLIMB_M + SLICE_STEP_M / 2.0, top, SLICE_STEP_M)
        for h in [*heights, top - 0.01]:
            segments = trimesh.intersections.mesh_plane(mesh, plane_normal=[0, 0, 1], plane_origin=[0, 0, h])
            grid |= _segment_cells(np.asarray(segments)[:, :, :2], origin, FREE_CELL_M, grid.shape)
        return grid
