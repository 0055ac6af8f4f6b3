"""Build the furniture cache from the installed catalogs:

    python -m furniture.index [--out DIR] [--jobs N]     (from python_tools/)

For every catalog model: parse its OBJ/MTL from the `.sh3f` zip, turn it into our frame and
size, split it per appearance (one OBJ + MTL per texture or colour), convert its textures to
PNG, compute the convex hull (the collision shape), and record it in `index.json`. Also
writes `attribution.md` and a stamp file `.complete` (written last: a cache without it is
incomplete and is rebuilt).

Frames. Sweet Home 3D models are Y-up (after the catalog's `modelRotation`, applied as
v' = M v with M given row by row) with their front facing +Z; the catalog's width is along X,
height along Y, depth along Z, and the program scales the model's box to those dimensions.
Our world is Z-up in metres: x = X, y = -Z, z = Y. So at yaw 0 a model's width lies along
x, its depth along y and its front faces -y (yaw turns it counter-clockwise, the front then
faces yaw - 90 degrees). Every model is scaled to its catalog dimensions, its footprint
centred on the origin and its base on z = 0.
"""

from __future__ import annotations

import argparse
import json
import os
import posixpath
import re
import shutil
import sys
import time
import zipfile

import numpy as np

if __package__ in (None, ""):
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    __package__ = "furniture"

from furniture import catalog as catalog_mod  # noqa: E402
from furniture import categories, objmesh  # noqa: E402

INDEX_VERSION = 1
TEXTURE_MAX_PX = 512
# SH3D model frame (Y-up, front +Z) -> ours (Z-up, front -y).
TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
FRONT_AT_YAW0 = [0.0, -1.0, 0.0]

DEFAULT_CACHE = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), ".cache", "furniture")
STAMP = ".complete"
INDEX_FILE = "index.json"
ATTRIBUTION_FILE = "attribution.md"


def stable_id(catalog_name, entry_id):
    return f"{catalog_name}/{entry_id.split('#', 1)[-1]}"


def _safe(name):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name)


def _zip_lookup(z):
    return {n.lower(): n for n in z.namelist()}


def _resolve(names, base_dir, rel):
    rel = rel.replace("\\", "/")
    cand = posixpath.normpath(posixpath.join(base_dir, rel)).lstrip("/")
    if cand.lower() in names:
        return names[cand.lower()]
    # Some MTLs name a texture by an absolute or foreign path: try its file name.
    base = posixpath.basename(rel).lower()
    for low, real in names.items():
        if low.startswith(base_dir.lower().lstrip("/")) and posixpath.basename(low) == base:
            return real
    return None


def _pow2(n):
    """The power of two nearest n (in log scale), within [4, TEXTURE_MAX_PX]."""
    return int(min(TEXTURE_MAX_PX, max(4, 2 ** round(np.log2(max(1, n))))))


def _convert_texture(data, out_path):
    import cv2

    img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if img is None:
        return False
    if img.ndim == 2:
        img = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR)
    elif img.shape[2] == 4:
        # Composite transparent texels on white (pybullet draws textures opaque).
        a = img[:, :, 3:4].astype(np.float32) / 255.0
        img = (img[:, :, :3].astype(np.float32) * a + 255.0 * (1.0 - a)).astype(np.uint8)
    if img.dtype != np.uint8:
        img = cv2.convertScaleAbs(img, alpha=255.0 / max(1, img.max()))
    # Power-of-two sides (at most TEXTURE_MAX_PX): OpenGL reads rows 4-byte aligned, so an
    # RGB texture 262 texels wide draws skewed under EGL; a power of two is safe everywhere.
    h, w = img.shape[:2]
    tw, th = _pow2(w), _pow2(h)
    if (tw, th) != (w, h):
        shrink = tw < w or th < h
        img = cv2.resize(img, (tw, th), interpolation=cv2.INTER_AREA if shrink else cv2.INTER_LINEAR)
    return bool(cv2.imwrite(out_path, img))


def _dims_m(entry):
    return [float(entry[k]) / 100.0 for k in ("width", "depth", "height")]


