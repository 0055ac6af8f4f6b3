"""The solid boxes of a house with storeys: the slab under each upper storey's rooms with the
stairwell cut out, the stairs' blocks, and a railing round each stairwell except its arrival
edge. Pure Python (no pybullet), like world_layout.py, which calls `parse_storeys` and
`solids`.

Heights (contract "World contract", docs of issue 25): the slab of storey k >= 1 spans
[z_{k-1} + wall height, z_k] under the rooms of storey k minus the footprint of every block of
the stairs arriving at storey k; a stair block is solid from its lower floor to its top; a
railing is RAILING_HEIGHT_M tall on the upper floor, RAILING_THICKNESS_M thick, just outside
the stairwell: a handrail RAIL_DEPTH_M deep on posts at most POST_SPACING_M apart, so a camera
below the handrail sees down the stairwell between the posts, as through a real balustrade
(a solid box hid the stairs down from everywhere but the arrival edge).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

RAILING_HEIGHT_M = 0.9
RAILING_THICKNESS_M = 0.05
RAIL_DEPTH_M = 0.05
POST_SPACING_M = 0.5
# The least slab between a storey's walls and the floor above (engine/scenario/storeys_check.rs).
SLAB_MIN_M = 0.05
STOREYS_MAX = 8
EPS = 1e-9


@dataclass(frozen=True)
class Solid:
    """An axis-aligned box [x0, x1] x [y0, y1] x [z0, z1] that is not a wall or an object."""

    kind: str  # "slab" | "step" | "landing" | "railing"
    x0: float
    y0: float
    x1: float
    y1: float
    z0: float
    z1: float
    storey: int  # slab, railing: the storey it floors or guards; step, landing: the stair's foot
    what: str  # how a blocked move names it
    room: int = -1  # slab: index into layout.rooms of the room it floors
    grade: float = 0.0  # step: rise / tread; 0 on slabs and landings

    @property
    def walkable(self):
        """Whether its top is a floor the agent may stand on (railings are not)."""
        return self.kind != "railing"


def parse_storeys(raw, wall_height):
    """Floor heights from `world.storeys` ([{z}], the first 0); absent: one storey at 0."""
    if raw is None:
        return (0.0,)
    if not isinstance(raw, list) or not raw:
        raise ValueError("world.storeys: expected a non-empty list of {z: metres}")
    if len(raw) > STOREYS_MAX:
        raise ValueError(f"world.storeys: at most {STOREYS_MAX} storeys, got {len(raw)}")
    zs = []
    for i, s in enumerate(raw):
        where = f"world.storeys[{i}]"
        if not isinstance(s, dict) or set(s) != {"z"}:
            raise ValueError(f"{where}: expected {{z: metres}}, got {s!r}")
        z = s["z"]
        if isinstance(z, bool) or not isinstance(z, (int, float)) or not math.isfinite(z):
            raise ValueError(f"{where}.z: expected a finite number, got {z!r}")
        z = float(z)
        if i == 0 and z != 0.0:
            raise ValueError(f"{where}.z: the lowest storey's floor is z = 0, got {z}")
        if i > 0 and z < zs[-1] + wall_height + SLAB_MIN_M - EPS:
            raise ValueError(
                f"{where}.z: {z} is less than the storey below ({zs[-1]}) plus the wall height ({wall_height}) and a {SLAB_MIN_M} m slab"
            )
        zs.append(z)
    return tuple(zs)


def _distinct(values, tol=1e-6):
    """Sorted values with those within `tol` of the previous kept one dropped."""
    out = []
    for v in values:
        if not out or v - out[-1] > tol:
            out.append(v)
        elif v == values[-1]:
            out[-1] = v  # keep the outer edge exact
    return out


def rect_minus(rect, holes):
    """(x0, y0, x1, y1) minus the union of `holes` as disjoint rectangles: cut on every hole
    edge, keep the cells no hole covers, merge cells along x, then rows with equal spans."""
    x0, y0, x1, y1 = rect
    cut = [h for h in holes if h[0] < x1 - EPS and h[2] > x0 + EPS and h[1] < y1 - EPS and h[3] > y0 + EPS]
    if not cut:
        return [tuple(rect)]
    # Edges a float rounding apart are one edge: adjacent stair blocks meet at 2.7699999999999996
    # and 2.7700000000000005, and the zero-width cell between them would be a slab sliver
    # across the stairwell that blocks the agent's head.
    xs = _distinct(sorted({x0, x1, *(min(max(v, x0), x1) for h in cut for v in (h[0], h[2]))}))
    ys = _distinct(sorted({y0, y1, *(min(max(v, y0), y1) for h in cut for v in (h[1], h[3]))}))
    rows = []
    for j in range(len(ys) - 1):
        my = (ys[j] + ys[j + 1]) / 2.0
        spans = []
        for i in range(len(xs) - 1):
            mx = (xs[i] + xs[i + 1]) / 2.0
            if any(h[0] - 1e-6 < mx < h[2] + 1e-6 and h[1] - 1e-6 < my < h[3] + 1e-6 for h in cut):
                continue
            if spans and abs(spans[-1][1] - xs[i]) <= EPS:
                spans[-1][1] = xs[i + 1]
            else:
                spans.append([xs[i], xs[i + 1]])
        rows.append((ys[j], ys[j + 1], [tuple(s) for s in spans]))
    out, open_ = [], {}
    for ry0, ry1, spans in rows:
        nxt = {}
        for s in spans:
            nxt[s] = (open_.pop(s, (ry0,))[0], ry1)  # a span open since the row below grows
        out.extend((s[0], a, s[1], b) for s, (a, b) in open_.items())
        open_ = nxt
    out.extend((s[0], a, s[1], b) for s, (a, b) in open_.items())
    return sorted(out, key=lambda r: (r[1], r[0]))


def _inside(rects, x, y):
    return any(r[0] < x < r[2] and r[1] < y < r[3] for r in rects)


def boundary_edges(rects):
    """The outline of a union of rectangles as (axis, const, lo, hi, outside): axis 'x' is a
    line x = const, 'y' a line y = const; `outside` (+1 / -1) is the side off the union."""
    xs = sorted({v for r in rects for v in (r[0], r[2])})
    ys = sorted({v for r in rects for v in (r[1], r[3])})
    edges = []
    for axis, lines, spans in (("x", xs, ys), ("y", ys, xs)):
        for c in lines:
            run = None
            for a, b in zip(spans, spans[1:]):
                m = (a + b) / 2.0
                pt = (lambda off: (c + off, m)) if axis == "x" else (lambda off: (m, c + off))
                lo_in, hi_in = _inside(rects, *pt(-1e-6)), _inside(rects, *pt(1e-6))
                side = 0 if lo_in == hi_in else (1 if lo_in else -1)
                if run and run[4] == side and abs(run[3] - a) <= EPS:
                    run[3] = b
                    continue
                if run and run[4]:
                    edges.append(tuple(run))
                run = [axis, c, a, b, side]
            if run and run[4]:
                edges.append(tuple(run))
    return edges


def _railings(stair, blocks, z_upper, storey):
    """Railing boxes just outside the stairwell of `stair`, every edge but the arrival one."""
    well = [(b.min[0], b.min[1], b.max[0], b.max[1]) for b in blocks]
    top, d = stair.top(), stair.last_direction()
    arrival = ("x", top[0]) if d[0] != 0.0 else ("y", top[1])
    t = RAILING_THICKNESS_M
    out = []
    for axis, c, lo, hi, side in boundary_edges(well):
        if axis == arrival[0] and abs(c - arrival[1]) <= 1e-6:
            continue
        band = (c, c + t) if side > 0 else (c - t, c)
        mid = (band[0] + band[1]) / 2.0

        def extend(end, sign):
            # Close convex corners; not into the well or past the open arrival line.
            probe = end + sign * t / 2.0
            pt = (mid, probe) if axis == "x" else (probe, mid)
            on_arrival = arrival[0] != axis and abs(end - arrival[1]) <= 1e-6
            return end if on_arrival or _inside(well, *pt) else end + sign * t

        a, b = extend(lo, -1.0), extend(hi, 1.0)
        what = f"the railing round the stairwell of world.stairs[{stair.index}]"
        top = z_upper + RAILING_HEIGHT_M

        def box(u0, u1):
            return (band[0], u0, band[1], u1) if axis == "x" else (u0, band[0], u1, band[1])

        out.append(Solid("railing", *box(a, b), top - RAIL_DEPTH_M, top, storey, what))
        n = max(1, math.ceil((b - a) / POST_SPACING_M - EPS))
        for i in range(n + 1):
            u = min(max(a + i * (b - a) / n - t / 2.0, a), b - t)
            out.append(Solid("railing", *box(u, u + t), z_upper, top - RAIL_DEPTH_M, storey, what))
    return out


def solids(rooms, storeys, stairs, wall_height):
    """Every slab, stair block and railing of the house, in build order: slabs (storey, then
    room order), then per staircase its blocks and its railings."""
    wells = {k: [] for k in range(len(storeys))}
    per_stair = []
    for s in stairs:
        z0, z1 = storeys[s.storey], storeys[s.storey + 1]
        blocks = s.blocks(z1 - z0)
        per_stair.append((s, blocks, z0, z1))
        wells[s.storey + 1].extend((b.min[0], b.min[1], b.max[0], b.max[1]) for b in blocks)
    out = []
    for k in range(1, len(storeys)):
        bottom = storeys[k - 1] + wall_height
        for ri, r in enumerate(rooms):
            if r.storey != k:
                continue
            for piece in rect_minus((r.x0, r.y0, r.x1, r.y1), wells[k]):
                out.append(Solid("slab", *piece, bottom, storeys[k], k, f"the floor of '{r.name}' (storey {k})", room=ri))
    for s, blocks, z0, z1 in per_stair:
        rise = (z1 - z0) / max(s.steps, 1)
        for i, b in enumerate(blocks):
            kind = "landing" if b.landing else "step"
            what = f"the landing of world.stairs[{s.index}]" if b.landing else f"step {i + 1} of world.stairs[{s.index}]"
            grade = 0.0 if b.landing else rise / s.tread
            out.append(Solid(kind, b.min[0], b.min[1], b.max[0], b.max[1], z0, z0 + b.top, s.storey, what, grade=grade))
        out.extend(_railings(s, blocks, z1, s.storey + 1))
    return out
