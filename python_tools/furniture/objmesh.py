"""OBJ/MTL reading and writing for the furniture index.

`parse_obj` reads an OBJ into numpy arrays (positions, uvs, normals) and triangles grouped
by material, each triangle corner a (position, uv, normal) index triple (-1 when the file
gives none). `write_part` writes one material's triangles as a self-contained OBJ + MTL
(pybullet's OBJ loader keeps one colour/texture per visual shape, so a multi-material model
becomes one file per material), `write_hull` the convex hull used as the collision shape.
"""

from __future__ import annotations

import numpy as np

DEFAULT_MATERIAL = {"Kd": [0.8, 0.8, 0.8], "d": 1.0, "map_Kd": None}


def parse_mtl(text):
    """{material name: {Kd, d, map_Kd}} (map_Kd is the file name as written, options dropped)."""
    out, cur = {}, None
    for line in text.splitlines():
        parts = line.strip().split()
        if not parts:
            continue
        key = parts[0]
        if key == "newmtl":
            name = " ".join(parts[1:])
            cur = out[name] = dict(DEFAULT_MATERIAL)
        elif cur is None:
            continue
        elif key == "Kd" and len(parts) >= 4:
            cur["Kd"] = [float(x) for x in parts[1:4]]
        elif key == "d" and len(parts) >= 2:
            cur["d"] = float(parts[1])
        elif key == "Tr" and len(parts) >= 2:
            cur["d"] = 1.0 - float(parts[1])
        elif key == "map_Kd" and len(parts) >= 2:
            # The file is the last token(s) after options such as `-s 1 1 1`.
            args, i = parts[1:], 0
            while i < len(args) and args[i].startswith("-"):
                i += 1 + {"-blendu": 1, "-blendv": 1, "-clamp": 1, "-bm": 1, "-mm": 2, "-o": 3, "-s": 3, "-t": 3, "-texres": 1}.get(args[i], 0)
            if i < len(args):
                cur["map_Kd"] = " ".join(args[i:])
    return out


def parse_obj(text):
    """(positions (n,3), uvs (m,2), normals (k,3), {material: (t,3,3) int corners}, mtllibs)."""
    vs, vts, vns = [], [], []
    faces = {}
    mtllibs = []
    cur = faces.setdefault("", [])
    for line in text.splitlines():
        if not line:
            continue
        c0 = line[0]
        if c0 == "v":
            c1 = line[1:2]
            if c1 == " " or c1 == "\t":
                vs.append(line[2:].split()[:3])
            elif c1 == "t":
                vts.append((line[3:].split() + ["0", "0"])[:2])
            elif c1 == "n":
                vns.append(line[3:].split()[:3])
        elif c0 == "f" and line[1:2] in (" ", "\t"):
            nv, nt, nn = len(vs), len(vts), len(vns)
            corners = []
            for tok in line[2:].split():
                bits = tok.split("/")
                vi = int(bits[0])
                vi = vi - 1 if vi > 0 else nv + vi
                ti = bits[1] if len(bits) > 1 else ""
                ni = bits[2] if len(bits) > 2 else ""
                ti = (int(ti) - 1 if int(ti) > 0 else nt + int(ti)) if ti else -1
                ni = (int(ni) - 1 if int(ni) > 0 else nn + int(ni)) if ni else -1
                corners.append((vi, ti, ni))
            for k in range(1, len(corners) - 1):  # fan triangulation
                cur.append((corners[0], corners[k], corners[k + 1]))
        elif line.startswith("usemtl"):
            cur = faces.setdefault(line[6:].strip(), [])
        elif line.startswith("mtllib"):
            mtllibs.append(line[6:].strip())
    pos = np.asarray(vs, dtype=np.float64).reshape(-1, 3)
    uv = np.asarray(vts, dtype=np.float64).reshape(-1, 2)
    nrm = np.asarray(vns, dtype=np.float64).reshape(-1, 3)
    tris = {m: np.asarray(t, dtype=np.int64).reshape(-1, 3, 3) for m, t in faces.items() if t}
    return pos, uv, nrm, tris, mtllibs


def _clean(tris, pos, uv, nrm):
    """Drop triangles whose indices fall outside the arrays; -1 out-of-range uv/normal refs."""
    ok = (tris[:, :, 0] >= 0).all(1) & (tris[:, :, 0] < len(pos)).all(1)
    tris = tris[ok].copy()
    for col, n in ((1, len(uv)), (2, len(nrm))):
        bad = (tris[:, :, col] < 0) | (tris[:, :, col] >= n)
        tris[:, :, col][bad] = -1
    return tris


