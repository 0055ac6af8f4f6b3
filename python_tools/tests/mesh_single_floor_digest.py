"""Digests of a one-floor scan's world (mesh_fixture.py's house): a walk's step results, the
gt_occupancy bytes and the objects, printed as JSON. test_mesh_floors.py runs this file against
python_tools as it is and as it was before multi-floor scans (git archive of that commit): a
scan with one floor must behave byte for byte as before.

Usage: python mesh_single_floor_digest.py <python_tools dir> <out dir>
"""

import hashlib
import json
import os
import sys

sys.path.insert(0, sys.argv[1])
# A private conversion cache: the two code versions must not read each other's files.
os.environ["HARNESSVLN_MESH_CACHE"] = os.path.join(sys.argv[2], "cache")

import mesh_fixture  # noqa: E402
import world  # noqa: E402

glb = os.path.join(sys.argv[2], "house.glb")
mesh_fixture.build(glb, up="y")
spec = {"mesh": {"file": glb, "up": "y", "floor": mesh_fixture.FLOOR_ELEVATION_M, "labels": mesh_fixture.scenario_labels()}}
w, truth = world.open_world(spec, {"at": [2.0, 2.5], "yaw": 0.0}, {"image_width": 160, "image_height": 120})
walk = ["MOVE_FORWARD"] * 20 + ["TURN_LEFT"] * 3 + ["MOVE_FORWARD"] * 20 + ["TURN_RIGHT"] + ["MOVE_FORWARD"] * 12
steps = [json.dumps(w.step(a), sort_keys=True) for a in walk]
occ = truth.gt_occupancy(0.05)
out = {
    "steps": steps,
    "occupancy": hashlib.sha256(occ["data"]).hexdigest(),
    "grid": [occ["width"], occ["height"], occ["origin"]],
    "objects": json.dumps(truth.gt_objects(), sort_keys=True),
    "height": w.height(),
}
w.close()
print(json.dumps(out))
