"""The pybullet test world: rooms, walls, doors and objects from a scenario's `world:` dict,
a kinematic disk agent, and an RGB-D + segmentation camera.

Contract (ARCH.md "Python world"): `open_world(spec, start, sim)` returns two objects, the
agent's `World` (step/render/pose/labels/close: sensors and motion only) and the evaluator's
`GroundTruth` (ground_truth.py: gt_objects/gt_occupancy/gt_walkable). The World keeps no ground truth at all, so code that
holds it cannot reach the object list even by mistake; `World(spec, start, sim)` builds the
same world and drops the ground truth. Each World owns its own p.DIRECT client(s), so several
worlds can live in one interpreter.

Frames come in two kinds (`render`, `render_depth`): observation frames (RGB + depth +
segmentation at the configured size, for the detector, the planner and the run folder) and
navigation frames (depth only, reduced, for the occupancy map). `sim.renderer` picks what
draws observation frames: `tiny` (TinyRenderer), `egl` (the wheel's EGL plugin; an error if it
cannot run) or `auto` (EGL if it loads and passes a self-check on this scene, else tiny). With
EGL the scene is built a second time in a client of its own, because the plugin replaces
TinyRenderer in the client it is loaded into. Depth frames for the map always come from
TinyRenderer: it is the faster of the two at their size (`harnessvln bench render`), and the
map then does not depend on which renderer draws observations. The agent never steps physics: motion is a footprint test (see
footprint.py), which is deterministic and cannot tunnel through thin walls.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
import pybullet as p
import pybullet_data

import renderer
import storey_world
import surfaces
from footprint import Circle, Rect
from ground_truth import GroundTruth
from frame_id import frame_key
from mesh_scene import MeshScene
from world_layout import parse_layout

SIM_DEFAULTS = {
    "forward_step_m": 0.25,
    "turn_deg": 30.0,
    "sensor_height_m": 0.88,
    "agent_radius_m": 0.10,
    "image_width": 640,
    "image_height": 480,
    "hfov_deg": 79.0,
    "depth_min_m": 0.1,
    "depth_max_m": 5.0,
    # A house with storeys (habitat's navmesh settings, as config.sim gives them).
    "agent_height_m": 1.5,
    "max_climb_m": 0.2,
}

# Collision is sampled along a forward move at this spacing; with a 0.10 m agent radius and
# walls >= a few cm thick nothing can be skipped between samples (the brief asks for <= 0.05).
SWEEP_STEP_M = 0.02
# Camera eye offset (m) off the pose lattice; see World._camera.
EYE_NUDGE_M = (3.7e-5, 5.3e-5)

ACTIONS = ("MOVE_FORWARD", "TURN_LEFT", "TURN_RIGHT", "STOP")

# Camera poses remembered for the sensor models (far more frames than the harness keeps).
CAMERA_POSE_LOG = 1024
# Without a renderer in `sim`, a World uses TinyRenderer only (the engine passes its config's
# choice, `auto` by default); loading EGL costs about a second per world.
DEFAULT_RENDERER = "tiny"
# The self-check compares the start view at this reduction (cheap, and it exercises the same
# alignment as full frames).
SELF_CHECK_SCALE = 4

# Floor slabs sit just below z = 0 so their top face is the floor the camera sees.
FLOOR_SLAB_M = 0.02


def _wrap_deg(deg):
    """Wrap to (-180, 180], the range of atan2. Headings are kept in degrees so 12 turns of
    30 deg land exactly on the start heading."""
    w = math.fmod(deg, 360.0)
    if w > 180.0:
        w -= 360.0
    elif w <= -180.0:
        w += 360.0
    return w


def _quat(yaw_rad):
    return p.getQuaternionFromEuler([0.0, 0.0, yaw_rad])


def open_world(spec, start, sim):
    """Build the world once and split it: (World for the agent, GroundTruth for evaluation)."""
    world = World.__new__(World)
    truth = world._open(spec, start, sim)
    return world, truth


class World:
    def __init__(self, spec, start, sim):
        self._open(spec, start, sim)

    def _open(self, spec, start, sim):
        """Build the scene and place the agent; returns the GroundTruth, which this object
        does not keep."""
        self._client = None
        self._egl_client = None
        self._egl_quiet = False
        self.sim = dict(SIM_DEFAULTS)
        sim = dict(sim) if sim else {}
        requested = sim.get("renderer", DEFAULT_RENDERER)
        if requested not in renderer.RENDERERS:
            raise ValueError(f"sim.renderer: expected one of {', '.join(renderer.RENDERERS)}, got {requested!r}")
        self.sim.update({k: v for k, v in sim.items() if k in SIM_DEFAULTS})
        self._check_sim()
        # A scene mesh (world.mesh) replaces rooms, walls and objects: see mesh_scene.py.
        is_mesh = isinstance(spec, dict) and spec.get("mesh") is not None
        layout = MeshScene(spec, self.sim, start) if is_mesh else parse_layout(spec, pybullet_data.getDataPath())
        x, y, yaw_deg = self._parse_start(layout, start)
        start_z = self._start_z(start)

        self._client = p.connect(p.DIRECT)
        self._camera_poses = None  # frame_key -> [x, y, z, yaw_rad], once a sensor asks
        self._renderer = {"requested": requested, "active": "tiny", "reason": "sim.renderer: tiny"}
        # Furnished worlds are lit to shade their models; box worlds keep the old light.
        furnished = getattr(layout, "furniture", "primitives") == "library"
        self._light = surfaces.light_settings() if furnished else {"lightDirection": [0.4, 0.6, 1.0]}
        try:
            # _obstacles: (footprint, description) for collision.
            self._labels, self._obstacles, objects = self._build(self._client, layout)
        except Exception:
            self.close()
            raise

        # A house with storeys moves the body over its terrain; other worlds keep the flat test.
        self._terrain = None
        self._z = 0.0
        pairs = [o[:2] for o in self._obstacles]
        if getattr(layout, "multi_storey", False):
            self._terrain = storey_world.terrain(layout, self._obstacles, self.sim)
            z, why = self._terrain.stand(x, y, start_z)
            if why is not None:
                self.close()
                raise ValueError(f"agent.start: {[x, y]} at z {start_z}: {why[1]}")
            self._z = z
            truth_terrain = self._terrain
        else:
            hit = self._collides(x, y)
            if hit is not None:
                self.close()
                raise ValueError(f"agent.start: {[x, y]} collides with {hit}")
            truth_terrain = storey_world.flat_terrain(layout, pairs, self.sim)
        self._obstacles = pairs
        self._x, self._y, self._yaw_deg = x, y, _wrap_deg(yaw_deg)
        if requested != "tiny":
            self._start_egl(layout)
        storeys = self._terrain is not None
        return GroundTruth(layout.bounds(), [fp for fp, _ in self._obstacles], objects, truth_terrain, storeys)

    @staticmethod
    def _start_z(start):
        z = start.get("z", 0.0) if isinstance(start, dict) else 0.0
        if z is None:
            return 0.0
        if isinstance(z, bool) or not isinstance(z, (int, float)) or not math.isfinite(z):
            raise ValueError(f"agent.start.z: expected a finite number, got {z!r}")
        return float(z)

    def _start_egl(self, layout):
        """Build the scene again in an EGL client and keep it if it draws the start view as
        TinyRenderer does; otherwise say why (and fail if EGL was asked for explicitly)."""
        requested = self._renderer["requested"]
        client = p.connect(p.DIRECT)
        try:
            ok, detail = renderer.load_egl(client)
            if ok:
                labels, _, _ = self._build(client, layout)
                if labels != self._labels:
                    ok, detail = False, "the EGL client numbered the bodies differently"
            if ok:
                gl = detail
                tiny = self._draw(self._client, False, SELF_CHECK_SCALE, rgb=False, seg=True)
                with renderer.captured_c_output():  # the first frame at a size prints the GL vendor
                    egl = self._draw(client, True, SELF_CHECK_SCALE, rgb=False, seg=True)
                depth_ok, seg_ok = renderer.agreement(tiny[1:], egl[1:], self.sim["depth_max_m"])
                check = f"depth within {renderer.DEPTH_TOLERANCE_M * 100:.0f} cm on {depth_ok:.1%}, segmentation equal on {seg_ok:.1%} of the start view"
                ok = min(depth_ok, seg_ok) >= renderer.MIN_AGREEMENT
                detail = f"EGL on {gl}: {check}" if ok else f"EGL on {gl} failed the self-check against TinyRenderer: {check}"
        except Exception as err:  # a broken GL stack must not end the episode under `auto`
            ok, detail = False, f"EGL raised {type(err).__name__}: {err}"
        if ok:
            self._egl_client = client
            self._renderer.update(active="egl", reason=f"sim.renderer: {requested}: {detail}")
            return
        renderer.disconnect_quietly(client)
        if requested == "egl":
            self.close()
            raise RuntimeError(f"sim.renderer: egl: {detail}")
        self._renderer["reason"] = f"sim.renderer: auto: TinyRenderer, because {detail}"

    # ---- construction -------------------------------------------------------------------

    def _check_sim(self):
        s = self.sim
        for key, value in s.items():
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"sim.{key}: expected a finite number, got {value!r}")
        for key in ("forward_step_m", "agent_radius_m", "sensor_height_m", "hfov_deg", "depth_max_m", "agent_height_m"):
            if not isinstance(s[key], (int, float)) or s[key] <= 0:
                raise ValueError(f"sim.{key}: must be a positive number, got {s[key]!r}")
        for key in ("image_width", "image_height"):
            if not isinstance(s[key], int) or s[key] <= 0:
                raise ValueError(f"sim.{key}: must be a positive integer, got {s[key]!r}")
        if not 0.0 < s["hfov_deg"] < 180.0:
            raise ValueError(f"sim.hfov_deg: must be in (0, 180), got {s['hfov_deg']}")
        if s["max_climb_m"] < 0:
            raise ValueError(f"sim.max_climb_m: must be >= 0, got {s['max_climb_m']}")
        if not 0.0 <= s["depth_min_m"] < s["depth_max_m"]:
            raise ValueError(
                f"sim.depth_min_m/depth_max_m: need 0 <= min < max, got {s['depth_min_m']}, {s['depth_max_m']}"
            )

    def _parse_start(self, layout, start):
        if not isinstance(start, dict) or "at" not in start:
            raise ValueError(f"agent.start: expected {{at: [x, y], yaw: deg}}, got {start!r}")
        at = start["at"]
        if not isinstance(at, (list, tuple)) or len(at) != 2:
            raise ValueError(f"agent.start.at: expected [x, y], got {at!r}")
        try:
            x, y = float(at[0]), float(at[1])
            yaw = float(start.get("yaw", 0.0))
        except (TypeError, ValueError) as err:
            raise ValueError(f"agent.start: not a number: {err}") from None
        if layout.room_at(x, y) is None:
            raise ValueError(f"agent.start: {[x, y]} is not inside any room")
        return x, y, yaw

    @staticmethod
    def _body(c, col, vis, pos, yaw_rad=0.0):
        return p.createMultiBody(
            baseMass=0.0,
            baseCollisionShapeIndex=col,
            baseVisualShapeIndex=vis,
            basePosition=pos,
            baseOrientation=_quat(yaw_rad),
            physicsClientId=c,
        )

    def _box(self, c, half, rgb, pos, yaw_rad=0.0):
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[*rgb, 1.0], physicsClientId=c)
        return self._body(c, col, vis, pos, yaw_rad)

    def _build(self, c, lay):
        """Create the bodies in client `c`. Returns (labels: body id -> category, obstacles:
        (footprint, description), ground-truth object records)."""
        labels, obstacles, objects = {}, [], []
        if isinstance(lay, MeshScene):
            labels, objects, obstacles = lay.build(c)
            return labels, obstacles, objects
        # A furnished world gets textured floors and walls (same bodies, same order, so the
        # objects keep their ids); a box world keeps its plain colours, frame for frame.
        textured = lay.furniture == "library"
        if textured:
            if not surfaces.status()["ready"]:
                raise ValueError(f"world.furniture: library: the wall and floor textures are not set up: {surfaces.FIX}")
            surfaces.build_surfaces(c, lay, seed=lay.furniture_seed)
        else:
            # Upper storeys stand on their slabs (storey_world.build_solids draws those).
            for room in (r for r in lay.rooms if r.storey == 0):
                hx, hy = (room.x1 - room.x0) / 2.0, (room.y1 - room.y0) / 2.0
                centre = [room.x0 + hx, room.y0 + hy, -FLOOR_SLAB_M / 2.0]
                self._box(c, [hx, hy, FLOOR_SLAB_M / 2.0], room.floor_color, centre)
        h = lay.wall_height
        for w in lay.walls:
            hx, hy = (w.x1 - w.x0) / 2.0, (w.y1 - w.y0) / 2.0
            if not textured:
                self._box(c, [hx, hy, h / 2.0], lay.wall_color, [w.x0 + hx, w.y0 + hy, w.z + h / 2.0])
            where = f" of storey {w.storey}" if lay.multi_storey else ""
            obstacles.append(
                (Rect(w.x0 + hx, w.y0 + hy, hx, hy, 0.0, w.z, w.z + h), f"a wall{where} at x {w.x0:.2f}..{w.x1:.2f}, y {w.y0:.2f}..{w.y1:.2f}")
            )
        obstacles += storey_world.build_solids(lambda half, rgb, pos: self._box(c, half, rgb, pos), lay, textured)
        for obj in lay.objects:
            bodies, footprint = self._object(c, obj, lay)
            for b in bodies:
                labels[b] = obj.category
            body = bodies[0]
            obstacles.append((footprint, f"object '{obj.category}' (world.objects[{obj.index}])"))
            ex, ey = footprint.world_half_extents()
            objects.append(
                {"id": body, "category": obj.category, "at": [footprint.cx, footprint.cy], "half_extents": [ex, ey], "z": obj.z}
            )
        return labels, obstacles, objects

    def _object(self, c, obj, lay):
        """Body ids the segmentation shows for `obj` (a library model may be several) and
        its footprint."""
        model = self._library_model(obj, lay)
        if model is not None:
            return self._library_object(c, obj, model)
        body, footprint = self._primitive_or_mesh(c, obj)
        return (body,), footprint

    @staticmethod
    def _library_model(obj, lay):
        """The furniture library record `obj` is drawn as: its `model:`, or under
        `furniture: library` one of its category chosen by the seed (a category the library
        lacks stays a primitive)."""
        if obj.kind == "model":
            from furniture import library

            try:
                return library.entry(obj.model_id)
            except (RuntimeError, ValueError) as err:
                raise ValueError(f"world.objects[{obj.index}].model: {err}") from None
        if lay.furniture != "library" or obj.kind not in ("box", "cylinder"):
            return None
        from furniture import library

        try:
            if obj.category not in library.categories():
                return None
        except RuntimeError as err:  # the library is not set up
            raise ValueError(f"world.furniture: library: {err}") from None
        # The salt is the object's place in the house, so two chairs of one house differ.
        salt = f"{obj.index}:{obj.x:.2f}:{obj.y:.2f}"
        return library.choose(obj.category, lay.furniture_seed, salt=salt, size=obj.extents())

    def _library_object(self, c, obj, entry):
        from furniture.load import load_model

        size = obj.extents()
        if size is None:
            size = [d * obj.scale for d in entry["dimensions_m"]]
        loaded = load_model(c, entry, obj.x, obj.y, obj.yaw_rad, size=size)
        if obj.z != 0.0:  # load_model stands it at z = 0; lift it onto its storey's floor
            for b in loaded.bodies:
                pos, orn = p.getBasePositionAndOrientation(b, physicsClientId=c)
                p.resetBasePositionAndOrientation(b, [pos[0], pos[1], pos[2] + obj.z], orn, physicsClientId=c)
        if obj.color and obj.kind == "model":
            for b in loaded.bodies:
                for link in range(-1, p.getNumJoints(b, physicsClientId=c)):
                    p.changeVisualShape(b, link, rgbaColor=[*obj.color, 1.0], physicsClientId=c)
        fp = loaded.footprint
        return tuple(loaded.bodies), Rect(fp.cx, fp.cy, fp.hx, fp.hy, fp.yaw_rad, obj.z, obj.z + float(loaded.size_m[2]))

    def _primitive_or_mesh(self, c, obj):
        if obj.kind == "box":
            sx, sy, sz = obj.size
            body = self._box(c, [sx / 2.0, sy / 2.0, sz / 2.0], obj.color, [obj.x, obj.y, obj.z + sz / 2.0], obj.yaw_rad)
            return body, Rect(obj.x, obj.y, sx / 2.0, sy / 2.0, obj.yaw_rad, obj.z, obj.z + sz)
        if obj.kind == "cylinder":
            col = p.createCollisionShape(p.GEOM_CYLINDER, radius=obj.radius, height=obj.height, physicsClientId=c)
            vis = p.createVisualShape(
                p.GEOM_CYLINDER, radius=obj.radius, length=obj.height, rgbaColor=[*obj.color, 1.0], physicsClientId=c
            )
            body = self._body(c, col, vis, [obj.x, obj.y, obj.z + obj.height / 2.0])
            return body, Circle(obj.x, obj.y, obj.radius, obj.z, obj.z + obj.height)
        return self._mesh(c, obj)

    def _mesh(self, c, obj):
        """Load at the origin with no rotation to read the local AABB, then place it."""
        where = f"world.objects[{obj.index}].mesh"
        lift = 0.0
        try:
            if obj.mesh_path.endswith(".urdf"):
                # URDFs are authored with their origin on the floor (pybullet_data's table is).
                body = p.loadURDF(obj.mesh_path, [0, 0, 0], useFixedBase=True, globalScaling=obj.scale, physicsClientId=c)
            else:
                scale = [obj.scale] * 3
                col = p.createCollisionShape(p.GEOM_MESH, fileName=obj.mesh_path, meshScale=scale, physicsClientId=c)
                kw = {"rgbaColor": [*obj.color, 1.0]} if obj.color else {}
                vis = p.createVisualShape(p.GEOM_MESH, fileName=obj.mesh_path, meshScale=scale, physicsClientId=c, **kw)
                body = self._body(c, col, vis, [0, 0, 0])
        except p.error as err:
            raise ValueError(f"{where}: pybullet could not load {obj.mesh_path}: {err}") from None
        links = range(-1, p.getNumJoints(body, physicsClientId=c))
        boxes = [p.getAABB(body, link, physicsClientId=c) for link in links]
        lo = np.min([b[0] for b in boxes], axis=0)
        hi = np.max([b[1] for b in boxes], axis=0)
        if np.any(hi - lo <= 0.0):
            raise ValueError(f"{where}: {obj.mesh_path} has no collision geometry to block the agent")
        if not obj.mesh_path.endswith(".urdf"):
            lift = -float(lo[2])  # bare meshes are often centred; rest them on the floor
        if obj.color and obj.mesh_path.endswith(".urdf"):
            for link in links:
                p.changeVisualShape(body, link, rgbaColor=[*obj.color, 1.0], physicsClientId=c)
        p.resetBasePositionAndOrientation(body, [obj.x, obj.y, obj.z + lift], _quat(obj.yaw_rad), physicsClientId=c)
        lcx, lcy = (lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0
        cs, sn = math.cos(obj.yaw_rad), math.sin(obj.yaw_rad)
        cx, cy = obj.x + cs * lcx - sn * lcy, obj.y + sn * lcx + cs * lcy
        hx, hy = float(hi[0] - lo[0]) / 2.0, float(hi[1] - lo[1]) / 2.0
        z0, z1 = obj.z + lift + float(lo[2]), obj.z + lift + float(hi[2])
        return body, Rect(float(cx), float(cy), hx, hy, obj.yaw_rad, z0, z1)

    # ---- agent --------------------------------------------------------------------------

    def _alive(self):
        if self._client is None:
            raise RuntimeError("World is closed")

    def _collides(self, x, y):
        hit = self._contact(x, y)
        return None if hit is None else hit[1]

    def _contact(self, x, y):
        """(point of the obstacle nearest the agent's disk at (x, y), its description) for the
        first obstacle the disk overlaps, else None."""
        r = float(self.sim["agent_radius_m"])
        for fp, what in self._obstacles:
            if fp.disk_hits(x, y, r):
                return fp.closest_point(x, y), what
        return None

    def pose(self):
        self._alive()
        return [self._x, self._y, math.radians(self._yaw_deg)]

    def height(self):
        """Feet height z of the body (0 in a one-storey world)."""
        self._alive()
        return self._z

    def step(self, action):
        self._alive()
        if action not in ACTIONS:
            raise ValueError(f"unknown action {action!r} (expected one of {', '.join(ACTIONS)})")
        collided = False
        blocked_by = None
        if action == "TURN_LEFT":
            self._yaw_deg = _wrap_deg(self._yaw_deg + float(self.sim["turn_deg"]))
        elif action == "TURN_RIGHT":
            self._yaw_deg = _wrap_deg(self._yaw_deg - float(self.sim["turn_deg"]))
        elif action == "MOVE_FORWARD" and self._terrain is not None:
            collided, contact, blocked_by = self._climb_forward()
        elif action == "MOVE_FORWARD":
            yaw = math.radians(self._yaw_deg)
            step = float(self.sim["forward_step_m"])
            dx, dy = step * math.cos(yaw), step * math.sin(yaw)
            n = max(1, math.ceil(step / SWEEP_STEP_M))
            for k in range(1, n + 1):
                hit = self._contact(self._x + dx * k / n, self._y + dy * k / n)
                if hit is not None:
                    collided = True
                    # A bumper knows where it was pressed: the map marks that point.
                    contact = [float(hit[0][0]), float(hit[0][1])]
                    break
            if not collided:
                self._x, self._y = self._x + dx, self._y + dy
        out = {"collided": collided, "pose": self.pose(), "z": self._z}
        if collided:
            out["contact"] = contact
        if blocked_by is not None:
            out["blocked_by"] = blocked_by
        return out

    def _climb_forward(self):
        """MOVE_FORWARD over a house's terrain: each sub-step of the sweep stands on the
        support under it (terrain.Terrain.stand); the first refused one stops the move.
        Returns (collided, contact, reason)."""
        yaw = math.radians(self._yaw_deg)
        step = float(self.sim["forward_step_m"])
        dx, dy = step * math.cos(yaw), step * math.sin(yaw)
        n = max(1, math.ceil(step / SWEEP_STEP_M))
        z = self._z
        for k in range(1, n + 1):
            z, why = self._terrain.stand(self._x + dx * k / n, self._y + dy * k / n, z)
            if why is not None:
                return True, [float(why[0][0]), float(why[0][1])], why[1]
        self._x, self._y, self._z = self._x + dx, self._y + dy, z
        return False, None, None

    def place_agent(self, x, y, yaw_deg, z=None):
        """Put the agent at (x, y) facing `yaw_deg` if its disk is free there; returns what it
        would collide with (and stays put) otherwise. For tools that sample views of a world
        (`bench detector`); an episode only ever moves by `step`. In a house with storeys the
        body stands on the floor within a climb of `z` (default: where it is now)."""
        self._alive()
        if self._terrain is not None:
            top, why = self._terrain.stand(float(x), float(y), self._z if z is None else float(z))
            if why is None:
                self._x, self._y, self._z, self._yaw_deg = float(x), float(y), top, _wrap_deg(float(yaw_deg))
            return None if why is None else why[1]
        hit = self._collides(float(x), float(y))
        if hit is None:
            self._x, self._y, self._yaw_deg = float(x), float(y), _wrap_deg(float(yaw_deg))
        return hit

    # ---- sensors ------------------------------------------------------------------------

    def _camera(self, client, scale, gl):
        """View and projection of the full-size camera, the projection shifted so a frame
        reduced by `scale` (and an OpenGL one) samples the full-size TinyRenderer rays."""
        s = self.sim
        w, h = s["image_width"], s["image_height"]
        yaw = math.radians(self._yaw_deg)
        # TinyRenderer never returns when the eye lies exactly in the plane of a face it sees
        # edge-on (its near-plane clip divides by zero). Agent poses and generated furniture
        # sit on the same 2.5 cm lattice, so that happens; a sub-millimetre offset off the
        # lattice avoids it and is far below the depth noise and the 5 cm map cells.
        eye = [self._x + EYE_NUDGE_M[0], self._y + EYE_NUDGE_M[1], self._z + float(s["sensor_height_m"])]
        target = [eye[0] + math.cos(yaw), eye[1] + math.sin(yaw), eye[2]]
        view = p.computeViewMatrix(eye, target, [0, 0, 1], physicsClientId=client)
        # pybullet takes the *vertical* fov; square pixels fix it from the horizontal one.
        vfov = math.degrees(2.0 * math.atan(math.tan(math.radians(s["hfov_deg"]) / 2.0) * h / w))
        near, far = self._clip_planes()
        proj = list(p.computeProjectionMatrixFOV(vfov, w / h, near, far, physicsClientId=client))
        dx, dy = renderer.projection_shift(w, h, scale, gl)
        proj[8] += dx
        proj[9] += dy
        return view, proj

    def _clip_planes(self):
        s = self.sim
        # Near below depth_min so surfaces at the minimum range still render; far beyond
        # depth_max so "no return" is a clip, not a hole in the geometry.
        near = min(0.05, float(s["depth_min_m"]) / 2.0) if s["depth_min_m"] > 0 else 0.01
        far = 2.0 * float(s["depth_max_m"]) + 1.0
        return near, far

    def _draw(self, client, gl, scale, rgb, seg):
        """(rgb or None, metric depth, seg or None) at the camera size divided by `scale`."""
        s = self.sim
        w, h = s["image_width"] // scale, s["image_height"] // scale
        view, proj = self._camera(client, scale, gl)
        skip_seg = {} if seg else {"flags": p.ER_NO_SEGMENTATION_MASK}
        _, _, rgba, zbuf, ids = p.getCameraImage(
            w,
            h,
            view,
            proj,
            **self._light,
            renderer=p.ER_BULLET_HARDWARE_OPENGL if gl else p.ER_TINY_RENDERER,
            physicsClientId=client,
            **skip_seg,
        )
        # Linearise the [0, 1] depth buffer to metric z-depth (float32 keeps the render cheap
        # and is far below a millimetre of error inside the 5 m range).
        near, far = self._clip_planes()
        zb = np.asarray(zbuf, dtype=np.float32).reshape(h, w)
        depth = np.float32(far * near) / (np.float32(far) - np.float32(far - near) * zb)
        np.clip(depth, np.float32(s["depth_min_m"]), np.float32(s["depth_max_m"]), out=depth)
        colour = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3] if rgb else None
        if seg:
            ids = np.asarray(ids, dtype=np.int32).reshape(h, w)
            # Without the link flag pybullet already returns body ids, but mask the link bits
            # in case a caller's pybullet build packs (link + 1) << 24 into the value.
            ids = np.where(ids >= 0, ids & 0xFFFFFF, -1).astype("<i4", copy=False)
        return colour, depth, ids if seg else None

    def render(self):
        """An observation frame: RGB, metric z-depth and segmentation at the configured size,
        drawn by the active renderer (see `renderer_status`)."""
        self._alive()
        if self._egl_client is None:
            rgb, depth, seg = self._draw(self._client, False, 1, rgb=True, seg=True)
        elif self._egl_quiet:
            rgb, depth, seg = self._draw(self._egl_client, True, 1, rgb=True, seg=True)
        else:
            with renderer.captured_c_output():  # the plugin prints the GL vendor on stdout once
                rgb, depth, seg = self._draw(self._egl_client, True, 1, rgb=True, seg=True)
            self._egl_quiet = True
        s = self.sim
        w, h = s["image_width"], s["image_height"]
        depth_bytes = depth.astype("<f4", copy=False).tobytes()
        if self._camera_poses is not None:
            eye = [self._x + EYE_NUDGE_M[0], self._y + EYE_NUDGE_M[1], self._z + float(s["sensor_height_m"])]
            self._camera_poses[frame_key(depth_bytes)] = [*eye, math.radians(self._yaw_deg)]
            while len(self._camera_poses) > CAMERA_POSE_LOG:
                self._camera_poses.popitem(last=False)
        return {"width": w, "height": h, "rgb": rgb.tobytes(), "depth": depth_bytes, "seg": seg.tobytes()}

    def remember_camera_poses(self):
        """From now on, remember where each rendered frame was taken (for sensor models whose
        errors depend on the view; the agent never reads this)."""
        if self._camera_poses is None:
            self._camera_poses = OrderedDict()

    def camera_pose_of(self, key):
        """[x, y, z, yaw_rad] of the camera that rendered the frame with this frame_key, or
        None for a frame this world did not render recently."""
        pose = self._camera_poses.get(key) if self._camera_poses is not None else None
        return list(pose) if pose is not None else None

    def render_depth(self, scale, egl=False):
        """A map depth frame: metric z-depth only, (width / scale) x (height / scale), from
        TinyRenderer; pixel (i, j) is the ray of full-size pixel (scale * i, scale * j).
        `egl=True` draws it with the EGL client instead (`harnessvln bench render` does, to
        show which is faster at this size)."""
        self._alive()
        w, h = self.sim["image_width"], self.sim["image_height"]
        if isinstance(scale, bool) or not isinstance(scale, int) or scale < 1 or w % scale or h % scale:
            raise ValueError(f"render_depth: scale must be a positive integer dividing {w}x{h}, got {scale!r}")
        if egl and self._egl_client is None:
            raise ValueError("render_depth: egl=True, but EGL is not active in this world")
        client = self._egl_client if egl else self._client
        _, depth, _ = self._draw(client, egl, scale, rgb=False, seg=False)
        return {"width": w // scale, "height": h // scale, "scale": scale, "depth": depth.astype("<f4", copy=False).tobytes()}

    def renderer_status(self):
        """What draws observation frames: {requested, active, reason}."""
        return dict(self._renderer)

    def has_storeys(self):
        """The body moves over more than one floor (a house with storeys, a scan whose
        walkable surfaces show several)."""
        return self._terrain is not None

    def labels(self):
        self._alive()
        return dict(self._labels)

    def close(self):
        if self._egl_client is not None:
            try:
                renderer.disconnect_quietly(self._egl_client)
            finally:
                self._egl_client = None
        if self._client is not None:
            try:
                p.disconnect(physicsClientId=self._client)
            finally:
                self._client = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass
