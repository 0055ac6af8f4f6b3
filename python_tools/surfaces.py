"""Textured floors and walls for the pybullet test world.

`build_surfaces(client, layout, seed=0)` creates, in pybullet client `client`, one static
visual body per room floor and one per wall segment of a `world_layout.Layout`, in the same
order and with the same geometry as World._build's plain boxes (floors first, room order; then
walls, `layout.walls` order), so the bodies created after them (the objects) keep their ids.
Each body is an OBJ mesh written into a cache folder, textured with a JPEG of Sweet Home 3D's
default textures catalog (`make textures` puts it in .cache/textures) through
pybullet.loadTexture + changeVisualShape, with TILED texture coordinates: u, v are world
metres divided by the real size one image covers (the catalog's width/height), so a 5 m
floor repeats a 42.5 cm parquet tile about 12 times instead of stretching one image. Texture
coordinates are measured from the layout's lower corner, so neighbouring rooms and wall
segments continue one another's pattern. The bodies have no collision shape (the world's
collision is footprint-based) and no label: in segmentation they are structure, like the
boxes they replace.

Floor textures are chosen by room type (wood for living rooms, bedrooms, offices, hallways and
unknown types; tiles for kitchens and bathrooms), one light wall texture per house, all
deterministic in `seed`. `light_settings()` gives the getCameraImage lighting kwargs that
shade furniture under both renderers. `status()` says whether the textures are installed;
`attribution()` gives the lines to credit them with.
"""

from __future__ import annotations

import hashlib
import json
import os
import random

import pybullet as p

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
# Where `make textures` puts the catalog (override with HARNESSVLN_TEXTURES).
TEXTURES_DIR = os.environ.get("HARNESSVLN_TEXTURES", os.path.join(REPO, ".cache", "textures"))
# Where the per-surface OBJ files go (content-addressed, so worlds can share them).
MESH_CACHE_DIR = os.environ.get("HARNESSVLN_SURFACE_CACHE", os.path.join(REPO, ".cache", "surfaces"))
FIX = "run `make textures` (downloads the Debian package sweethome3d with apt-get download and unpacks its textures into .cache/textures)"

# Candidate textures (catalog ids) by surface. Wood: parquet; tiles: light floor tiles;
# walls: light plaster, tiles or bricks.
WOOD = ("eTeks#woodenFloor", "eTeks#oldWoodenFloor")
KITCHEN_TILES = ("eTeks#greyTile", "eTeks#beigeTile", "eTeks#blackAndWhiteTiles")
BATHROOM_TILES = ("eTeks#lightBlueTile", "eTeks#greyTile", "eTeks#beigeTile")
WALLS = ("eTeks#roughcast", "eTeks#wallBeigeTile", "eTeks#smallWhiteBricks")
FLOOR_CHOICES = {
    "living_room": WOOD,
    "bedroom": WOOD,
    "office": WOOD,
    "hallway": WOOD,
    "dining_room": WOOD,
    "kitchen": KITCHEN_TILES,
    "bathroom": BATHROOM_TILES,
}

# TinyRenderer samples textures at the nearest texel without mipmaps, so a catalog JPEG
# (256 px for a 20 cm roughcast tile: 0.8 mm texels) aliases into noise a metre away, while
# EGL filters it. Each texture is therefore reduced (area average) to about this texel size,
# the footprint of a 640 px, 79 deg camera's pixel 1.5-2 m away; a power of two per side, and
# never enlarged. Both renderers then show the same, calm pattern.
TEXEL_M = 0.004
MIN_TEXTURE_PX = 16

_index_cache = {}


def _load_index(textures_dir=None):
    d = textures_dir or TEXTURES_DIR
    path = os.path.join(d, "index.json")
    try:
        mtime = os.path.getmtime(path)
    except OSError:
        return None
    key = (path, mtime)
    if key not in _index_cache:
        with open(path, encoding="utf-8") as f:
            index = json.load(f)
        index["by_id"] = {t["id"]: t for t in index["textures"]}
        index["dir"] = d
        _index_cache.clear()
        _index_cache[key] = index
    return _index_cache[key]


