"""A mesh must stand inside its room's walls: its footprint is known only once pybullet has
loaded it, so the world checks it (the scenario loader checks boxes and cylinders)."""

import pytest

from world import World


def test_a_mesh_poking_through_a_wall_names_the_object_and_room(example_spec):
    # The table (about 1.6 m x 1 m at scale 1) centred 0.3 m from the living room's west wall.
    example_spec["objects"][2]["at"] = [0.3, 2.0]
    with pytest.raises(ValueError, match=r"world\.objects\[2\]: mesh 'table' covers .* pokes out of room 'living room'"):
        World(example_spec, {"at": [4.0, 1.0], "yaw": 0.0}, {})


def test_a_mesh_well_inside_its_room_is_built(make_world, example_spec):
    w = make_world(example_spec, [4.0, 1.0])
    assert "table" in w.labels().values()