def part_arrays(tris, pos, uv, nrm, textured):
    """Unique corners of one part: (positions, uvs or None, normals, faces (t,3))."""
    tris = _clean(tris, pos, uv, nrm)
    if not len(tris):
        return None
    # Flat normals where the file gives none.
    p = pos[tris[:, :, 0]]
    fn = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    ln = np.linalg.norm(fn, axis=1, keepdims=True)
    fn = np.where(ln > 0, fn / np.where(ln > 0, ln, 1), [0.0, 0.0, 1.0])
    corners = tris.reshape(-1, 3)
    if not textured:
        corners = corners.copy()
        corners[:, 1] = -1
    keys, inverse = np.unique(corners, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    out_pos = pos[keys[:, 0]]
    out_uv = None
    if textured:
        out_uv = np.zeros((len(keys), 2))
        has = keys[:, 1] >= 0
        out_uv[has] = uv[keys[has, 1]]
    out_n = np.zeros((len(keys), 3))
    has_n = keys[:, 2] >= 0
    out_n[has_n] = nrm[keys[has_n, 2]]
    missing = ~has_n
    if missing.any():
        # A corner without a normal takes its (first) face's flat normal.
        face_of = np.repeat(np.arange(len(tris)), 3)
        first = np.full(len(keys), -1)
        first[inverse[::-1]] = face_of[::-1]
        out_n[missing] = fn[first[missing]]
    return out_pos, out_uv, out_n, inverse.reshape(-1, 3)


def _rows(prefix, arr):
    return "\n".join(prefix + " ".join(f"{x:.6g}" for x in r) for r in arr)


def write_part(path_obj, path_mtl, mtl_name, pos, uv, nrm, faces, rgb, texture):
    """One material as OBJ + MTL; `texture` a file name next to the OBJ or None."""
    import os

    lines = [f"mtllib {os.path.basename(path_mtl)}", _rows("v ", np.round(pos, 5))]
    if uv is not None:
        lines.append(_rows("vt ", np.round(uv, 5)))
    lines.append(_rows("vn ", np.round(nrm, 4)))
    lines.append("usemtl part")
    f = faces + 1
    if uv is not None:
        lines.append("\n".join(f"f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}" for a, b, c in f))
    else:
        lines.append("\n".join(f"f {a}//{a} {b}//{b} {c}//{c}" for a, b, c in f))
    with open(path_obj, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    mtl = ["newmtl part", "Ka 0 0 0", "Kd " + " ".join(f"{c:.4f}" for c in rgb), "Ks 0 0 0", "d 1", "illum 1"]
    if texture:
        mtl.append(f"map_Kd {texture}")
    with open(path_mtl, "w") as fh:
        fh.write(f"# {mtl_name}\n" + "\n".join(mtl) + "\n")


def convex_hull(points):
    """(vertices, triangles) of the convex hull; a box around the points when they are flat."""
    from scipy.spatial import ConvexHull, QhullError

    pts = np.unique(np.round(points, 5), axis=0)
    lo, hi = pts.min(0), pts.max(0)
    try:
        if np.any(hi - lo < 1e-4):
            raise QhullError("flat")
        hull = ConvexHull(pts)
        verts = hull.points[hull.vertices]
        remap = {int(v): i for i, v in enumerate(hull.vertices)}
        tris = np.array([[remap[int(v)] for v in s] for s in hull.simplices])
        # Orient each triangle outwards (qhull's simplices are unordered).
        centre = verts.mean(0)
        a, b, c = verts[tris[:, 0]], verts[tris[:, 1]], verts[tris[:, 2]]
        flip = np.einsum("ij,ij->i", np.cross(b - a, c - a), a - centre) < 0
        tris[flip] = tris[flip][:, ::-1]
        return verts, tris
    except QhullError:
        hi = np.maximum(hi, lo + 1e-3)
        verts = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        tris = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                         [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
        return verts, tris


def write_hull(path, verts, tris):
    with open(path, "w") as fh:
        fh.write(_rows("v ", np.round(verts, 5)) + "\n")
        fh.write("\n".join(f"f {a + 1} {b + 1} {c + 1}" for a, b, c in tris) + "\n")