def _needed():
    return sorted({*WOOD, *KITCHEN_TILES, *BATHROOM_TILES, *WALLS})


def status(textures_dir=None):
    """{ready, detail, fix}: whether every texture build_surfaces may use is installed."""
    d = textures_dir or TEXTURES_DIR
    try:
        index = _load_index(d)
    except (OSError, ValueError) as err:
        return {"ready": False, "detail": f"{d}/index.json is unreadable: {err}", "fix": FIX}
    if index is None:
        return {"ready": False, "detail": f"no texture index at {d}/index.json", "fix": FIX}
    missing = [t for t in _needed() if t not in index["by_id"] or not os.path.isfile(os.path.join(d, index["by_id"][t]["file"]))]
    if missing:
        return {"ready": False, "detail": f"{d} lacks {', '.join(missing)}", "fix": FIX}
    return {
        "ready": True,
        "detail": f"{len(index['textures'])} textures of {index.get('catalog', 'the catalog')} in {d} ({index.get('licence', '')})",
        "fix": "",
    }


def attribution(textures_dir=None):
    """Lines crediting the textures (empty when they are not installed)."""
    index = _load_index(textures_dir)
    if index is None:
        return []
    used = [index["by_id"][t] for t in _needed() if t in index["by_id"]]
    lines = [
        f"Floor and wall textures: {index.get('catalog', '')} of Sweet Home 3D ({index.get('provider', '')}), "
        f"licence: {index.get('licence', '')}",
        "Taken from the Debian package sweethome3d (" + (index.get("debian_copyright") or "").replace("\n", "; ") + ")",
    ]
    lines += [f"  {t['name']} ({t['id']}) by {t['creator']}" for t in used]
    return lines


def light_settings():
    """getCameraImage lighting kwargs for both renderers.

    What each renderer honours (measured with pybullet 3.2.7, Mesa llvmpipe): TinyRenderer
    uses all of lightDirection, lightColor, lightDistance, shadow and the ambient / diffuse /
    specular coefficients (its defaults are 0.6 / 0.35 / 0.05); the EGL plugin uses
    lightDirection only (its shading model is fixed; colour, distance, shadow and the
    coefficients change nothing). So: keep world.py's light direction (high, from +x +y, fixed
    in the world, so the faces of furniture differ by orientation), give TinyRenderer a little
    more diffuse and no specular, which both separates the faces of furniture more
    (face-to-face contrast 0.15 vs 0.13 with the defaults; EGL's fixed model gives 0.08) and
    brings its RGB closest to EGL's (mean |difference| 16 vs 18.5 levels over 7 views of a val
    house); and no shadow map: EGL ignores it (the renderers would disagree on every shadowed
    pixel) and it costs TinyRenderer about 45% more time per 640x480 frame. Depth and
    segmentation, which renderer.agreement compares, do not depend on any of these.
    """
    return {
        "lightDirection": [0.4, 0.6, 1.0],
        "lightColor": [1.0, 1.0, 1.0],
        "lightDistance": 10.0,
        "shadow": 0,
        "lightAmbientCoeff": 0.6,
        "lightDiffuseCoeff": 0.45,
        "lightSpecularCoeff": 0.0,
    }


# ---- choices ------------------------------------------------------------------------------


def choose(layout, seed=0):
    """(floor texture id per room, wall texture id): deterministic in `seed` and the rooms'
    types; a house keeps one wood and one tile per room type family, so its rooms match."""
    rng = random.Random(f"surfaces:{seed}")
    wall = rng.choice(WALLS)
    family = {}
    floors = []
    for room in layout.rooms:
        options = FLOOR_CHOICES.get(room.type, WOOD)
        if options not in family:
            family[options] = rng.choice(options)
        floors.append(family[options])
    return floors, wall


# ---- geometry -----------------------------------------------------------------------------


