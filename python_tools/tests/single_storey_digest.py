"""Digests of what one-storey worlds give (occupancy, objects, a walk's step results, frames),
printed as JSON. test_world_storeys.py runs this file twice, against python_tools as it is and
as it was before storeys existed (git show of that commit into a temporary folder), and
compares: a house without `storeys` must behave byte for byte as before.

Usage: python single_storey_digest.py <python_tools dir> [furnished]
"""

import copy
import hashlib
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
VAL_HOUSE = os.path.join(REPO, "scenarios", "suites", "val", "gen-s0-h000-objnav-plant.yaml")
# The docs/design.md §9 example world (conftest.EXAMPLE_WORLD, copied so this file stands alone).
EXAMPLE_WORLD = {
    "wall": {"height": 2.5, "thickness": 0.1, "color": [0.85, 0.85, 0.8]},
    "rooms": [
        {"name": "living room", "type": "living_room", "min": [0, 0], "max": [5, 4]},
        {"name": "kitchen", "type": "kitchen", "min": [5, 0], "max": [9, 4]},
    ],
    "doors": [{"between": ["living room", "kitchen"], "at": [5, 2], "width": 0.9}],
    "objects": [
        {"category": "chair", "shape": "box", "size": [0.5, 0.5, 0.9], "at": [7.5, 3.0], "color": [0.6, 0.3, 0.1]},
        {"category": "plant", "shape": "cylinder", "radius": 0.2, "height": 0.8, "at": [1, 3.5]},
        {"category": "table", "mesh": "table/table.urdf", "at": [2, 2], "yaw": 90},
    ],
}
WALK = ["MOVE_FORWARD"] * 6 + ["TURN_LEFT"] + ["MOVE_FORWARD"] * 9 + ["TURN_RIGHT"] * 2 + ["MOVE_FORWARD"] * 5
SIM = {"image_width": 320, "image_height": 240, "renderer": "tiny"}


def _sha(data):
    return hashlib.sha256(data).hexdigest()


def digest(world_mod, spec, start):
    w, truth = world_mod.open_world(copy.deepcopy(spec), start, SIM)
    try:
        objects = [{k: v for k, v in o.items() if k != "z"} for o in truth.gt_objects()]
        out = {
            "occupancy": _sha(truth.gt_occupancy(0.05)["data"]),
            "objects": _sha(json.dumps(objects, sort_keys=True).encode()),
            "steps": [],
            "frames": [],
        }
        for i, action in enumerate(WALK):
            step = w.step(action)
            step.pop("z", None)  # the one key storeys add
            out["steps"].append(json.dumps(step, sort_keys=True))
            if i % 7 == 0:
                f = w.render()
                out["frames"].append([_sha(f[k]) for k in ("rgb", "depth", "seg")])
                out["frames"].append(_sha(w.render_depth(4)["depth"]))
        return out
    finally:
        w.close()


def main():
    tools = os.path.abspath(sys.argv[1])
    sys.path.insert(0, tools)
    import world as world_mod
    import yaml

    with open(VAL_HOUSE, encoding="utf-8") as f:
        house = yaml.safe_load(f)
    worlds = {
        "example": (EXAMPLE_WORLD, {"at": [1.0, 1.0], "yaw": 0}),
        "val_house": (house["world"], house["agent"]["start"]),
    }
    if len(sys.argv) > 2 and sys.argv[2] == "furnished":
        worlds = {"furnished": (dict(house["world"], furniture="library"), house["agent"]["start"])}
    print(json.dumps({name: digest(world_mod, spec, start) for name, (spec, start) in worlds.items()}, sort_keys=True))


if __name__ == "__main__":
    main()
