"""Shared fixtures: python_tools on sys.path and the docs/design.md §9 example world."""

import copy
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# The docs/design.md §9 example scenario's `world:` dict.
EXAMPLE_WORLD = {
    "wall": {"height": 2.5, "thickness": 0.1, "color": [0.85, 0.85, 0.8]},
    "rooms": [
        {"name": "living room", "type": "living_room", "min": [0, 0], "max": [5, 4]},
        {"name": "kitchen", "type": "kitchen", "min": [5, 0], "max": [9, 4]},
    ],
    "doors": [{"between": ["living room", "kitchen"], "at": [5, 2], "width": 0.9}],
    "objects": [
        {"category": "chair", "shape": "box", "size": [0.5, 0.5, 0.9], "at": [7.5, 3.0], "yaw": 0, "color": [0.6, 0.3, 0.1]},
        {"category": "plant", "shape": "cylinder", "radius": 0.2, "height": 0.8, "at": [1, 3.5], "color": [0.1, 0.6, 0.2]},
        {"category": "table", "mesh": "table/table.urdf", "at": [2, 2], "yaw": 90, "scale": 1.0},
    ],
}

# A single empty 4 x 4 room, for measurements that must not see any object.
EMPTY_ROOM = {"rooms": [{"name": "room", "type": "office", "min": [0, 0], "max": [4, 4]}]}


@pytest.fixture
def example_spec():
    return copy.deepcopy(EXAMPLE_WORLD)


@pytest.fixture
def make_world():
    """World factory that closes every world it made, even when a test fails."""
    from world import World

    made = []

    def make(spec, at, yaw=0.0, **sim):
        w = World(copy.deepcopy(spec), {"at": list(at), "yaw": yaw}, sim)
        made.append(w)
        return w

    yield make
    for w in made:
        w.close()


@pytest.fixture
def open_world():
    """Like make_world, but returns (World, GroundTruth) as the engine gets them."""
    import world

    made = []

    def make(spec, at, yaw=0.0, **sim):
        w, truth = world.open_world(copy.deepcopy(spec), {"at": list(at), "yaw": yaw}, sim)
        made.append(w)
        return w, truth

    yield make
    for w in made:
        w.close()