def _obj_text(quads):
    """OBJ of quads: each (4 corners [x,y,z] counter-clockwise seen from outside, 4 uvs,
    normal)."""
    v, vt, vn, f = [], [], [], []
    for corners, uvs, normal in quads:
        base = len(v)
        nb = len(vn) + 1
        vn.append("vn %.6f %.6f %.6f" % tuple(normal))
        for (x, y, z), (u, w) in zip(corners, uvs):
            v.append("v %.6f %.6f %.6f" % (x, y, z))
            vt.append("vt %.6f %.6f" % (u, w))
        a, b, c, d = (base + i + 1 for i in range(4))
        f.append(f"f {a}/{a}/{nb} {b}/{b}/{nb} {c}/{c}/{nb}")
        f.append(f"f {a}/{a}/{nb} {c}/{c}/{nb} {d}/{d}/{nb}")
    return "\n".join(["# harnessvln surfaces.py", *v, *vt, *vn, *f, ""])


def floor_quads(room, tile, origin, pieces=None):
    """The room's floor at its storey's height: one quad, or one per (x0, y0, x1, y1) of
    `pieces` (an upper storey's floor is its slab, the stairwell cut out)."""
    (tw, th), (ox, oy) = tile, origin
    z = getattr(room, "z", 0.0)

    def uv(x, y):
        return ((x - ox) / tw, (y - oy) / th)

    quads = []
    for x0, y0, x1, y1 in pieces if pieces is not None else [(room.x0, room.y0, room.x1, room.y1)]:
        pts = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        quads.append(([(x, y, z) for x, y in pts], [uv(x, y) for x, y in pts], (0.0, 0.0, 1.0)))
    return quads


def wall_quads(w, height, tile, origin):
    """The four sides and the top of the wall box [x0,x1] x [y0,y1] x [z, z + height] (z:
    its storey's floor); sides map u along the wall face (world metres from the layout's
    corner), v up."""
    (tw, th), (ox, oy) = tile, origin
    x0, y0, x1, y1, h = w.x0, w.y0, w.x1, w.y1, height
    z = getattr(w, "z", 0.0)
    quads = []

    def side(a, b, normal, along):  # a -> b along the bottom edge, counter-clockwise from outside
        (ax, ay), (bx, by) = a, b
        ua = (along(ax, ay)) / tw
        ub = (along(bx, by)) / tw
        corners = [(ax, ay, z), (bx, by, z), (bx, by, z + h), (ax, ay, z + h)]
        uvs = [(ua, 0.0), (ub, 0.0), (ub, h / th), (ua, h / th)]
        quads.append((corners, uvs, normal))

    along_x = lambda x, y: x - ox  # noqa: E731
    along_y = lambda x, y: y - oy  # noqa: E731
    side((x0, y0), (x1, y0), (0.0, -1.0, 0.0), along_x)  # south face, seen from -y
    side((x1, y0), (x1, y1), (1.0, 0.0, 0.0), along_y)  # east face
    side((x1, y1), (x0, y1), (0.0, 1.0, 0.0), along_x)  # north face
    side((x0, y1), (x0, y0), (-1.0, 0.0, 0.0), along_y)  # west face
    top = [(x0, y0, z + h), (x1, y0, z + h), (x1, y1, z + h), (x0, y1, z + h)]
    quads.append((top, [((x - ox) / tw, (y - oy) / th) for x, y, _ in top], (0.0, 0.0, 1.0)))
    return quads


def _writable(cache_dir):
    """cache_dir, or a folder under the system temp dir when it cannot be written (a
    read-only checkout)."""
    try:
        os.makedirs(cache_dir, exist_ok=True)
        if os.access(cache_dir, os.W_OK):
            return cache_dir
    except OSError:
        pass
    import tempfile

    fallback = os.path.join(tempfile.gettempdir(), f"harnessvln-surfaces-{os.getuid()}")
    os.makedirs(fallback, exist_ok=True)
    return fallback


def _pow2(n):
    return 1 << max(0, round(n) - 1).bit_length()


