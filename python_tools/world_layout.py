"""Scenario `world:` dict -> validated layout: rooms, wall segments, door cuts, object specs.

Pure Python (no pybullet) so the spec rules can be tested and reused without a simulator.
Every error is a ValueError whose message starts with the path of the offending field
(`world.doors[0]: ...`), because scenario authors fix YAML, not Python.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

from stairs import parse_stair
from storey_layout import parse_storeys, solids

# Tolerance for "this point lies on that line" and interval arithmetic, in metres. Scenario
# coordinates are hand-written decimals, so anything tighter would reject 0.1 + 0.2.
EPS_M = 1e-6

WALL_DEFAULTS = {"height": 2.5, "thickness": 0.1, "color": [0.85, 0.85, 0.8]}
DEFAULT_OBJECT_COLOR = [0.5, 0.5, 0.5]

# Floor tints per room type, so rooms are distinguishable in RGB; unknown types cycle a palette.
FLOOR_TINTS = {
    "living_room": [0.62, 0.5, 0.36],
    "kitchen": [0.7, 0.7, 0.72],
    "bedroom": [0.55, 0.42, 0.45],
    "bathroom": [0.75, 0.8, 0.85],
    "hallway": [0.5, 0.48, 0.44],
    "office": [0.45, 0.5, 0.4],
    "dining_room": [0.58, 0.45, 0.32],
}
FLOOR_PALETTE = [[0.55, 0.5, 0.42], [0.45, 0.5, 0.55], [0.5, 0.55, 0.45], [0.58, 0.48, 0.5]]


@dataclass(frozen=True)
class Room:
    name: str
    type: str
    x0: float
    y0: float
    x1: float
    y1: float
    floor_color: tuple
    storey: int = 0
    z: float = 0.0  # its storey's floor height


@dataclass(frozen=True)
class WallSegment:
    """An axis-aligned wall box: [x0,x1] x [y0,y1] on the floor of its storey (at z),
    `height` tall."""

    x0: float
    y0: float
    x1: float
    y1: float
    storey: int = 0
    z: float = 0.0


@dataclass(frozen=True)
class ObjectSpec:
    index: int
    category: str
    kind: str  # "box" | "cylinder" | "mesh" | "model" (a furniture library model)
    x: float
    y: float
    yaw_rad: float
    color: tuple | None
    size: tuple = ()  # box: (sx, sy, sz)
    radius: float = 0.0  # cylinder
    height: float = 0.0  # cylinder
    mesh_path: str = ""  # mesh: absolute path
    scale: float = 1.0  # mesh, model
    model_id: str = ""  # model: catalog id in the furniture library
    storey: int = 0
    z: float = 0.0  # its storey's floor height, where it stands

    def extents(self):
        """Full extents (sx, sy, sz) of a box or cylinder (what a library model standing in
        for it is sized to), else None."""
        if self.kind == "box":
            return tuple(self.size)
        if self.kind == "cylinder":
            return (2.0 * self.radius, 2.0 * self.radius, self.height)
        return tuple(self.size) if self.size else None


@dataclass
class Layout:
    wall_height: float
    wall_thickness: float
    wall_color: tuple
    rooms: list = field(default_factory=list)
    walls: list = field(default_factory=list)
    objects: list = field(default_factory=list)
    furniture: str = "primitives"  # | "library": boxes and cylinders drawn as library models
    furniture_seed: int = 0  # draws the library models (the scenario seed)
    storeys: tuple = (0.0,)  # floor heights, lowest first
    stairs: list = field(default_factory=list)  # stairs.StairSpec
    solids: list = field(default_factory=list)  # storey_layout.Solid: slabs, stair blocks, railings

    @property
    def multi_storey(self):
        """More than one storey: motion and sensors follow the floor height. A world without
        `storeys` keeps the flat model, unchanged."""
        return len(self.storeys) > 1

    def bounds(self):
        """(x0, y0, x1, y1) of the rooms' union, including the outer walls' thickness."""
        t = self.wall_thickness / 2.0
        return (
            min(r.x0 for r in self.rooms) - t,
            min(r.y0 for r in self.rooms) - t,
            max(r.x1 for r in self.rooms) + t,
            max(r.y1 for r in self.rooms) + t,
        )

    def room_at(self, x, y):
        for r in self.rooms:
            if r.x0 - EPS_M <= x <= r.x1 + EPS_M and r.y0 - EPS_M <= y <= r.y1 + EPS_M:
                return r
        return None


def _number(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: expected a finite number, got {value!r}")
    return float(value)


def _positive(value, where):
    v = _number(value, where)
    if v <= 0.0:
        raise ValueError(f"{where}: must be > 0, got {v}")
    return v


def _vec(value, n, where):
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ValueError(f"{where}: expected a list of {n} numbers, got {value!r}")
    return tuple(_number(v, f"{where}[{i}]") for i, v in enumerate(value))


def _color(value, where):
    c = _vec(value, 3, where)
    if any(v < 0.0 or v > 1.0 for v in c):
        raise ValueError(f"{where}: colour components must be in 0..1, got {list(c)}")
    return c


def _mapping(value, where):
    if not isinstance(value, dict):
        raise ValueError(f"{where}: expected a mapping, got {type(value).__name__}")
    return value


def _require(d, key, where):
    if key not in d:
        raise ValueError(f"{where}: missing required key '{key}'")
    return d[key]


def _storey(d, where, storeys):
    """The storey index `d` names (0 when absent) and its floor height."""
    k = d.get("storey", 0)
    if isinstance(k, bool) or not isinstance(k, int) or not 0 <= k < len(storeys):
        raise ValueError(f"{where}.storey: storey {k!r} does not exist (world.storeys has {len(storeys)})")
    return k, storeys[k]


def _parse_rooms(raw, storeys=(0.0,)):
    if not isinstance(raw, list) or not raw:
        raise ValueError("world.rooms: expected a non-empty list of rooms")
    rooms = []
    for i, r in enumerate(raw):
        where = f"world.rooms[{i}]"
        _mapping(r, where)
        name = _require(r, "name", where)
        if not isinstance(name, str) or not name.strip():
            raise ValueError(f"{where}.name: expected a non-empty string, got {name!r}")
        if any(o.name == name for o in rooms):
            raise ValueError(f"{where}.name: room '{name}' is defined twice")
        x0, y0 = _vec(_require(r, "min", where), 2, f"{where}.min")
        x1, y1 = _vec(_require(r, "max", where), 2, f"{where}.max")
        if x1 - x0 <= EPS_M or y1 - y0 <= EPS_M:
            raise ValueError(f"{where}: max {[x1, y1]} must exceed min {[x0, y0]} on both axes")
        rtype = str(r.get("type", "room"))
        if "floor_color" in r:
            tint = _color(r["floor_color"], f"{where}.floor_color")
        else:
            tint = tuple(FLOOR_TINTS.get(rtype, FLOOR_PALETTE[i % len(FLOOR_PALETTE)]))
        storey, z = _storey(r, where, storeys)
        room = Room(name, rtype, x0, y0, x1, y1, tint, storey, z)
        for o in rooms:
            if o.storey != storey:
                continue  # rooms of different storeys stack
            overlap_x = min(x1, o.x1) - max(x0, o.x0)
            overlap_y = min(y1, o.y1) - max(y0, o.y0)
            if overlap_x > EPS_M and overlap_y > EPS_M:
                raise ValueError(f"{where}: room '{name}' overlaps room '{o.name}'")
        rooms.append(room)
    return rooms


def _union(intervals):
    """Merge overlapping or touching 1-D intervals."""
    merged = []
    for a, b in sorted(intervals):
        if merged and a <= merged[-1][1] + EPS_M:
            merged[-1][1] = max(merged[-1][1], b)
        else:
            merged.append([a, b])
    return merged


def _subtract(intervals, cuts):
    out = []
    for a, b in intervals:
        pieces = [(a, b)]
        for c0, c1 in cuts:
            nxt = []
            for p0, p1 in pieces:
                if c1 <= p0 or c0 >= p1:
                    nxt.append((p0, p1))
                    continue
                if c0 > p0 + EPS_M:
                    nxt.append((p0, c0))
                if c1 < p1 - EPS_M:
                    nxt.append((c1, p1))
            pieces = nxt
        out.extend(pieces)
    return out


def _shared_edge(a, b):
    """The edge rooms a and b share: ('x', x_const, lo, hi) or ('y', y_const, lo, hi), or None."""
    for ax, bx in ((a.x1, b.x0), (a.x0, b.x1)):
        if abs(ax - bx) <= EPS_M:
            lo, hi = max(a.y0, b.y0), min(a.y1, b.y1)
            if hi - lo > EPS_M:
                return ("x", ax, lo, hi)
    for ay, by in ((a.y1, b.y0), (a.y0, b.y1)):
        if abs(ay - by) <= EPS_M:
            lo, hi = max(a.x0, b.x0), min(a.x1, b.x1)
            if hi - lo > EPS_M:
                return ("y", ay, lo, hi)
    return None


def _key(v):
    # Lines are grouped by their constant coordinate; rounding makes 5.0 and 5.0000000001 one line.
    return round(v, 6)


def _parse_doors(raw, rooms, thickness):
    """Door cuts as {storey: {(axis, line_key): [(lo, hi), ...]}} along the wall line."""
    if raw is None:
        return {}
    if not isinstance(raw, list):
        raise ValueError("world.doors: expected a list")
    by_name = {r.name: r for r in rooms}
    cuts = {}
    for i, d in enumerate(raw):
        where = f"world.doors[{i}]"
        _mapping(d, where)
        between = _require(d, "between", where)
        if not isinstance(between, (list, tuple)) or len(between) != 2:
            raise ValueError(f"{where}.between: expected two room names, got {between!r}")
        for name in between:
            if name not in by_name:
                known = ", ".join(f"'{r.name}'" for r in rooms)
                raise ValueError(f"{where}.between: room '{name}' is not defined (rooms: {known})")
        a, b = by_name[between[0]], by_name[between[1]]
        if a is b:
            raise ValueError(f"{where}.between: a door needs two different rooms, got '{a.name}' twice")
        if a.storey != b.storey:
            raise ValueError(f"{where}.between: '{a.name}' and '{b.name}' are on different storeys ({a.storey}, {b.storey})")
        ax, ay = _vec(_require(d, "at", where), 2, f"{where}.at")
        width = _positive(_require(d, "width", where), f"{where}.width")
        edge = _shared_edge(a, b)
        if edge is None:
            raise ValueError(f"{where}: rooms '{a.name}' and '{b.name}' share no wall")
        axis, const, lo, hi = edge
        off, along = (ax, ay) if axis == "x" else (ay, ax)
        if abs(off - const) > thickness / 2.0 + EPS_M:
            raise ValueError(
                f"{where}.at: {[ax, ay]} is not on the wall between '{a.name}' and '{b.name}' "
                f"({axis} = {const})"
            )
        c0, c1 = along - width / 2.0, along + width / 2.0
        if c0 < lo - EPS_M or c1 > hi + EPS_M:
            raise ValueError(
                f"{where}: opening {c0:.3f}..{c1:.3f} does not fit the shared wall {lo:.3f}..{hi:.3f}"
            )
        cuts.setdefault(a.storey, {}).setdefault((axis, _key(const)), []).append((c0, c1))
    return cuts


def _walls(rooms, thickness, cuts, storey=0, z=0.0):
    """One wall per maximal collinear run of room edges, so shared edges are never doubled."""
    lines = {}
    for r in rooms:
        lines.setdefault(("x", _key(r.x0)), []).append((r.y0, r.y1))
        lines.setdefault(("x", _key(r.x1)), []).append((r.y0, r.y1))
        lines.setdefault(("y", _key(r.y0)), []).append((r.x0, r.x1))
        lines.setdefault(("y", _key(r.y1)), []).append((r.x0, r.x1))
    t = thickness / 2.0
    walls = []
    for (axis, const), spans in sorted(lines.items()):
        # Extending each run by half a thickness closes the corners; doors are cut afterwards
        # so the extension never narrows an opening.
        runs = [(a - t, b + t) for a, b in _union(spans)]
        for lo, hi in _subtract(runs, cuts.get((axis, const), [])):
            if axis == "x":
                walls.append(WallSegment(const - t, lo, const + t, hi, storey, z))
            else:
                walls.append(WallSegment(lo, const - t, hi, const + t, storey, z))
    return walls


def _resolve_mesh(path, where, data_dir):
    if not isinstance(path, str) or not path:
        raise ValueError(f"{where}.mesh: expected a path under pybullet_data, got {path!r}")
    full = path if os.path.isabs(path) else os.path.join(data_dir, path)
    if not os.path.isfile(full):
        raise ValueError(f"{where}.mesh: file not found: {full}")
    if not full.endswith((".urdf", ".obj")):
        raise ValueError(f"{where}.mesh: expected a .urdf or .obj file, got {path}")
    return full


def _parse_objects(raw, data_dir, storeys=(0.0,)):
    if raw is None:
        return []
    if not isinstance(raw, list):
        raise ValueError("world.objects: expected a list")
    out = []
    for i, o in enumerate(raw):
        where = f"world.objects[{i}]"
        _mapping(o, where)
        category = _require(o, "category", where)
        if not isinstance(category, str) or not category.strip():
            raise ValueError(f"{where}.category: expected a non-empty string, got {category!r}")
        x, y = _vec(_require(o, "at", where), 2, f"{where}.at")
        yaw = math.radians(_number(o.get("yaw", 0.0), f"{where}.yaw"))
        color = _color(o["color"], f"{where}.color") if "color" in o else None
        storey, z = _storey(o, where, storeys)
        common = dict(index=i, category=category.strip(), x=x, y=y, yaw_rad=yaw, storey=storey, z=z)
        if "mesh" in o:
            if o.get("shape", "mesh") != "mesh":
                raise ValueError(f"{where}: give either shape: {o['shape']} or mesh: {o['mesh']}, not both")
            full = _resolve_mesh(o["mesh"], where, data_dir)
            scale = _positive(o.get("scale", 1.0), f"{where}.scale")
            out.append(ObjectSpec(kind="mesh", color=color, mesh_path=full, scale=scale, **common))
            continue
        if "model" in o:
            model = o["model"]
            if not isinstance(model, str) or not model.strip():
                raise ValueError(f"{where}.model: expected a furniture library id, got {model!r}")
            if "shape" in o:
                raise ValueError(f"{where}: give either shape: {o['shape']} or model: {model}, not both")
            size = ()
            if "size" in o:
                size = _vec(o["size"], 3, f"{where}.size")
                for k, s in enumerate(size):
                    _positive(s, f"{where}.size[{k}]")
            scale = _positive(o.get("scale", 1.0), f"{where}.scale")
            out.append(ObjectSpec(kind="model", color=color, size=size, scale=scale, model_id=model.strip(), **common))
            continue
        shape = o.get("shape")
        if shape == "box":
            size = _vec(_require(o, "size", where), 3, f"{where}.size")
            for k, s in enumerate(size):
                _positive(s, f"{where}.size[{k}]")
            out.append(
                ObjectSpec(kind="box", color=color or tuple(DEFAULT_OBJECT_COLOR), size=size, **common)
            )
        elif shape == "cylinder":
            radius = _positive(_require(o, "radius", where), f"{where}.radius")
            height = _positive(_require(o, "height", where), f"{where}.height")
            out.append(
                ObjectSpec(
                    kind="cylinder",
                    color=color or tuple(DEFAULT_OBJECT_COLOR),
                    radius=radius,
                    height=height,
                    **common,
                )
            )
        else:
            raise ValueError(
                f"{where}: unknown shape {shape!r} for object '{category}' "
                "(expected shape: box | cylinder, mesh: <path> or model: <library id>)"
            )
    return out


def parse_layout(spec, data_dir):
    """Validate a scenario `world:` dict and derive walls. `data_dir` resolves mesh paths."""
    _mapping(spec, "world")
    wall = dict(WALL_DEFAULTS)
    wall.update(_mapping(spec.get("wall", {}) or {}, "world.wall"))
    height = _positive(wall["height"], "world.wall.height")
    thickness = _positive(wall["thickness"], "world.wall.thickness")
    color = _color(wall["color"], "world.wall.color")
    storeys = parse_storeys(spec.get("storeys"), height)
    rooms = _parse_rooms(spec.get("rooms"), storeys)
    cuts = _parse_doors(spec.get("doors"), rooms, thickness)
    raw_stairs = spec.get("stairs") or []
    if not isinstance(raw_stairs, list):
        raise ValueError("world.stairs: expected a list")
    stairs = [parse_stair(s, i, len(storeys)) for i, s in enumerate(raw_stairs)]
    walls = []
    for k, z in enumerate(storeys):
        walls += _walls([r for r in rooms if r.storey == k], thickness, cuts.get(k, {}), k, z)
    furniture = spec.get("furniture", "primitives")
    if furniture not in ("primitives", "library"):
        raise ValueError(f"world.furniture: expected primitives | library, got {furniture!r}")
    seed = spec.get("furniture_seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"world.furniture_seed: expected a non-negative integer, got {seed!r}")
    return Layout(
        furniture=furniture,
        furniture_seed=seed,
        wall_height=height,
        wall_thickness=thickness,
        wall_color=color,
        rooms=rooms,
        walls=walls,
        objects=_parse_objects(spec.get("objects"), data_dir, storeys),
        storeys=storeys,
        stairs=stairs,
        solids=solids(rooms, storeys, stairs, height),
    )
