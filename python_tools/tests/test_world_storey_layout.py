"""The solid boxes of a house with storeys (storey_layout.py, no pybullet): slabs with the
stairwell cut out, railings on every stairwell edge but the arrival one, walls per storey."""

import os

import pybullet_data
import pytest
import yaml

from storey_layout import POST_SPACING_M, RAIL_DEPTH_M, RAILING_HEIGHT_M, RAILING_THICKNESS_M, rect_minus
from world_layout import parse_layout

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIXTURE = os.path.join(REPO, "tests", "fixtures", "two-storey-objectnav.yaml")


def fixture_world():
    with open(FIXTURE, encoding="utf-8") as f:
        return yaml.safe_load(f)["world"]


def layout(spec):
    return parse_layout(spec, pybullet_data.getDataPath())


def area(rects):
    return sum((r[2] - r[0]) * (r[3] - r[1]) for r in rects)


def test_rect_minus_leaves_the_rest_of_the_room_once():
    pieces = rect_minus((0, 0, 6, 4), [(0.5, 0.15, 4.5, 1.15)])
    assert area(pieces) == pytest.approx(24 - 4)
    # Disjoint: no two pieces overlap.
    for i, a in enumerate(pieces):
        for b in pieces[i + 1:]:
            assert min(a[2], b[2]) <= max(a[0], b[0]) or min(a[3], b[3]) <= max(a[1], b[1])
    assert rect_minus((0, 0, 2, 2), [(5, 5, 6, 6)]) == [(0, 0, 2, 2)]
    # An L-shaped hole (two rectangles sharing an edge).
    assert area(rect_minus((0, 0, 6, 4), [(0.5, 0.15, 3.5, 1.15), (2.5, 1.15, 3.5, 3.15)])) == pytest.approx(24 - 3 - 2)


def test_the_fixture_has_walls_per_storey_slabs_under_the_upper_rooms_and_a_railing():
    lay = layout(fixture_world())
    assert lay.multi_storey and lay.storeys == (0.0, 2.8)
    assert {w.z for w in lay.walls if w.storey == 1} == {2.8}
    assert len([w for w in lay.walls if w.storey == 0]) == len([w for w in lay.walls if w.storey == 1])
    slabs = [s for s in lay.solids if s.kind == "slab"]
    assert {(s.z0, s.z1) for s in slabs} == {(2.5, 2.8)}
    landing = [(s.x0, s.y0, s.x1, s.y1) for s in slabs if lay.rooms[s.room].name == "landing"]
    assert area(landing) == pytest.approx(24 - 4)  # the 4 x 1 m stairwell is open
    steps = [s for s in lay.solids if s.kind == "step"]
    assert len(steps) == 16 and steps[0].z0 == 0.0 and steps[-1].z1 == pytest.approx(2.8)
    assert steps[0].grade == pytest.approx(0.7)
    top = 2.8 + RAILING_HEIGHT_M
    rails = sorted((round(s.x0, 3), round(s.y0, 3), round(s.x1, 3), round(s.y1, 3)) for s in lay.solids
                   if s.kind == "railing" and s.z1 == top and s.z0 == pytest.approx(top - RAIL_DEPTH_M))
    # Handrails west (the stair's foot), south and north of the well; none on its arrival
    # edge x = 4.5.
    assert rails == [(0.45, 0.1, 0.5, 1.2), (0.45, 0.1, 4.5, 0.15), (0.45, 1.15, 4.5, 1.2)]
    posts = [s for s in lay.solids if s.kind == "railing" and s.z0 == 2.8]
    assert all(s.z1 == pytest.approx(top - RAIL_DEPTH_M) for s in posts)
    # Posts at most POST_SPACING_M apart along the 4.05 m south rail, both ends included.
    south = sorted(s.x0 for s in posts if s.y1 == pytest.approx(0.15))
    assert south[0] == pytest.approx(0.45) and south[-1] == pytest.approx(4.5 - RAILING_THICKNESS_M)
    assert max(b - a for a, b in zip(south, south[1:])) <= POST_SPACING_M + 1e-9
    assert [o.z for o in lay.objects] == [0.0, 2.8, 2.8]


