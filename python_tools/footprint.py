"""2-D floor footprints of obstacles, shared by agent collision and ground-truth occupancy.

The agent is a disk moving on the floor, so a top-down footprint test is exact for vertical
prisms (walls, boxes, cylinders) and conservative for meshes (their collision AABB in the
object's own frame, rotated with the object). Using the same footprints for collision and
for `gt_occupancy` keeps what blocks the agent and what evaluation calls occupied identical.

Each footprint also carries the z range [z0, z1] of the prism it is the floor plan of
(unbounded unless given). A one-storey world never reads it (every footprint blocks); a house
with storeys blocks the body only where the range meets its height band (terrain.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# Overlaps thinner than this are treated as touching, not occupying (float noise on cell edges).
TOUCH_EPS_M = 1e-6


@dataclass(frozen=True)
class Rect:
    """Oriented rectangle: centre, half extents in its own frame, yaw CCW from +x."""

    cx: float
    cy: float
    hx: float
    hy: float
    yaw_rad: float = 0.0
    z0: float = -math.inf
    z1: float = math.inf

    def disk_hits(self, x, y, r):
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        dx, dy = x - self.cx, y - self.cy
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        qx = lx - max(-self.hx, min(self.hx, lx))
        qy = ly - max(-self.hy, min(self.hy, ly))
        return qx * qx + qy * qy < r * r

    def disk_hits_grid(self, x, y, r):
        """`disk_hits` over numpy arrays of centres (the same arithmetic, elementwise)."""
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        dx, dy = x - self.cx, y - self.cy
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        qx = lx - np.clip(lx, -self.hx, self.hx)
        qy = ly - np.clip(ly, -self.hy, self.hy)
        return qx * qx + qy * qy < r * r

    def closest_point(self, x, y):
        """The point of the rectangle nearest (x, y) (on its edge when (x, y) is outside)."""
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        dx, dy = x - self.cx, y - self.cy
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        qx = max(-self.hx, min(self.hx, lx))
        qy = max(-self.hy, min(self.hy, ly))
        return (self.cx + c * qx - s * qy, self.cy + s * qx + c * qy)

    def world_half_extents(self):
        c, s = abs(math.cos(self.yaw_rad)), abs(math.sin(self.yaw_rad))
        return (c * self.hx + s * self.hy, s * self.hx + c * self.hy)

    def cells_overlap(self, x0, y0, x1, y1):
        """Boolean array: does each axis-aligned cell [x0,x1]x[y0,y1] overlap the rectangle?

        Separating-axis test with the cell axes and the rectangle axes.
        """
        ex, ey = self.world_half_extents()
        sep = (x0 >= self.cx + ex - TOUCH_EPS_M) | (x1 <= self.cx - ex + TOUCH_EPS_M)
        sep |= (y0 >= self.cy + ey - TOUCH_EPS_M) | (y1 <= self.cy - ey + TOUCH_EPS_M)
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        mx, my = (x0 + x1) / 2.0 - self.cx, (y0 + y1) / 2.0 - self.cy
        hw, hh = (x1 - x0) / 2.0, (y1 - y0) / 2.0
        for (ax, ay), half in (((c, s), self.hx), ((-s, c), self.hy)):
            centre = mx * ax + my * ay
            cell_half = hw * abs(ax) + hh * abs(ay)
            sep |= np.abs(centre) >= half + cell_half - TOUCH_EPS_M
        return ~sep


@dataclass(frozen=True)
class Circle:
    cx: float
    cy: float
    r: float
    z0: float = -math.inf
    z1: float = math.inf

    def disk_hits(self, x, y, r):
        return math.hypot(x - self.cx, y - self.cy) < self.r + r

    def disk_hits_grid(self, x, y, r):
        return np.hypot(x - self.cx, y - self.cy) < self.r + r

    def closest_point(self, x, y):
        d = math.hypot(x - self.cx, y - self.cy)
        if d <= self.r:
            return (x, y)
        return (self.cx + (x - self.cx) * self.r / d, self.cy + (y - self.cy) * self.r / d)

    def world_half_extents(self):
        return (self.r, self.r)

    def cells_overlap(self, x0, y0, x1, y1):
        qx = np.clip(self.cx, x0, x1) - self.cx
        qy = np.clip(self.cy, y0, y1) - self.cy
        return qx * qx + qy * qy < (self.r - TOUCH_EPS_M) ** 2


def rasterize(footprints, origin, cell_m, width, height):
    """u8 grid (row = y index) with 1 where a cell overlaps any footprint."""
    grid = np.zeros((height, width), dtype=np.uint8)
    ox, oy = origin
    for fp in footprints:
        ex, ey = fp.world_half_extents()
        i0 = max(0, int(math.floor((fp.cx - ex - ox) / cell_m)) - 1)
        i1 = min(width, int(math.ceil((fp.cx + ex - ox) / cell_m)) + 1)
        j0 = max(0, int(math.floor((fp.cy - ey - oy) / cell_m)) - 1)
        j1 = min(height, int(math.ceil((fp.cy + ey - oy) / cell_m)) + 1)
        if i0 >= i1 or j0 >= j1:
            continue
        ii, jj = np.meshgrid(np.arange(i0, i1), np.arange(j0, j1))
        x0, y0 = ox + ii * cell_m, oy + jj * cell_m
        hit = fp.cells_overlap(x0, y0, x0 + cell_m, y0 + cell_m)
        grid[j0:j1, i0:i1] |= hit.astype(np.uint8)
    return grid
