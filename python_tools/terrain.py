"""Where the body can stand in a house with storeys: the walkable surfaces (floors, slabs,
stair blocks) and the obstacles with their z ranges, one motion test for moving, starting and
the ground truth, so what the oracle calls walkable and what the agent can stand on agree.

The motion test at a point (x, y) for a body whose feet are at z (contract "World contract"):
  - support: the highest walkable top under the centre with top <= z + max_climb; none, or one
    below z - max_climb (a drop), refuses the point;
  - clearance: the agent's disk must not hit an obstacle whose z range overlaps the body band
    (support + max_climb, support + agent_height).
A one-storey world is the same test with every obstacle unbounded in z and the rooms as
floors at 0 (terrain.flat), which is exactly world.py's old disk test inside the house.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from footprint import rasterize

# Heights computed from the same rise in different ways differ by float noise; a millimetre
# of a micron is far below any step.
Z_EPS = 1e-9
# A cell centre on a surface's edge stands on it (the motion test's own tolerance).
EDGE_EPS = 1e-6


@dataclass(frozen=True)
class Surface:
    x0: float
    y0: float
    x1: float
    y1: float
    top: float
    grade: float = 0.0

    def under(self, x, y):
        return self.x0 - EDGE_EPS <= x <= self.x1 + EDGE_EPS and self.y0 - EDGE_EPS <= y <= self.y1 + EDGE_EPS


class Terrain:
    """`surfaces`: Surface list; `obstacles`: (footprint with z0/z1, description, is_step)."""

    def __init__(self, surfaces, obstacles, radius, climb, height):
        self.surfaces = list(surfaces)
        self.obstacles = list(obstacles)
        self.r, self.climb, self.height = float(radius), float(climb), float(height)

    # ---- the motion test at one point ---------------------------------------------------

    def support(self, x, y, z):
        """(top, grade) of the highest walkable top under (x, y) within a climb of z, or None."""
        best = None
        for s in self.surfaces:
            if s.top <= z + self.climb + Z_EPS and s.under(x, y) and (best is None or s.top > best.top):
                best = s
        return None if best is None else (best.top, best.grade)

    def _in_band(self, fp, support):
        return fp.z0 < support + self.height and fp.z1 > support + self.climb

    def blocker(self, x, y, support):
        """(contact point, reason) for the first obstacle the disk at (x, y) hits in the body
        band above `support`, else None."""
        for fp, what, is_step in self.obstacles:
            if self._in_band(fp, support) and fp.disk_hits(x, y, self.r):
                if is_step:
                    what = f"a step {fp.z1 - support:.2f} m high; the agent climbs at most {self.climb:.2f} m"
                return fp.closest_point(x, y), what
        return None

    def stand(self, x, y, z):
        """(new feet z, None) where a body at z may stand at (x, y), else (None, (contact
        point, reason))."""
        found = self.support(x, y, z)
        if found is None:
            return None, ((x, y), f"no floor under [{x:.2f}, {y:.2f}]")
        top = found[0]
        if top < z - self.climb - Z_EPS:
            return None, ((x, y), f"a drop of {z - top:.2f} m; the agent steps down at most {self.climb:.2f} m")
        hit = self.blocker(x, y, top)
        if hit is not None:
            return None, hit
        return top, None

    # ---- the same test over a grid ------------------------------------------------------

    @staticmethod
    def _window(x0, y0, x1, y1, origin, cell, width, height):
        """Slices of the grid whose cell centres may lie in [x0, x1] x [y0, y1]."""
        i0 = max(0, int(math.floor((x0 - origin[0]) / cell - 0.5)) - 1)
        i1 = min(width, int(math.ceil((x1 - origin[0]) / cell - 0.5)) + 2)
        j0 = max(0, int(math.floor((y0 - origin[1]) / cell - 0.5)) - 1)
        j1 = min(height, int(math.ceil((y1 - origin[1]) / cell - 0.5)) + 2)
        return (slice(j0, max(j0, j1)), slice(i0, max(i0, i1)))

    def walkable(self, origin, cell, width, height):
        """[(height, grade)] float32 (height, width) arrays, lowest layer first: per cell centre
        the standable surfaces (NaN where a layer has none)."""
        xs = origin[0] + (np.arange(width) + 0.5) * cell
        ys = origin[1] + (np.arange(height) + 0.5) * cell
        X, Y = np.meshgrid(xs, ys)
        covers = []
        for s in self.surfaces:
            win = self._window(s.x0, s.y0, s.x1, s.y1, origin, cell, width, height)
            x, y = X[win], Y[win]
            m = (x >= s.x0 - EDGE_EPS) & (x <= s.x1 + EDGE_EPS) & (y >= s.y0 - EDGE_EPS) & (y <= s.y1 + EDGE_EPS)
            covers.append((s, win, m))
        hits = []
        for fp, _, _ in self.obstacles:
            ex, ey = fp.world_half_extents()
            win = self._window(fp.cx - ex - self.r, fp.cy - ey - self.r, fp.cx + ex + self.r, fp.cy + ey + self.r, origin, cell, width, height)
            x, y = X[win], Y[win]
            if hasattr(fp, "disk_hits_grid"):
                m = fp.disk_hits_grid(x, y, self.r)
            elif hasattr(fp, "blocked"):  # a mesh scene's free space: a grid of blocked cells
                m = _cells_hit(fp, x, y, self.r)
            else:
                m = np.vectorize(lambda a, b: fp.disk_hits(a, b, self.r), otypes=[bool])(x, y)
            hits.append((fp, win, m))
        values, grades = [], []
        for level in sorted({s.top for s in self.surfaces}):
            sup = np.full((height, width), -np.inf)
            grade = np.zeros((height, width))
            for s, win, m in covers:
                if s.top > level + self.climb + Z_EPS:
                    continue
                better = m & (s.top > sup[win])
                sup[win][better] = s.top
                grade[win][better] = s.grade
            ok = sup >= level - self.climb - Z_EPS
            for fp, win, m in hits:
                band = (fp.z0 < sup[win] + self.height) & (fp.z1 > sup[win] + self.climb)
                ok[win] &= ~(m & band)
            values.append(np.where(ok, sup, np.inf))
            grades.append(grade)
        if not values:
            return []
        v, g = np.stack(values), np.stack(grades)
        order = np.argsort(v, axis=0, kind="stable")
        v, g = np.take_along_axis(v, order, 0), np.take_along_axis(g, order, 0)
        # Several levels reach the same support (a step within a climb of the next): keep one.
        dup = np.zeros_like(v, dtype=bool)
        with np.errstate(invalid="ignore"):  # inf - inf where both layers are empty
            dup[1:] = np.isfinite(v[1:]) & (np.abs(v[1:] - v[:-1]) <= 1e-6)
        v[dup] = np.inf
        order = np.argsort(v, axis=0, kind="stable")
        v, g = np.take_along_axis(v, order, 0), np.take_along_axis(g, order, 0)
        layers = int(np.isfinite(v).sum(axis=0).max()) if v.size else 0
        out = []
        for k in range(layers):
            finite = np.isfinite(v[k])
            out.append((np.where(finite, v[k], np.nan).astype(np.float32), np.where(finite, g[k], np.nan).astype(np.float32)))
        return out

    def occupancy(self, origin, cell, width, height, z):
        """u8 grid: cells an obstacle in the body band over the floor at `z` overlaps, or whose
        centre offers no floor within a climb of z (a house with storeys' gt_occupancy)."""
        fps = [fp for fp, _, _ in self.obstacles if self._in_band(fp, z)]
        grid = rasterize(fps, origin, cell, width, height)
        xs = origin[0] + (np.arange(width) + 0.5) * cell
        ys = origin[1] + (np.arange(height) + 0.5) * cell
        X, Y = np.meshgrid(xs, ys)
        sup = np.full((height, width), -np.inf)
        for s in self.surfaces:
            if s.top <= z + self.climb + Z_EPS:
                m = (X >= s.x0 - EDGE_EPS) & (X <= s.x1 + EDGE_EPS) & (Y >= s.y0 - EDGE_EPS) & (Y <= s.y1 + EDGE_EPS)
                sup = np.where(m, np.maximum(sup, s.top), sup)
        grid[sup < z - self.climb - Z_EPS] = 1
        return grid


def _cells_hit(free, x, y, r):
    """mesh_scene.FreeSpace.disk_hits over arrays of centres: a blocked cell (off its grid
    counts as blocked) whose nearest point lies closer than r, the same arithmetic."""
    c, (ox, oy) = free.cell, free.origin
    h, w = free.blocked.shape
    i0 = np.floor((x - ox) / c).astype(np.int64)
    j0 = np.floor((y - oy) / c).astype(np.int64)
    k = int(math.ceil(r / c)) + 1
    hit = np.zeros(np.shape(x), dtype=bool)
    for dj in range(-k, k + 1):
        for di in range(-k, k + 1):
            i, j = i0 + di, j0 + dj
            cx0, cy0 = ox + i * c, oy + j * c
            qx = np.clip(x, cx0, cx0 + c) - x
            qy = np.clip(y, cy0, cy0 + c) - y
            near = qx * qx + qy * qy < r * r
            inside = (i >= 0) & (i < w) & (j >= 0) & (j < h)
            blocked = np.ones(np.shape(x), dtype=bool)
            blocked[inside] = free.blocked[j[inside], i[inside]]
            hit |= near & blocked
    return hit
