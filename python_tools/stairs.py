"""The plan geometry of a staircase (`world.stairs`), mirroring engine/scenario/stairs.rs
line for line: the Rust side validates and plans with these blocks, the world builds and
walks on them, so both must agree to the millimetre (tests check the same hand values).

A staircase from `storey` up to `storey + 1` has `steps` equal risers; block i's top is at
(i + 1) * rise above the lower floor (the last level with the upper floor). An L shape has a
width x width landing at the first flight's height, then the second flight turned 90 deg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class StairBlock:
    """One solid block: a step or an L shape's landing. Footprint corners in metres; `top`
    above the lower storey's floor."""

    min: tuple
    max: tuple
    top: float
    landing: bool = False


@dataclass(frozen=True)
class StairSpec:
    index: int
    storey: int
    shape: str  # "straight" | "l"
    at: tuple
    yaw: float
    width: float
    steps: int
    tread: float
    landing_after: int | None = None
    turn: str | None = None  # "left" | "right"

    def first_flight(self):
        if self.shape == "straight":
            return self.steps
        return self.landing_after if self.landing_after is not None else self.steps // 2

    def last_direction(self):
        d = _axis(self.yaw)
        if self.shape == "straight":
            return d
        if (self.turn or "left") == "left":
            return (-d[1], d[0])
        return (d[1], -d[0])

    def blocks(self, rise_total):
        """The steps and (L shape) the landing in climbing order; `rise_total` is the upper
        storey's floor height minus the lower one's."""
        rise = rise_total / max(self.steps, 1)
        d = _axis(self.yaw)
        n1 = self.first_flight()
        out = []
        for i in range(n1):
            c = _at(self.at, d, (i + 0.5) * self.tread)
            lo, hi = _rect(c, d, self.tread, self.width)
            out.append(StairBlock(lo, hi, (i + 1) * rise))
        if self.shape == "l":
            landing = _at(self.at, d, n1 * self.tread + self.width / 2.0)
            lo, hi = _rect(landing, d, self.width, self.width)
            out.append(StairBlock(lo, hi, n1 * rise, landing=True))
            d2 = self.last_direction()
            foot = _at(landing, d2, self.width / 2.0)
            for j in range(self.steps - n1):
                c = _at(foot, d2, (j + 0.5) * self.tread)
                lo, hi = _rect(c, d2, self.tread, self.width)
                out.append(StairBlock(lo, hi, (n1 + j + 1) * rise))
        return out

    def top(self):
        """Centre of the far edge of the last step, where the upper floor begins."""
        d = self.last_direction()
        blocks = self.blocks(1.0)
        if not blocks:
            return tuple(self.at)
        b = blocks[-1]
        return ((b.min[0] + b.max[0]) / 2.0 + d[0] * self.tread / 2.0, (b.min[1] + b.max[1]) / 2.0 + d[1] * self.tread / 2.0)

    def run_m(self):
        treads = self.steps * self.tread
        return treads if self.shape == "straight" else treads + self.width


def _axis(yaw_deg):
    """Unit vector of an axis-aligned climb direction (rounded to the nearest quarter turn,
    as Rust's `(yaw / 90).round().rem_euclid(4)`: round half away from zero)."""
    q = yaw_deg / 90.0
    k = int(math.floor(abs(q) + 0.5)) * (1 if q >= 0 else -1)
    return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[k % 4]


def _at(origin, d, s):
    return (origin[0] + d[0] * s, origin[1] + d[1] * s)


def _rect(centre, along, length, width):
    hx = (abs(along[0]) * length + abs(along[1]) * width) / 2.0
    hy = (abs(along[1]) * length + abs(along[0]) * width) / 2.0
    return (centre[0] - hx, centre[1] - hy), (centre[0] + hx, centre[1] + hy)


def _num(value, where, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: expected a finite number, got {value!r}")
    if positive and value <= 0:
        raise ValueError(f"{where}: must be > 0, got {value}")
    return float(value)


def _count(value, where, least):
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise ValueError(f"{where}: expected an integer >= {least}, got {value!r}")
    return value


def parse_stair(raw, index, storey_count):
    """A validated StairSpec from `world.stairs[index]` (the Rust validator's rules that the
    geometry needs; room containment is its job)."""
    where = f"world.stairs[{index}]"
    if not isinstance(raw, dict):
        raise ValueError(f"{where}: expected a mapping, got {type(raw).__name__}")
    known = {"storey", "shape", "at", "yaw", "width", "steps", "tread", "landing_after", "turn"}
    extra = sorted(set(raw) - known)
    if extra:
        raise ValueError(f"{where}: unknown key '{extra[0]}'")
    for key in ("at", "width", "steps", "tread"):
        if key not in raw:
            raise ValueError(f"{where}: missing required key '{key}'")
    storey = _count(raw.get("storey", 0), f"{where}.storey", 0)
    if storey + 1 >= storey_count:
        raise ValueError(
            f"{where}.storey: a staircase climbs from storey {storey} to storey {storey + 1}, which world.storeys lacks"
        )
    shape = raw.get("shape", "straight")
    if shape not in ("straight", "l"):
        raise ValueError(f"{where}.shape: expected straight | l, got {shape!r}")
    at = raw["at"]
    if not isinstance(at, (list, tuple)) or len(at) != 2:
        raise ValueError(f"{where}.at: expected [x, y], got {at!r}")
    at = (_num(at[0], f"{where}.at[0]"), _num(at[1], f"{where}.at[1]"))
    yaw = _num(raw.get("yaw", 0.0), f"{where}.yaw")
    if abs(yaw / 90.0 - round(yaw / 90.0)) > 1e-9:
        raise ValueError(f"{where}.yaw: stairs climb along an axis (0, 90, 180 or 270), got {yaw}")
    steps = _count(raw["steps"], f"{where}.steps", 2)
    landing_after, turn = raw.get("landing_after"), raw.get("turn")
    if shape == "straight" and (landing_after is not None or turn is not None):
        key = "turn" if turn is not None else "landing_after"
        raise ValueError(f"{where}.{key}: applies to shape l")
    if landing_after is not None:
        landing_after = _count(landing_after, f"{where}.landing_after", 1)
        if landing_after >= steps:
            raise ValueError(f"{where}.landing_after: must leave risers on both flights: 1..{steps}, got {landing_after}")
    if turn is not None and turn not in ("left", "right"):
        raise ValueError(f"{where}.turn: expected left | right, got {turn!r}")
    return StairSpec(
        index=index,
        storey=storey,
        shape=shape,
        at=at,
        yaw=yaw,
        width=_num(raw["width"], f"{where}.width", positive=True),
        steps=steps,
        tread=_num(raw["tread"], f"{where}.tread", positive=True),
        landing_after=landing_after,
        turn=turn,
    )
