"""Kinematic agent: forward steps, turns, collisions with walls, doors and each obstacle kind."""

import math

import pytest

from conftest import EMPTY_ROOM


def test_forward_moves_one_step_along_heading(make_world):
    w = make_world(EMPTY_ROOM, [1.0, 1.0], yaw=90)
    out = w.step("MOVE_FORWARD")
    assert out["collided"] is False
    assert out["pose"] == pytest.approx([1.0, 1.25, math.pi / 2])


def test_move_into_wall_does_not_move_and_reports_collision(make_world):
    w = make_world(EMPTY_ROOM, [0.5, 2.0], yaw=180)
    assert w.step("MOVE_FORWARD")["collided"] is False  # 0.25: disk edge at 0.15, wall face at 0.05
    before = w.pose()
    out = w.step("MOVE_FORWARD")  # 0.0 would put the disk through the wall
    assert out["collided"] is True
    assert out["pose"] == before == pytest.approx([0.25, 2.0, math.pi])
    # The bumper says where: the nearest point of the wall's face (x = 0.05) to the disk.
    assert out["contact"] == pytest.approx([0.05, 2.0])


def test_a_bump_beside_an_obstacle_reports_its_corner(make_world):
    spec = dict(EMPTY_ROOM, objects=[{"category": "box", "shape": "box", "size": [0.4, 0.4, 0.5], "at": [1.0, 1.0]}])
    # Walking +x at y = 1.28, the disk (r 0.1) grazes the box (x 0.8..1.2, y 0.8..1.2) near
    # its corner: the contact is on the box's top edge y = 1.2, beside the agent, not ahead.
    w = make_world(spec, [0.3, 1.28], yaw=0)
    outs = [w.step("MOVE_FORWARD") for _ in range(3)]
    hit = next(o for o in outs if o["collided"])
    cx, cy = hit["contact"]
    assert cy == pytest.approx(1.2)
    assert 0.8 <= cx <= 1.2
    assert "contact" not in outs[0]


def test_long_step_cannot_tunnel_through_a_thin_wall(make_world):
    spec = {"wall": {"thickness": 0.02}, "rooms": [{"name": "a", "min": [0, 0], "max": [2, 2]},
                                                   {"name": "b", "min": [2, 0], "max": [4, 2]}]}
    # A 0.6 m step from x = 1.75 ends at 2.35, clear of the wall at x = 2; only the sweep sees it.
    w = make_world(spec, [1.75, 1.0], yaw=0, forward_step_m=0.6)
    out = w.step("MOVE_FORWARD")
    assert out["collided"] is True
    assert out["pose"][:2] == pytest.approx([1.75, 1.0])


@pytest.mark.parametrize("action", ["TURN_LEFT", "TURN_RIGHT"])
def test_twelve_turns_return_to_the_start_heading(make_world, action):
    w = make_world(EMPTY_ROOM, [2.0, 2.0], yaw=45)
    start = w.pose()
    headings = [w.step(action)["pose"][2] for _ in range(12)]
    assert headings[-1] == start[2]  # exact: headings are kept in degrees
    assert len({round(h, 9) for h in headings}) == 12
    assert w.pose()[:2] == start[:2]


def test_turn_directions(make_world):
    w = make_world(EMPTY_ROOM, [2.0, 2.0], yaw=0)
    assert w.step("TURN_LEFT")["pose"][2] == pytest.approx(math.radians(30))  # CCW
    w.step("TURN_RIGHT")
    assert w.step("TURN_RIGHT")["pose"][2] == pytest.approx(math.radians(-30))
    assert w.step("STOP") == {"collided": False, "pose": w.pose(), "z": 0.0}


def walk(w, n):
    outs = [w.step("MOVE_FORWARD") for _ in range(n)]
    return any(o["collided"] for o in outs), w.pose()


def test_door_lets_the_agent_pass(make_world, example_spec):
    w = make_world(example_spec, [4.0, 2.0], yaw=0)
    collided, pose = walk(w, 8)
    assert not collided
    assert pose[0] == pytest.approx(6.0)


