"""The walkable surfaces of a scene mesh in 2.5D, its floors, and the motion test over them.

A scan with a stair to an upper floor is not one flat world: this module finds its floors and
moves the body over its surfaces by terrain.py's rules (contract "World contract").

Once per scene (cached in the converted scene's folder, like the free-space slices):
  1. Vertical rays, one per 5 cm cell centre, through every triangle of the mesh: each triangle
     is rasterized onto the cell centres its xy projection covers and the height of the plane
     there is a hit, so every surface a ray crosses is found (stacked floors, a stair under a
     slab), with the triangle's own normal (its winding), which tells a floor's top from a
     ceiling's underside. A hit is a walkable surface when its normal is within max_slope_deg
     of up and the next hit above it is at least agent_height_m higher.
  2. Horizontal slices every SLICE_M find what vertical rays run along (walls, risers). The
     slice points and all ray hits, per cell, are merged into z intervals of solid.
  3. Standable: a surface whose body band (top + max_climb, top + agent_height) holds no solid
     in any cell the agent's disk reaches (terrain.py's rule). The band is measured from the
     surface's height rounded to BAND_ROUND_M, the same in the grid and in a single test.
  4. Floors: the histogram of the heights of the standable flat surfaces the body can reach
     from the episode's floor (steps of at most a climb; a roof or a table top is not
     reachable); a bin is a floor when, after eroding by the agent's disk, it covers
     FLOOR_MIN_AREA_M2, and it lies an agent's height from every larger floor.
"""

from __future__ import annotations

import hashlib
import json
import math
import os

import cv2
import numpy as np

CELL_M = 0.05
SLICE_M = 0.05
# Points of one cell closer than this in z are one piece of solid (slices are SLICE_M apart).
MERGE_M = 1.5 * SLICE_M
BAND_ROUND_M = 0.01
FLOOR_BIN_M = 0.1
FLOOR_MIN_AREA_M2 = 2.0
# Surfaces flatter than this count for the floor histogram.
FLOOR_MAX_GRADE = math.tan(math.radians(10.0))
# Two hits this close in z are at the same height (coincident faces of two boxes).
SAME_Z_M = 1e-4
CACHE_VERSION = 2


def _centres(origin, cell, width, height):
    return origin[0] + (np.arange(width) + 0.5) * cell, origin[1] + (np.arange(height) + 0.5) * cell