def index_model(z, names, cat, entry, out_root, rel_dir):
    """Convert one catalog model into `out_root/rel_dir`; returns its index record."""
    model_path = entry["model"].lstrip("/")
    obj_name = names.get(model_path.lower())
    if obj_name is None:
        raise ValueError(f"{entry['id']}: {model_path} is not in {cat.path}")
    base_dir = posixpath.dirname(obj_name)
    pos, uv, nrm, tris, mtllibs = objmesh.parse_obj(z.read(obj_name).decode("latin-1"))
    materials = {}
    for lib in mtllibs:
        mtl = _resolve(names, base_dir, lib)
        if mtl:
            materials.update(objmesh.parse_mtl(z.read(mtl).decode("latin-1")))
    used = np.unique(np.concatenate([t[:, :, 0].reshape(-1) for t in tris.values()])) if tris else np.array([], int)
    used = used[(used >= 0) & (used < len(pos))]
    if not len(used):
        raise ValueError(f"{entry['id']}: {model_path} has no faces")

    # Linear map: rotation to Y-up, axes to Z-up, then per-axis scale to the catalog size.
    rot = np.asarray(catalog_mod.model_rotation(entry) or np.eye(3))
    lin = TO_Z_UP @ rot
    p = pos @ lin.T
    lo, hi = p[used].min(0), p[used].max(0)
    dims = np.array(_dims_m(entry))
    ext = hi - lo
    scale = np.where(ext > 1e-9, dims / np.where(ext > 1e-9, ext, 1.0), 1.0)
    centre = np.array([(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0, lo[2]])
    p = (p - centre) * scale
    full = np.diag(scale) @ lin
    nmat = np.linalg.inv(full).T
    n = nrm @ nmat.T if len(nrm) else nrm
    if len(n):
        ln = np.linalg.norm(n, axis=1, keepdims=True)
        n = n / np.where(ln > 0, ln, 1.0)
    mirrored = np.linalg.det(full) < 0

    out_dir = os.path.join(out_root, rel_dir)
    os.makedirs(out_dir, exist_ok=True)
    textures = {}  # zip name -> png file name (or None when unreadable)
    groups = {}  # appearance key -> {materials, tris, rgba, texture}
    for mname, t in tris.items():
        mat = materials.get(mname, objmesh.DEFAULT_MATERIAL)
        tex = None
        if mat.get("map_Kd") and (t[:, :, 1] >= 0).any():
            src = _resolve(names, base_dir, mat["map_Kd"])
            if src is not None:
                if src not in textures:
                    png = f"tex_{len(textures)}.png"
                    textures[src] = png if _convert_texture(z.read(src), os.path.join(out_dir, png)) else None
                tex = textures[src]
        rgb = [1.0, 1.0, 1.0] if tex else [min(1.0, max(0.0, c)) for c in mat.get("Kd", [0.8] * 3)]
        alpha = float(mat.get("d", 1.0))
        key = (tex, tuple(round(c, 3) for c in rgb))
        g = groups.setdefault(key, {"materials": [], "tris": [], "rgb": rgb, "texture": tex, "alpha": alpha})
        g["materials"].append(mname)
        g["tris"].append(t if not mirrored else t[:, ::-1])
        g["alpha"] = min(g["alpha"], alpha)
    parts = []
    for k, g in enumerate(groups.values()):
        t = np.concatenate(g["tris"])
        arrays = objmesh.part_arrays(t, p, uv, n, textured=g["texture"] is not None)
        if arrays is None:
            continue
        ppos, puv, pn, faces = arrays
        name = f"part_{len(parts):02d}"
        objmesh.write_part(os.path.join(out_dir, name + ".obj"), os.path.join(out_dir, name + ".mtl"),
                           ", ".join(g["materials"]), ppos, puv, pn, faces, g["rgb"], g["texture"])
        parts.append({
            "obj": f"{rel_dir}/{name}.obj",
            "materials": g["materials"],
            "rgba": [round(c, 4) for c in g["rgb"]] + [1.0],
            "alpha": round(g["alpha"], 3),
            "texture": f"{rel_dir}/{g['texture']}" if g["texture"] else None,
            "triangles": int(len(faces)),
        })
    if not parts:
        raise ValueError(f"{entry['id']}: no drawable faces")
    hv, ht = objmesh.convex_hull(p[used])
    objmesh.write_hull(os.path.join(out_dir, "hull.obj"), hv, ht)
    return {
        "parts": parts,
        "hull": f"{rel_dir}/hull.obj",
        "hull_vertices": int(len(hv)),
        "triangles": int(sum(x["triangles"] for x in parts)),
    }


def build(out=DEFAULT_CACHE, folder=catalog_mod.CATALOG_DIR, log=print, only=None):
    """Index every model of the catalogs in `folder` into `out`. Returns the index dict.
    `only` (a set of stable ids) limits the models converted (for quick experiments)."""
    t0 = time.time()
    cats = catalog_mod.read_catalogs(folder)
    if not cats:
        raise RuntimeError(f"no .sh3f catalogs in {folder}: install the Debian package {catalog_mod.PACKAGE}")
    stamp = os.path.join(out, STAMP)
    if os.path.exists(stamp):
        os.remove(stamp)
    models_dir = os.path.join(out, "models")
    if os.path.isdir(models_dir):
        shutil.rmtree(models_dir)
    os.makedirs(models_dir, exist_ok=True)
    records, failures, seen = [], [], set()
    for cat in cats:
        with zipfile.ZipFile(cat.path) as z:
            names = _zip_lookup(z)
            for entry in cat.models:
                sid = stable_id(cat.name, entry["id"])
                while sid in seen:
                    sid += "-dup"
                seen.add(sid)
                if only is not None and sid not in only:
                    continue
                rec = {
                    "id": sid,
                    "catalog": cat.name,
                    "catalog_id": entry["id"],
                    "name": entry.get("name", ""),
                    "catalog_category": entry.get("category", ""),
                    "category": categories.map_category(entry.get("name", ""), entry.get("category", "")),
                    "tags": [t.strip() for t in entry.get("tags", "").split(",") if t.strip()],
                    "dimensions_m": [round(d, 4) for d in _dims_m(entry)],
                    "elevation_m": round(float(entry.get("elevation", 0) or 0) / 100.0, 4),
                    "door_or_window": entry.get("doorOrWindow", "false") == "true",
                    "creator": entry.get("creator", ""),
                    "licence": cat.licence,
                    "model_rotation": catalog_mod.model_rotation(entry),
                    "front_at_yaw0": FRONT_AT_YAW0,
                }
                try:
                    rec.update(index_model(z, names, cat, entry, out, f"models/{_safe(cat.name)}/{_safe(sid.split('/', 1)[1])}"))
                except Exception as err:  # one broken model must not lose the others
                    failures.append({"id": sid, "error": f"{type(err).__name__}: {err}"})
                    log(f"furniture index: skipped {sid}: {err}")
                    continue
                records.append(rec)
    index = {
        "version": INDEX_VERSION,
        "package": catalog_mod.PACKAGE,
        "source": folder,
        "catalogs": [{"name": c.name, "file": os.path.basename(c.path), "version": c.header.get("version", ""),
                      "licence": c.licence, "licence_text": c.licence_text, "models": len(c.models)} for c in cats],
        "frame": "z-up metres; at yaw 0 width along x, depth along y, front facing -y; footprint centred on the origin, base on z = 0",
        "models": records,
        "failures": failures,
        "seconds": round(time.time() - t0, 1),
    }
    with open(os.path.join(out, INDEX_FILE), "w", encoding="utf-8") as f:
        json.dump(index, f, indent=1, ensure_ascii=False)
    with open(os.path.join(out, ATTRIBUTION_FILE), "w", encoding="utf-8") as f:
        f.write(attribution_markdown(index))
    with open(stamp, "w") as f:
        f.write(f"{INDEX_VERSION}\n")
    log(f"furniture index: {len(records)} models ({len(failures)} skipped) into {out} in {index['seconds']} s")
    return index


def attribution_lines(index):
    """One line per model: name, creator, catalog, licence (sorted by catalog, then name)."""
    rows = sorted(index["models"], key=lambda m: (m["catalog"], m["name"].lower(), m["id"]))
    return [f"{m['name']} ({m['id']}) by {m['creator'] or 'unknown'}, {m['catalog']} catalog, {m['licence']}" for m in rows]


def attribution_markdown(index):
    out = ["# Furniture model attribution", "",
           f"3D models from the Debian package `{index['package']}` (Sweet Home 3D additional furniture "
           "libraries), converted for this project (re-oriented, scaled, split per material, textures "
           "converted to PNG). Licences per catalog:", ""]
    for c in index["catalogs"]:
        out.append(f"- {c['name']} ({c['models']} models): {c['licence']} ({c['licence_text'].strip()})")
    out += ["", "| model | id | creator | catalog | licence |", "| --- | --- | --- | --- | --- |"]
    for m in sorted(index["models"], key=lambda m: (m["catalog"], m["name"].lower(), m["id"])):
        cells = [m["name"], m["id"], m["creator"] or "unknown", m["catalog"], m["licence"]]
        out.append("| " + " | ".join(c.replace("|", "/") for c in cells) + " |")
    return "\n".join(out) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=DEFAULT_CACHE)
    ap.add_argument("--catalogs", default=catalog_mod.CATALOG_DIR)
    ap.add_argument("--only", nargs="*", help="stable ids to convert (default: all)")
    args = ap.parse_args(argv)
    try:
        build(args.out, args.catalogs, only=set(args.only) if args.only else None)
    except RuntimeError as err:
        print(f"furniture index: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