def test_wall_without_door_blocks(make_world, example_spec):
    w = make_world(example_spec, [4.0, 1.0], yaw=0)  # y = 1.0 is beside the door (1.55..2.45)
    collided, pose = walk(w, 8)
    assert collided
    assert pose[0] < 5.0 - 0.05 - 0.1 + 1e-9


def test_door_jamb_blocks_a_disk_that_does_not_fit(make_world, example_spec):
    w = make_world(example_spec, [4.0, 1.5], yaw=0)  # disk spans y 1.4..1.6; the jamb ends at 1.55
    collided, pose = walk(w, 8)
    assert collided and pose[0] < 5.0


def test_box_cylinder_and_mesh_block(make_world, example_spec):
    # Table (URDF, yaw 90): its 1.5 x 1.0 top spans y 1.249..2.751 around (2, 2).
    w = make_world(example_spec, [2.0, 0.5], yaw=90)
    collided, pose = walk(w, 3)
    assert collided and pose[1] == pytest.approx(1.0)
    # Plant cylinder r = 0.2 at (1, 3.5): approach along +x from (0.3, 3.5).
    w = make_world(example_spec, [0.3, 3.5], yaw=0)
    collided, pose = walk(w, 3)
    assert collided and pose[0] == pytest.approx(0.55)  # 0.80 would reach 0.9 > 0.8 = 1 - 0.2
    # Chair box 0.5 x 0.5 at (7.5, 3.0): from the left.
    w = make_world(example_spec, [6.5, 3.0], yaw=0)
    collided, pose = walk(w, 4)
    assert collided and pose[0] == pytest.approx(7.0)  # 7.25 would reach 7.35 > 7.25


def test_rotated_box_uses_its_rotated_footprint(make_world):
    spec = dict(EMPTY_ROOM, objects=[{"category": "bench", "shape": "box", "size": [2.0, 0.2, 0.5], "at": [2.0, 2.0], "yaw": 90}])
    # Unrotated the bench would span x 1..3 at y 2; rotated it is a thin bar along y.
    w = make_world(spec, [1.5, 2.0], yaw=0)
    collided, pose = walk(w, 1)
    assert not collided and pose[0] == pytest.approx(1.75)
    collided, _ = walk(w, 1)  # at x = 2.0 the disk would sit on the bar (x 1.9..2.1)
    assert collided
    w = make_world(spec, [2.0, 3.3], yaw=-90)  # the bar ends at y = 3.0
    collided, pose = walk(w, 1)
    assert collided and pose[1] == pytest.approx(3.3)


def test_obj_mesh_rests_on_floor_and_blocks(open_world):
    spec = dict(EMPTY_ROOM, objects=[{"category": "cube", "mesh": "cube.obj", "at": [2.0, 2.0], "scale": 0.5, "color": [0.2, 0.2, 0.8]}])
    w, truth = open_world(spec, [1.0, 2.0], yaw=0)
    (obj,) = truth.gt_objects()
    assert obj["half_extents"] == pytest.approx([0.25, 0.25], abs=0.01)
    collided, pose = walk(w, 4)
    assert collided and pose[0] == pytest.approx(1.5)


def test_bad_start_and_actions(make_world, example_spec):
    with pytest.raises(ValueError, match=r"agent\.start: .* collides with object 'chair'"):
        make_world(example_spec, [7.5, 3.0])
    with pytest.raises(ValueError, match="not inside any room"):
        make_world(example_spec, [20.0, 3.0])
    with pytest.raises(ValueError, match=r"agent\.start: .* collides with a wall"):
        make_world(example_spec, [0.02, 3.0])
    w = make_world(example_spec, [1.0, 1.0])
    with pytest.raises(ValueError, match="unknown action 'JUMP'"):
        w.step("JUMP")
    w.close()
    with pytest.raises(RuntimeError, match="closed"):
        w.pose()


def test_bad_sim_values(example_spec):
    from world import World

    with pytest.raises(ValueError, match=r"sim\.turn_deg: expected a finite number"):
        World(example_spec, {"at": [1, 1], "yaw": 0}, {"turn_deg": "30"})
    with pytest.raises(ValueError, match=r"sim\.image_width: must be a positive integer"):
        World(example_spec, {"at": [1, 1], "yaw": 0}, {"image_width": 640.5})