def _ray_hits(tri, origin, cell, width, height):
    """(cell index, z, unit normal) of every crossing of a vertical ray at a cell centre with a
    triangle (T, 3, 3)."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    n = np.cross(b - a, c - a)
    keep = np.abs(n[:, 2]) > 1e-12  # vertical triangles: no vertical ray crosses them
    tri, n = tri[keep], n[keep]
    lo, hi = tri[:, :, :2].min(axis=1), tri[:, :, :2].max(axis=1)
    i0 = np.maximum(np.ceil((lo[:, 0] - origin[0]) / cell - 0.5), 0).astype(np.int64)
    i1 = np.minimum(np.floor((hi[:, 0] - origin[0]) / cell - 0.5), width - 1).astype(np.int64)
    j0 = np.maximum(np.ceil((lo[:, 1] - origin[1]) / cell - 0.5), 0).astype(np.int64)
    j1 = np.minimum(np.floor((hi[:, 1] - origin[1]) / cell - 0.5), height - 1).astype(np.int64)
    ni, nj = np.maximum(i1 - i0 + 1, 0), np.maximum(j1 - j0 + 1, 0)
    count = ni * nj
    t = np.repeat(np.arange(len(tri)), count)
    k = np.arange(len(t)) - np.repeat(np.cumsum(count) - count, count)
    i = i0[t] + k % ni[t]
    j = j0[t] + k // ni[t]
    x, y = origin[0] + (i + 0.5) * cell, origin[1] + (j + 0.5) * cell
    # Inside (edges included) by the signs of the three edge functions.
    p = tri[t][:, :, :2]
    sign = np.sign(n[t, 2])

    def edge(u, v):
        return ((v[:, 0] - u[:, 0]) * (y - u[:, 1]) - (v[:, 1] - u[:, 1]) * (x - u[:, 0])) * sign

    tol = -1e-12
    inside = (edge(p[:, 0], p[:, 1]) >= tol) & (edge(p[:, 1], p[:, 2]) >= tol) & (edge(p[:, 2], p[:, 0]) >= tol)
    t, i, j, x, y = t[inside], i[inside], j[inside], x[inside], y[inside]
    nt, at = n[t], tri[t, 0]
    z = at[:, 2] - (nt[:, 0] * (x - at[:, 0]) + nt[:, 1] * (y - at[:, 1])) / nt[:, 2]
    unit = nt / np.linalg.norm(nt, axis=1, keepdims=True)
    return j * width + i, z, unit


def _slice_points(tri, origin, cell, width, height):
    """(cell index, z) of the cells crossed by the mesh at heights (k + 0.5) * SLICE_M."""
    z = tri[:, :, 2]
    zmin, zmax = z.min(axis=1), z.max(axis=1)
    k0 = np.ceil(zmin / SLICE_M - 0.5).astype(np.int64)
    k1 = np.ceil(zmax / SLICE_M - 0.5).astype(np.int64) - 1  # h < zmax
    count = np.maximum(k1 - k0 + 1, 0)
    t = np.repeat(np.arange(len(tri)), count)
    h = (k0[t] + (np.arange(len(t)) - np.repeat(np.cumsum(count) - count, count)) + 0.5) * SLICE_M
    pts = []
    for e0, e1 in ((0, 1), (1, 2), (2, 0)):
        p, q = tri[t, e0], tri[t, e1]
        cross = (np.minimum(p[:, 2], q[:, 2]) <= h) & (h < np.maximum(p[:, 2], q[:, 2]))
        with np.errstate(invalid="ignore", divide="ignore"):  # flat edges never cross
            s = (h - p[:, 2]) / (q[:, 2] - p[:, 2])
            pt = p[:, :2] + (q[:, :2] - p[:, :2]) * s[:, None]
        pts.append(np.where(cross[:, None], pt, np.nan))
    pts = np.stack(pts, axis=1)  # (S, 3 edges, 2); exactly two edges cross (half-open rule)
    order = np.argsort(np.isnan(pts[:, :, 0]), axis=1, kind="stable")
    ends = np.take_along_axis(pts, order[:, :, None], axis=1)[:, :2]
    ok = ~np.isnan(ends).any(axis=(1, 2))
    ends, h = ends[ok], h[ok]
    length = np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1)
    n = np.ceil(length / (cell / 2.0)).astype(np.int64) + 1
    seg = np.repeat(np.arange(len(ends)), n)
    frac = (np.arange(len(seg)) - np.repeat(np.cumsum(n) - n, n)) / np.maximum(np.repeat(n - 1, n), 1)
    xy = ends[seg, 0] + (ends[seg, 1] - ends[seg, 0]) * frac[:, None]
    i = np.floor((xy[:, 0] - origin[0]) / cell).astype(np.int64)
    j = np.floor((xy[:, 1] - origin[1]) / cell).astype(np.int64)
    inside = (i >= 0) & (i < width) & (j >= 0) & (j < height)
    return (j * width + i)[inside], h[seg][inside]


def _intervals(cells, z):
    """Per-cell z intervals [lo, hi] of solid: the points sorted and merged when closer than
    MERGE_M. Returned sorted by cell."""
    order = np.lexsort((z, cells))
    cells, z = cells[order], z[order]
    new = np.ones(len(z), dtype=bool)
    new[1:] = (cells[1:] != cells[:-1]) | (z[1:] - z[:-1] > MERGE_M)
    start = np.flatnonzero(new)
    end = np.append(start[1:], len(z)) - 1
    return cells[start], z[start], z[end]


def _band_mask(iv, n_cells, a, b):
    """Cells holding solid inside the open band (a, b)."""
    cells, lo, hi = iv
    m = (lo < b) & (hi > a)
    out = np.zeros(n_cells, dtype=bool)
    out[cells[m]] = True
    return out


def disk_hits(mask, origin, cell, x, y, r):
    """For each centre (x, y): a cell of `mask` (height, width; off the grid counts as set)
    whose nearest point lies closer than r (mesh_scene.FreeSpace.disk_hits's arithmetic)."""
    h, w = mask.shape
    i0 = np.floor((x - origin[0]) / cell).astype(np.int64)
    j0 = np.floor((y - origin[1]) / cell).astype(np.int64)
    k = int(math.ceil(r / cell)) + 1
    hit = np.zeros(np.shape(x), dtype=bool)
    for dj in range(-k, k + 1):
        for di in range(-k, k + 1):
            i, j = i0 + di, j0 + dj
            cx0, cy0 = origin[0] + i * cell, origin[1] + j * cell
            qx = np.clip(x, cx0, cx0 + cell) - x
            qy = np.clip(y, cy0, cy0 + cell) - y
            near = qx * qx + qy * qy < r * r
            inside = (i >= 0) & (i < w) & (j >= 0) & (j < h)
            m = np.ones(np.shape(x), dtype=bool)
            m[inside] = mask[j[inside], i[inside]]
            hit |= near & m
    return hit


# Half the run over which a flight's rise is measured: a tread and a half of a house stair.
STAIR_RUN_M = 0.3


def _shifted(a, dy, dx):
    """a[..., y + dy, x + dx] at [..., y, x] (NaN off the grid)."""
    out = np.full_like(a, np.nan)
    h, w = a.shape[-2:]
    ys, yd = slice(max(0, dy), h + min(0, dy)), slice(max(0, -dy), h + min(0, -dy))
    xs, xd = slice(max(0, dx), w + min(0, dx)), slice(max(0, -dx), w + min(0, -dx))
    out[..., yd, xd] = a[..., ys, xs]
    return out


def run_grades(heights, cell, climb, max_grade):
    """Per layer of `heights` (L, h, w; NaN: no surface), the grade of the walked surface
    from the heights STAIR_RUN_M to either side along x and along y, each taken on the layer
    nearest in height (within what a walkable slope and a step allow): a flight's treads are
    flat, but walked it rises over its run, as habitat's navmesh slopes it. A floor gets 0."""
    n = max(1, int(round(STAIR_RUN_M / cell)))
    tol = n * cell * max_grade + climb
    run = 2.0 * n * cell

    def near(dy, dx):
        cand = _shifted(heights, dy, dx)  # (L, h, w): every layer of the neighbour
        diff = np.abs(cand[None, :, :, :] - heights[:, None, :, :])  # (L, L, h, w)
        diff = np.where(np.isnan(diff), np.inf, diff)
        pick = np.argmin(diff, axis=1)  # (L, h, w)
        best = np.take_along_axis(cand[None].repeat(len(heights), 0), pick[:, None], axis=1)[:, 0]
        return np.where(np.min(diff, axis=1) <= tol, best, np.nan)

    grades = []
    for (dy, dx) in ((0, n), (n, 0)):
        plus, minus = near(dy, dx), near(-dy, -dx)
        central = (plus - minus) / run
        forward = (plus - heights) / (run / 2.0)
        backward = (heights - minus) / (run / 2.0)
        g = np.where(np.isnan(central), np.where(np.isnan(forward), backward, forward), central)
        grades.append(np.nan_to_num(g, nan=0.0))
    g = np.hypot(grades[0], grades[1])
    return np.where(g <= max_grade, g, 0.0).astype(np.float32)


def band_of(top, climb, height):
    zq = np.round(np.asarray(top) / BAND_ROUND_M) * BAND_ROUND_M
    return zq + climb, zq + height


def analyse(vertices, faces, origin, width, height, sim):
    """The field's arrays (see Field) of a mesh already in the world frame (floor at 0)."""
    cell = CELL_M
    climb, body, r = float(sim["max_climb_m"]), float(sim["agent_height_m"]), float(sim["agent_radius_m"])
    cos_slope = math.cos(math.radians(float(sim.get("max_slope_deg", 45.0))))
    tri = vertices[faces].astype(np.float64)
    hc, hz, hn = _ray_hits(tri, origin, cell, width, height)
    sc, sz = _slice_points(tri, origin, cell, width, height)
    iv = _intervals(np.concatenate([hc, sc]), np.concatenate([hz, sz]))

    # Clearance of each hit: the next hit above it in its cell (a face facing down at the same
    # height, the underside of a box standing there, counts).
    order = np.lexsort((hz, hc))
    hc, hz, hn = hc[order], hz[order], hn[order]
    span = float(hz.max() - hz.min()) + 10.0 if len(hz) else 10.0
    key = hc * span + (hz - (hz.min() if len(hz) else 0.0))
    nxt = np.searchsorted(key, key + SAME_Z_M, side="right")
    above = np.where(nxt < len(key), key[np.minimum(nxt, len(key) - 1)] - key, np.inf)
    above[(nxt < len(key)) & (hc[np.minimum(nxt, len(hc) - 1)] != hc)] = np.inf
    down = np.flatnonzero(hn[:, 2] < 0)
    dz = np.full(len(key), np.inf)
    if len(down):
        dn = np.minimum(np.searchsorted(key[down], key - SAME_Z_M, side="left"), len(down) - 1)
        first = down[dn]
        same = (hc[first] == hc) & (key[first] >= key - SAME_Z_M)
        dz[same] = key[first][same] - key[same]
    clearance = np.minimum(above, np.maximum(dz, 0.0))
    surf = (hn[:, 2] >= cos_slope) & (clearance >= body)
    sc_, sz_, sn_ = hc[surf], hz[surf], hn[surf]
    # One surface per height (coincident faces of two boxes).
    dup = np.zeros(len(sz_), dtype=bool)
    dup[1:] = (sc_[1:] == sc_[:-1]) & (sz_[1:] - sz_[:-1] <= SAME_Z_M)
    sc_, sz_, sn_ = sc_[~dup], sz_[~dup], sn_[~dup]
    grade = np.hypot(sn_[:, 0], sn_[:, 1]) / sn_[:, 2]

    # Standable: the disk clear of solid in the body band, per band level.
    ok = np.zeros(len(sz_), dtype=bool)
    xs, ys = _centres(origin, cell, width, height)
    a, b = band_of(sz_, climb, body)
    for level in np.unique(a):
        pick = np.flatnonzero(a == level)
        mask = _band_mask(iv, width * height, level, b[pick[0]]).reshape(height, width)
        c = sc_[pick]
        ok[pick] = ~disk_hits(mask, origin, cell, xs[c % width], ys[c // width], r)
    reach = _reachable(sc_, sz_, ok, width, height, climb)
    floors = _floors(sc_[reach], sz_[reach], grade[reach], origin, width, height, r, body)
    return {
        "surf_cell": sc_, "surf_z": sz_, "surf_grade": grade.astype(np.float32), "surf_ok": ok, "surf_reach": reach,
        "iv_cell": iv[0], "iv_lo": iv[1], "iv_hi": iv[2], "floors": np.array(floors, dtype=np.float64),
    }  # fmt: skip


def _reachable(cells, z, ok, width, height, climb):
    """Standable surfaces connected to the episode's floor (z within a climb of 0) by steps of
    at most a climb between 4-neighbour cells: a roof, a wall's or a table's top are not."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    idx = np.flatnonzero(ok)
    c, h = cells[idx], z[idx]
    span = float(h.max() - h.min()) + 10.0 if len(h) else 10.0
    key = c * span + (h - (h.min() if len(h) else 0.0))
    src, dst = [], []
    i = c % width
    for offset, valid in ((1, i + 1 < width), (width, c + width < width * height)):
        lo = np.searchsorted(key, key + offset * span - climb - 1e-9, side="left")
        hi = np.searchsorted(key, key + offset * span + climb + 1e-9, side="right")
        n = np.where(valid, hi - lo, 0)
        a = np.repeat(np.arange(len(idx)), n)
        b = np.repeat(lo, n) + (np.arange(len(a)) - np.repeat(np.cumsum(n) - n, n))
        keep = c[b] == c[a] + offset
        src.append(a[keep])
        dst.append(b[keep])
    src, dst = np.concatenate(src), np.concatenate(dst)
    graph = coo_matrix((np.ones(len(src)), (src, dst)), shape=(len(idx), len(idx)))
    _, label = connected_components(graph, directed=False)
    seeds = np.unique(label[np.abs(h) <= climb])
    out = np.zeros(len(cells), dtype=bool)
    out[idx[np.isin(label, seeds)]] = True
    return out


def _floors(cells, z, grade, origin, width, height, r, body):
    """Floor heights, lowest first (module docstring, step 4)."""
    flat = grade <= FLOOR_MAX_GRADE
    cells, z = cells[flat], z[flat]
    if len(z) == 0:
        return []
    k = int(math.ceil(r / CELL_M))
    ii, jj = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
    near = (np.maximum(np.abs(ii) - 0.5, 0) ** 2 + np.maximum(np.abs(jj) - 0.5, 0) ** 2) * CELL_M**2 < r * r
    kernel = near.astype(np.uint8)
    bins = np.round(z / FLOOR_BIN_M).astype(np.int64)
    found = []
    for b in np.unique(bins):
        pick = np.abs(bins - b) <= 0  # the bin itself
        pick |= np.abs(z - b * FLOOR_BIN_M) <= FLOOR_BIN_M  # and its neighbours' near edges
        grid = np.zeros(width * height, dtype=np.uint8)
        grid[cells[pick]] = 1
        kept = cv2.erode(grid.reshape(height, width), kernel, borderValue=0).astype(bool).ravel()
        area = kept.sum() * CELL_M * CELL_M
        if area >= FLOOR_MIN_AREA_M2 and (bins[pick] == b).any():
            on = kept[cells] & (bins == b)
            if on.any():
                found.append((area, float(np.median(z[on]))))
    floors = []
    for area, h in sorted(found, reverse=True):
        if all(abs(h - f) >= body for f in floors):
            floors.append(h)
    return sorted(round(f, 3) for f in floors)


def cached_field(folder, vertices_faces, lowered_by, origin, width, height, sim):
    """Field of the scene in `folder` (its triangles.npz), from the cache when present."""
    keys = ("max_climb_m", "agent_height_m", "agent_radius_m", "max_slope_deg")
    params = [CACHE_VERSION, round(lowered_by, 4), CELL_M, list(origin), width, height]
    params += [float(sim.get(k, 45.0)) for k in keys]
    key = hashlib.sha256(json.dumps(params).encode()).hexdigest()[:16]
    path = os.path.join(folder, f"floors-{key}.npz")
    if os.path.isfile(path):
        with np.load(path) as saved:
            return Field({k: saved[k] for k in saved.files}, origin, width, height, sim)
    vertices, faces = vertices_faces()
    arrays = analyse(vertices, faces, origin, width, height, sim)
    tmp = f"{path}.{os.getpid()}.tmp.npz"
    np.savez(tmp, **arrays)
    os.replace(tmp, path)
    return Field(arrays, origin, width, height, sim)


class Field:
    """The walkable field: the surfaces per cell (sorted by cell, then height) and the solid
    intervals, with the motion test (terrain.Terrain's interface: stand, walkable, occupancy)."""

    def __init__(self, arrays, origin, width, height, sim):
        self.origin = (float(origin[0]), float(origin[1]))
        self.cell, self.width, self.height = CELL_M, int(width), int(height)
        self.climb, self.body = float(sim["max_climb_m"]), float(sim["agent_height_m"])
        self.r = float(sim["agent_radius_m"])
        # Steepest walkable grade (rise over run) of the slope limit.
        self.max_grade = math.tan(math.radians(float(sim.get("max_slope_deg", 45.0))))
        self.floors = [float(f) for f in arrays["floors"]]
        self.surf_cell, self.surf_z = arrays["surf_cell"], arrays["surf_z"]
        self.surf_grade, self.surf_ok = arrays["surf_grade"], arrays["surf_ok"]
        self.surf_reach = arrays["surf_reach"]
        self.iv = (arrays["iv_cell"], arrays["iv_lo"], arrays["iv_hi"])
        n = self.width * self.height
        self._surf_start = np.searchsorted(self.surf_cell, np.arange(n + 1))
        self._iv_start = np.searchsorted(self.iv[0], np.arange(n + 1))

    def _cell_of(self, x, y):
        i = math.floor((x - self.origin[0]) / self.cell)
        j = math.floor((y - self.origin[1]) / self.cell)
        return j * self.width + i if 0 <= i < self.width and 0 <= j < self.height else None

    def surfaces_at(self, x, y):
        """[(height, grade, standable at the cell centre)] under (x, y), lowest first."""
        c = self._cell_of(x, y)
        if c is None:
            return []
        s = slice(self._surf_start[c], self._surf_start[c + 1])
        return list(zip(self.surf_z[s].tolist(), self.surf_grade[s].tolist(), self.surf_ok[s].tolist()))

    def _band_cells_near(self, x, y, top):
        """Blocked-in-band mask of the cells around (x, y) for a body standing at `top`."""
        a, b = band_of(top, self.climb, self.body)
        k = int(math.ceil(self.r / self.cell)) + 2
        i = math.floor((x - self.origin[0]) / self.cell)
        j = math.floor((y - self.origin[1]) / self.cell)
        mask = np.zeros((self.height, self.width), dtype=bool)
        for jj in range(max(0, j - k), min(self.height, j + k + 1)):
            for ii in range(max(0, i - k), min(self.width, i + k + 1)):
                c = jj * self.width + ii
                s = slice(self._iv_start[c], self._iv_start[c + 1])
                mask[jj, ii] = bool(np.any((self.iv[1][s] < b) & (self.iv[2][s] > a)))
        return mask

    def stand(self, x, y, z):
        """(new feet z, None) or (None, (contact point, reason)), as terrain.Terrain.stand."""
        below = [s for s in self.surfaces_at(x, y) if s[0] <= z + self.climb + 1e-9]
        if not below:
            return None, ((x, y), f"no floor under [{x:.2f}, {y:.2f}]")
        top = below[-1][0]
        if top < z - self.climb - 1e-9:
            return None, ((x, y), f"a drop of {z - top:.2f} m; the agent steps down at most {self.climb:.2f} m")
        mask = self._band_cells_near(x, y, top)
        if not disk_hits(mask, self.origin, self.cell, np.array([x]), np.array([y]), self.r)[0]:
            return top, None
        return None, self._blocker(x, y, top, mask)

    def _blocker(self, x, y, top, mask):
        """The nearest blocked cell's point, and a step's height when a surface tops it."""
        xs, ys = _centres(self.origin, self.cell, self.width, self.height)
        jj, ii = np.nonzero(mask)
        cx0, cy0 = self.origin[0] + ii * self.cell, self.origin[1] + jj * self.cell
        qx, qy = np.clip(x, cx0, cx0 + self.cell), np.clip(y, cy0, cy0 + self.cell)
        d = (qx - x) ** 2 + (qy - y) ** 2
        near = d < self.r * self.r
        step = None
        for k in np.flatnonzero(near):
            for h, _, _ in self.surfaces_at(float(xs[ii[k]]), float(ys[jj[k]])):
                if top + self.climb < h < top + self.body and (step is None or h < step):
                    step = h
        k = int(np.argmin(d))
        point = (float(qx[k]), float(qy[k]))
        if step is not None:
            return point, f"a step {step - top:.2f} m high; the agent climbs at most {self.climb:.2f} m"
        return point, f"the scene mesh (an obstacle above the floor at z {top:.2f})"

    # ---- the same test over a grid (ground truth) ---------------------------------------

    def _query(self, origin, cell, width, height):
        """Field cell index (or -1 off the field) of each query cell centre, and the centres."""
        qx, qy = np.meshgrid(*_centres(origin, cell, width, height))
        i = np.floor((qx - self.origin[0]) / self.cell).astype(np.int64)
        j = np.floor((qy - self.origin[1]) / self.cell).astype(np.int64)
        inside = (i >= 0) & (i < self.width) & (j >= 0) & (j < self.height)
        return np.where(inside, j * self.width + i, -1).ravel(), qx.ravel(), qy.ravel()

    def walkable(self, origin, cell, width, height):
        """[(height, grade)] float32 (height, width) layers, lowest first: per query cell centre
        the surfaces standable there (stand's test at the centre) that the body can reach from
        the episode's floor (a bed's or a wall's top is standable, but no layer)."""
        fc, qx, qy = self._query(origin, cell, width, height)
        start, stop = self._surf_start[np.maximum(fc, 0)], self._surf_start[np.maximum(fc, 0) + 1]
        count = np.where(fc >= 0, stop - start, 0)
        q = np.repeat(np.arange(len(fc)), count)
        s = np.repeat(start, count) + (np.arange(len(q)) - np.repeat(np.cumsum(count) - count, count))
        reach = self.surf_reach[s]
        q, s = q[reach], s[reach]
        top = self.surf_z[s]
        ok = np.zeros(len(q), dtype=bool)
        a, b = band_of(top, self.climb, self.body)
        n = self.width * self.height
        for level in np.unique(a):
            pick = np.flatnonzero(a == level)
            mask = _band_mask(self.iv, n, level, b[pick[0]]).reshape(self.height, self.width)
            ok[pick] = ~disk_hits(mask, self.origin, self.cell, qx[q[pick]], qy[q[pick]], self.r)
        q, top, grade = q[ok], top[ok], self.surf_grade[s][ok]
        rank = np.arange(len(q)) - np.searchsorted(q, q)  # q is sorted, tops ascend within it
        layers = int(rank.max()) + 1 if len(rank) else 0
        hs, gs = [], []
        for k in range(layers):
            hv = np.full(len(fc), np.nan, dtype=np.float32)
            gv = np.full(len(fc), np.nan, dtype=np.float32)
            m = rank == k
            hv[q[m]], gv[q[m]] = top[m], grade[m]
            hs.append(hv.reshape(height, width))
            gs.append(gv.reshape(height, width))
        if not hs:
            return []
        # A scan's treads are flat triangles: the flight's grade comes from its heights.
        run = run_grades(np.stack(hs), cell, self.climb, self.max_grade)
        return [(h, np.where(np.isnan(h), g, np.maximum(g, r))) for h, g, r in zip(hs, gs, run)]

    def occupancy(self, origin, cell, width, height, z):
        """u8 grid: cells with solid in the body band over the floor at `z`, or whose centre
        has no surface within a climb of z (terrain.Terrain.occupancy's rule)."""
        fc, _, _ = self._query(origin, cell, width, height)
        a, b = band_of(z, self.climb, self.body)
        band = _band_mask(self.iv, self.width * self.height, a, b)
        near = (self.surf_z <= z + self.climb + 1e-9) & (self.surf_z >= z - self.climb - 1e-9)
        floor = np.zeros(self.width * self.height, dtype=bool)
        floor[self.surf_cell[near]] = True
        free = (fc >= 0) & floor[np.maximum(fc, 0)] & ~band[np.maximum(fc, 0)]
        return (~free).astype(np.uint8).reshape(height, width)


# ---- import: are the episodes' starts on a walkable floor? --------------------------------

# What a refused start is, by the motion test's reason.
START_KINDS = (
    ("no floor under", "no walkable floor under the start"),
    ("a drop of", "the start is more than a climb above the floor under it"),
    ("a step", "a step in the agent's body at the start"),
    ("the scene mesh", "the scene mesh in the agent's body at the start"),
)


def check_starts(scenes, sim):
    """[{file, checked, reason?, starts: [{id, walkable, kind?, reason?}]}] for
    [{file, up, starts: [{id, at: [x, y], z}]}] (our frame, z the start's feet height in the
    file): each start put through the motion test (Field.stand) on the scene's field."""
    import mesh_scene

    out = []
    for scene in scenes:
        path, up = scene["file"], scene.get("up", "y")
        entry = {"file": path, "checked": False, "starts": []}
        try:
            folder, meta = mesh_scene._converted(path, up, 0.0, [])
        except Exception as err:  # an unreadable scene is reported, not fatal to the import
            entry["reason"] = f"{type(err).__name__}: {err}"
            out.append(entry)
            continue
        x0, y0, x1, y1 = meta["bounds_min"][0], meta["bounds_min"][1], meta["bounds_max"][0], meta["bounds_max"][1]
        origin = (x0 - CELL_M, y0 - CELL_M)
        width = math.ceil((x1 - x0) / CELL_M - 1e-6) + 2
        height = math.ceil((y1 - y0) / CELL_M - 1e-6) + 2

        def triangles():
            with np.load(os.path.join(folder, "triangles.npz")) as saved:
                return saved["vertices"].astype(np.float64), saved["faces"].astype(np.int64)

        field = cached_field(folder, triangles, 0.0, origin, width, height, sim)
        entry["checked"] = True
        entry["floors"] = field.floors
        for start in scene["starts"]:
            x, y = float(start["at"][0]), float(start["at"][1])
            _, why = field.stand(x, y, float(start["z"]))
            row = {"id": start["id"], "walkable": why is None}
            if why is not None:
                row["reason"] = why[1]
                row["kind"] = next((k for p, k in START_KINDS if why[1].startswith(p)), why[1])
            entry["starts"].append(row)
        out.append(entry)
    return out


def check_starts_json(text):
    """check_starts over JSON {scenes, sim} (the importer calls this)."""
    request = json.loads(text)
    sim = {"max_climb_m": 0.2, "agent_height_m": 1.5, "agent_radius_m": 0.1, "max_slope_deg": 45.0}
    sim.update(request.get("sim") or {})
    return json.dumps(check_starts(request["scenes"], sim))
