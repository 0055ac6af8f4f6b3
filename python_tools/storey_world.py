"""The pybullet side of a house with storeys (world.py calls these): the bodies of its slabs,
stair blocks and railings, and the Terrain that moves the body over them.

Slabs are drawn in the floor colour of the room they floor (in a furnished world the room's
textured floor lies on them, so the box stops just under it); stair blocks and railings get
fixed colours. None of them is labelled: in segmentation they are structure, like walls.
"""

from __future__ import annotations

import math
from footprint import Rect
from terrain import Surface, Terrain

STEP_COLOR = (0.62, 0.55, 0.47)
LANDING_COLOR = (0.58, 0.52, 0.45)
RAILING_COLOR = (0.35, 0.3, 0.26)
# Gap between a slab box's top and the textured floor quad drawn at the floor's height, so
# the two faces do not fight in the depth buffer.
TEXTURED_FLOOR_GAP_M = 0.002


def build_solids(box, lay, textured):
    """Create the bodies of `lay.solids` with `box(half, rgb, centre)`; returns the
    obstacles [(footprint with its z range, description, is_step)]."""
    obstacles = []
    for s in lay.solids:
        hx, hy = (s.x1 - s.x0) / 2.0, (s.y1 - s.y0) / 2.0
        z1 = s.z1 - TEXTURED_FLOOR_GAP_M if (textured and s.kind == "slab") else s.z1
        if s.kind == "slab":
            rgb = lay.rooms[s.room].floor_color
        elif s.kind == "railing":
            rgb = RAILING_COLOR
        else:
            rgb = STEP_COLOR if s.kind == "step" else LANDING_COLOR
        box([hx, hy, (z1 - s.z0) / 2.0], rgb, [s.x0 + hx, s.y0 + hy, (s.z0 + z1) / 2.0])
        fp = Rect(s.x0 + hx, s.y0 + hy, hx, hy, 0.0, s.z0, s.z1)
        obstacles.append((fp, s.what, s.kind in ("step", "landing")))
    return obstacles


def surfaces_of(lay):
    """Walkable tops: the ground storey's rooms at their floor, every slab and stair block."""
    out = [Surface(r.x0, r.y0, r.x1, r.y1, r.z) for r in lay.rooms if r.storey == 0]
    out += [Surface(s.x0, s.y0, s.x1, s.y1, s.z1, s.grade) for s in lay.solids if s.walkable]
    return out


def terrain(lay, obstacles, sim):
    """The Terrain of a house with storeys; `obstacles` are world.py's (footprint,
    description) pairs of walls and objects plus build_solids' triples. A multi-floor scan
    brings its own (mesh_scene.MeshScene.terrain)."""
    if hasattr(lay, "terrain"):
        return lay.terrain()
    triples = [o if len(o) == 3 else (o[0], o[1], False) for o in obstacles]
    return Terrain(surfaces_of(lay), triples, sim["agent_radius_m"], sim["max_climb_m"], sim["agent_height_m"])


def flat_terrain(lay, obstacles, sim):
    """A one-storey world (or a scan) as a Terrain: floors at 0 (the rooms, or the scan's
    bounds), every obstacle unbounded in z, so its test is world.py's flat disk test."""
    rooms = getattr(lay, "rooms", None)
    if rooms:
        floors = [Surface(r.x0, r.y0, r.x1, r.y1, 0.0) for r in rooms]
    else:
        x0, y0, x1, y1 = lay.bounds()
        floors = [Surface(x0, y0, x1, y1, 0.0)]
    unbounded = [(_Unbounded(fp), what, False) for fp, what in obstacles]
    return Terrain(floors, unbounded, sim["agent_radius_m"], sim["max_climb_m"], sim["agent_height_m"])


class _Unbounded:
    """A footprint seen as unbounded in z (a scan's free space has no z range to replace)."""

    z0, z1 = -math.inf, math.inf

    def __init__(self, fp):
        self._fp = fp

    def __getattr__(self, name):
        return getattr(self._fp, name)