def prefiltered_texture(entry, textures_dir, cache_dir):
    """Path of the catalog texture `entry` reduced to about TEXEL_M per texel (a PNG in
    cache_dir/textures, made once)."""
    import cv2  # only needed here; opencv-python-headless is pinned in requirements.txt

    src = os.path.join(textures_dir, entry["file"])
    tw, th = entry["tile_m"]
    stem = os.path.splitext(os.path.basename(src))[0]
    im = cv2.imread(src, cv2.IMREAD_COLOR)
    if im is None:
        raise RuntimeError(f"surfaces: cannot read {src}")
    h, w = im.shape[:2]
    nw = min(w, max(MIN_TEXTURE_PX, _pow2(tw / TEXEL_M)))
    nh = min(h, max(MIN_TEXTURE_PX, _pow2(th / TEXEL_M)))
    size_key = f"{nw}x{nh}"
    dest = os.path.join(cache_dir, "textures", f"{stem}-{size_key}-{os.path.getsize(src)}.png")
    if not os.path.isfile(dest):
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        small = cv2.resize(im, (nw, nh), interpolation=cv2.INTER_AREA) if (nw, nh) != (w, h) else im
        tmp = f"{dest}.{os.getpid()}.tmp.png"
        cv2.imwrite(tmp, small)
        os.replace(tmp, dest)
    return dest


def _write_obj(quads, cache_dir):
    text = _obj_text(quads)
    name = hashlib.sha1(text.encode()).hexdigest()[:20] + ".obj"
    path = os.path.join(cache_dir, name)
    if not os.path.isfile(path):
        os.makedirs(cache_dir, exist_ok=True)
        tmp = f"{path}.{os.getpid()}.tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    return path


# ---- bodies -------------------------------------------------------------------------------


def build_surfaces(client, layout, seed=0, textures_dir=None, cache_dir=None, merge_walls=False):
    """Create the textured floors and walls of `layout` in `client`.

    Returns {"floors": [body id per room, layout.rooms order], "walls": [body id per wall
    segment, layout.walls order] (one id when merge_walls), "textures": {"floors": [catalog
    id per room], "wall": catalog id}}. Raises RuntimeError (with the fix) when the textures
    are not installed; check `status()["ready"]` first to fall back to plain colours.
    """
    st = status(textures_dir)
    if not st["ready"]:
        raise RuntimeError(f"surfaces: {st['detail']}; {st['fix']}")
    index = _load_index(textures_dir)
    cache_dir = _writable(cache_dir or MESH_CACHE_DIR)
    floor_ids, wall_id = choose(layout, seed)
    x0, y0, _, _ = layout.bounds()
    origin = (x0, y0)
    tex_handles = {}

    def texture(tid):
        if tid not in tex_handles:
            path = prefiltered_texture(index["by_id"][tid], index["dir"], cache_dir)
            handle = p.loadTexture(path, physicsClientId=client)
            if handle < 0:
                raise RuntimeError(f"surfaces: pybullet could not load {path}")
            tex_handles[tid] = handle
        return tex_handles[tid]

    def body(quads, tid):
        path = _write_obj(quads, cache_dir)
        vis = p.createVisualShape(p.GEOM_MESH, fileName=path, rgbaColor=[1, 1, 1, 1], physicsClientId=client)
        b = p.createMultiBody(baseMass=0.0, baseVisualShapeIndex=vis, basePosition=[0, 0, 0], physicsClientId=client)
        p.changeVisualShape(b, -1, textureUniqueId=texture(tid), rgbaColor=[1, 1, 1, 1], physicsClientId=client)
        return b

    def tile(tid):
        return tuple(index["by_id"][tid]["tile_m"])

    # An upper storey's room is floored where its slab is (storeys: storey_layout.solids).
    slabs = {}
    for solid in getattr(layout, "solids", []):
        if solid.kind == "slab":
            slabs.setdefault(solid.room, []).append((solid.x0, solid.y0, solid.x1, solid.y1))
    floors = [
        body(floor_quads(room, tile(tid), origin, slabs.get(i, []) if getattr(room, "storey", 0) else None), tid)
        for i, (room, tid) in enumerate(zip(layout.rooms, floor_ids))
    ]
    wtile = tile(wall_id)
    if merge_walls:
        quads = [q for w in layout.walls for q in wall_quads(w, layout.wall_height, wtile, origin)]
        walls = [body(quads, wall_id)] if quads else []
    else:
        walls = [body(wall_quads(w, layout.wall_height, wtile, origin), wall_id) for w in layout.walls]
    return {"floors": floors, "walls": walls, "textures": {"floors": floor_ids, "wall": wall_id}}