def test_an_l_stairs_railing_follows_its_outline_and_stays_out_of_the_well():
    spec = fixture_world()
    spec["stairs"] = [{"shape": "l", "at": [0.5, 0.65], "yaw": 0, "width": 1.0, "steps": 16, "tread": 0.25,
                       "landing_after": 8, "turn": "left"}]
    lay = layout(spec)
    well = [(s.x0, s.y0, s.x1, s.y1) for s in lay.solids if s.kind in ("step", "landing")]
    rails = [(s.x0, s.y0, s.x1, s.y1) for s in lay.solids if s.kind == "railing"]
    handrails = [s for s in lay.solids if s.kind == "railing" and s.z0 > 2.8]
    assert len(handrails) == 6 - 1  # an L outline has six edges; the arrival one (y = 3.15) is open
    for r in rails:
        for wr in well:
            assert min(r[2], wr[2]) - max(r[0], wr[0]) <= 1e-9 or min(r[3], wr[3]) - max(r[1], wr[1]) <= 1e-9, (r, wr)
    assert not any(r[1] >= 3.15 - 1e-9 and r[0] < 3.5 and r[2] > 2.5 for r in rails)
    landing = next(s for s in lay.solids if s.kind == "landing")
    assert (landing.x0, landing.x1, landing.z1, landing.grade) == (2.5, 3.5, pytest.approx(1.4), 0.0)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda s: s["rooms"][2].update(storey=2), r"world\.rooms\[2\]\.storey: storey 2 does not exist"),
        (lambda s: s["objects"][1].update(storey=-1), r"world\.objects\[1\]\.storey"),
        (lambda s: s["storeys"][1].update(z=2.0), r"world\.storeys\[1\]\.z: 2\.0 is less than"),
        (lambda s: s["stairs"][0].update(storey=1), r"world\.stairs\[0\]\.storey: .*world\.storeys lacks"),
        (lambda s: s["stairs"][0].update(yaw=45), r"world\.stairs\[0\]\.yaw"),
        (lambda s: s["stairs"][0].update(turn="left"), r"world\.stairs\[0\]\.turn: applies to shape l"),
    ],
)
def test_bad_storeys_and_stairs_name_the_field(change, message):
    spec = fixture_world()
    change(spec)
    with pytest.raises(ValueError, match=message):
        layout(spec)


def test_rooms_of_one_storey_still_may_not_overlap():
    spec = fixture_world()
    spec["rooms"].append({"name": "attic", "min": [5, 0], "max": [7, 2], "storey": 1})
    with pytest.raises(ValueError, match="overlaps room 'landing'"):
        layout(spec)


def test_blocks_meeting_a_rounding_apart_leave_no_slab_sliver_over_the_well():
    # An L stair of the storeys suite (house 0): its first flight's treads meet at edges like
    # 2.7699999999999996 / 2.7700000000000005; a zero-width slab piece there blocked the head
    # of an agent climbing the stairs, so the upper floor was unreachable.
    from storey_layout import rect_minus
    from stairs import parse_stair

    stair = parse_stair({"storey": 0, "shape": "l", "at": [4.66, 0.65], "yaw": 180.0, "width": 1.0,
                         "steps": 18, "tread": 0.27, "landing_after": 13, "turn": "right"}, 0, 2)
    holes = [(b.min[0], b.min[1], b.max[0], b.max[1]) for b in stair.blocks(2.8)]
    pieces = rect_minus((0.0, 0.0, 5.6, 3.6), holes)
    over = [p for p in pieces if p[0] < 4.66 - 1e-6 and p[2] > 1.15 + 1e-6 and p[1] < 1.15 - 1e-6 and p[3] > 0.15 + 1e-6]
    assert over == []
    assert min(min(p[2] - p[0], p[3] - p[1]) for p in pieces) > 1e-3
