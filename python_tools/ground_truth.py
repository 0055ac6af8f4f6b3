"""The evaluator's view of a world (world.open_world returns it next to the agent's World):
the object list, the true occupancy and the standable surfaces, built from the same
footprints and terrain that move the agent, then independent of it."""

from __future__ import annotations

import math

from footprint import rasterize
from world_layout import EPS_M


class GroundTruth:
    """Evaluation only: the object list and the true occupancy of one world. Built by
    `open_world` from the same footprints that block the agent, then independent of it."""

    def __init__(self, bounds, footprints, objects, terrain=None, storeys=False):
        self._bounds = bounds
        self._footprints = footprints
        self._objects = objects
        # terrain.Terrain for gt_walkable; with `storeys` it also decides gt_occupancy.
        self._terrain = terrain
        self._storeys = storeys

    def has_storeys(self):
        """The world has more than one floor: score over gt_walkable, not the flat map."""
        return bool(self._storeys)

    def gt_objects(self):
        return [dict(o, at=list(o["at"]), half_extents=list(o["half_extents"]), z=o.get("z", 0.0)) for o in self._objects]

    def _grid(self, cell_m, what):
        if isinstance(cell_m, bool) or not isinstance(cell_m, (int, float)) or not cell_m > 0:
            raise ValueError(f"{what}: cell_m must be a positive number, got {cell_m!r}")
        cell = float(cell_m)
        bx0, by0, bx1, by1 = self._bounds
        width = math.ceil((bx1 - bx0) / cell - EPS_M) + 2
        height = math.ceil((by1 - by0) / cell - EPS_M) + 2
        return cell, [bx0 - cell, by0 - cell], width, height

    def gt_occupancy(self, cell_m, z=0.0):
        """Cells an obstacle overlaps. In a house with storeys: the obstacles in the body band
        over the floor at height `z` (the ground floor by default), and the cells with no floor
        within a climb of z (the stairwell seen from above)."""
        cell, origin, width, height = self._grid(cell_m, "gt_occupancy")
        if self._storeys:
            grid = self._terrain.occupancy(origin, cell, width, height, float(z))
        else:
            grid = rasterize(self._footprints, origin, cell, width, height)
        return {"width": width, "height": height, "origin": origin, "cell_m": cell, "data": grid.tobytes()}

    def gt_walkable(self, cell_m):
        """The standable surfaces per cell centre, lowest first (contract "World contract"):
        {width, height, origin, cell_m, layers: [{height, grade}]}, f32 little-endian bytes,
        NaN where a layer has no surface; the grid of gt_occupancy."""
        cell, origin, width, height = self._grid(cell_m, "gt_walkable")
        layers = self._terrain.walkable(origin, cell, width, height)
        return {
            "width": width,
            "height": height,
            "origin": origin,
            "cell_m": cell,
            "layers": [{"height": h.astype("<f4").tobytes(), "grade": g.astype("<f4").tobytes()} for h, g in layers],
        }
