"""pymunk physics of the fetch room: a velocity-controlled robot, objects, a joint gripper.

* Top-down, no gravity; ``SolverMode.BASELINE`` set explicitly; fixed step ``dt``.
* The robot is a dynamic circle (5 kg, no rotation) pulled by a pivot joint towards a kinematic
  *control body* whose velocity is the commanded velocity: a velocity controller whose force is
  limited to :data:`DRIVE_FORCE`, so the solver stops it at walls (no tunnelling).
* Objects are dynamic circles with floor friction (pivot and gear joints to the static body with
  zero bias and a small maximum force), so the robot can push and knock them; the ``fixed``
  object of a layout (scenario ``doomed``) has unlimited floor friction and collides with
  nothing (bolted down, flush with the floor: the robot drives over it); it never moves.
* The gripper is a pivot joint (limited force) created by :meth:`World.grasp` between the robot
  and an object near it; it pulls the object against the robot's rim in the direction it was
  grasped from. A held object is lifted: it collides with nothing until :meth:`World.release`.
* Walls and obstacles are static boxes; robot-wall contacts are counted in ``collisions``.
"""

from __future__ import annotations

import math

import pymunk
from evobt.envs.fetch.layout import OBJECT_R, ROBOT_R, Layout
from evobt.envs.fetch.navigation import Box
from evobt.envs.stepping import Stepper

ROBOT_MASS = 5.0
DRIVE_FORCE = 40.0  # N: at most 8 m/s^2 for the robot
OBJECT_MASS = 1.0
FLOOR_FRICTION = 3.0  # N
GRIP_FORCE = 40.0  # N
HOLD_DIST = ROBOT_R + OBJECT_R + 0.01

_ROBOT, _OBJECT, _WALL = 1, 2, 3

try:  # pymunk's C functions: reading a position without building a Vec2d is 3x quicker
    from pymunk._chipmunk_cffi import lib as _cp

    _GET_POSITION = _cp.cpBodyGetPosition
    _SET_VELOCITY = _cp.cpBodySetVelocity
    _SET_FRICTION = _cp.cpShapeSetFriction
    _SET_COLLISION_TYPE = _cp.cpShapeSetCollisionType
    _SET_MAX_BIAS = _cp.cpConstraintSetMaxBias
    _SET_MAX_FORCE = _cp.cpConstraintSetMaxForce
except (ImportError, AttributeError):  # pragma: no cover - another pymunk layout
    _GET_POSITION = _SET_VELOCITY = _SET_FRICTION = _SET_COLLISION_TYPE = None
    _SET_MAX_BIAS = _SET_MAX_FORCE = None
_copysign = math.copysign
_NOTHING = pymunk.ShapeFilter(categories=0, mask=0)
_EVERYTHING = pymunk.ShapeFilter()


def _shape_props(shape: pymunk.Shape, friction: float, collision_type: int) -> None:
    """``shape.friction`` and ``shape.collision_type`` set (pymunk's property setters are
    plain calls of these C setters: called directly when reachable, a world has dozens)."""
    if _SET_FRICTION is None:  # the plain pymunk path
        shape.friction = friction
        shape.collision_type = collision_type
    else:
        ptr = shape._shape
        _SET_FRICTION(ptr, friction)
        _SET_COLLISION_TYPE(ptr, collision_type)


def _joint_limits(joint: pymunk.Constraint, max_bias: float, max_force: float) -> None:
    """``joint.max_bias`` and ``joint.max_force`` set (as :func:`_shape_props`)."""
    if _SET_MAX_BIAS is None:  # the plain pymunk path
        joint.max_bias = max_bias
        joint.max_force = max_force
    else:
        ptr = joint._constraint
        _SET_MAX_BIAS(ptr, max_bias)
        _SET_MAX_FORCE(ptr, max_force)


def _same(a: float, b: float) -> bool:
    """``a`` and ``b`` are the same float, the sign of a zero included."""
    return a == b and (a != 0.0 or math.copysign(1.0, a) == math.copysign(1.0, b))


class World:
    """The physics of one episode, built from a :class:`Layout` (rebuild to reset)."""

    def __init__(self, layout: Layout, dt: float) -> None:
        self.dt = dt
        self.collisions = 0
        space = pymunk.Space()
        space.solver_mode = pymunk.SolverMode.BASELINE
        space.gravity = (0.0, 0.0)
        space.iterations = 10
        space.collision_slop = 0.005  # metres (the default 0.1 is meant for pixels)
        self.space = space
        self.stepper = Stepper(space, dt)  #: the physics steps (benchmarks time them)
        static = space.static_body
        self.wall_shapes: list[pymunk.Shape] = [self._box_shape(b) for b in layout.walls]
        space.add(*self.wall_shapes)  # one call, the same shapes added in the same order

        self.robot = pymunk.Body(ROBOT_MASS, math.inf)
        self.robot.position = layout.robot
        rshape = pymunk.Circle(self.robot, ROBOT_R)
        _shape_props(rshape, 0.3, _ROBOT)
        self.control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        self.control.position = layout.robot
        drive = pymunk.PivotJoint(self.control, self.robot, (0, 0), (0, 0))
        _joint_limits(drive, 0.0, DRIVE_FORCE)
        space.add(self.robot, rshape, self.control, drive)

        self.objects: list[pymunk.Body] = []
        self.object_shapes: list[pymunk.Circle] = []
        for i, p in enumerate(layout.objects):
            body = pymunk.Body(OBJECT_MASS, pymunk.moment_for_circle(OBJECT_MASS, 0, OBJECT_R))
            body.position = p
            shape = pymunk.Circle(body, OBJECT_R)
            _shape_props(shape, 0.5, _OBJECT)
            slide = pymunk.PivotJoint(static, body, (0, 0), (0, 0))
            _joint_limits(slide, 0.0, math.inf if i == layout.fixed else FLOOR_FRICTION)
            spin = pymunk.GearJoint(static, body, 0.0, 1.0)
            _joint_limits(spin, 0.0, math.inf if i == layout.fixed else 0.2)
            if i == layout.fixed:  # bolted down and flush with the floor: driven over
                shape.filter = _NOTHING
            space.add(body, shape, slide, spin)
            self.objects.append(body)
            self.object_shapes.append(shape)
        self.held = -1
        self._grip: pymunk.PivotJoint | None = None
        self._driven = (0.0, 0.0)  # the control body's velocity (it starts at rest)
        self._robot_ptr = self.robot._body  # the C bodies, for read_into and drive
        self._control_ptr = self.control._body
        self._object_ptrs = [b._body for b in self.objects]
        self.grip_anchor = (0.0, 0.0)

        def count(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
            self.collisions += 1

        space.on_collision(_ROBOT, _WALL, begin=count)

    def add_box(self, b: Box) -> None:
        """Add a static wall box (also used when an obstacle appears)."""
        shape = self._box_shape(b)
        self.space.add(shape)
        self.wall_shapes.append(shape)

    def _box_shape(self, b: Box) -> pymunk.Poly:
        """A wall box's shape on the static body, not added yet."""
        x0, x1, y0, y1 = b.cx - b.hw, b.cx + b.hw, b.cy - b.hh, b.cy + b.hh
        shape = pymunk.Poly(self.space.static_body, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        _shape_props(shape, 0.3, _WALL)
        return shape

    def drive(self, vx: float, vy: float) -> None:
        """Command the robot's velocity (m/s) for the next steps (a command equal to the
        current one is not sent again: the control body keeps its velocity)."""
        dx, dy = self._driven
        if (  # _same(vx, dx) and _same(vy, dy), written out
            vx == dx
            and vy == dy
            and (vx != 0.0 or _copysign(1.0, vx) == _copysign(1.0, dx))
            and (vy != 0.0 or _copysign(1.0, vy) == _copysign(1.0, dy))
        ):
            return
        self._driven = (vx, vy)
        if _SET_VELOCITY is None:  # the plain pymunk path
            self.control.velocity = (vx, vy)
        else:
            _SET_VELOCITY(self._control_ptr, (vx, vy))

    def read_into(self, ox: list[float], oy: list[float]) -> tuple[float, float]:
        """Write the objects' x and y into ``ox`` and ``oy`` (in place) and return the
        robot's x and y: the bodies read once, bit-identical to ``body.position``."""
        get = _GET_POSITION
        if get is None:  # the plain pymunk path
            for i, b in enumerate(self.objects):
                ox[i], oy[i] = b.position
            rx, ry = self.robot.position
            return rx, ry
        for i, ptr in enumerate(self._object_ptrs):
            q = get(ptr)
            ox[i] = q.x
            oy[i] = q.y
        p = get(self._robot_ptr)
        return p.x, p.y

    def step(self, n: int) -> None:
        """Advance ``n`` fixed physics steps."""
        self.stepper.run(n)

    def grasp(self, i: int) -> None:
        """Close the gripper on object ``i`` (which must be near; the caller checks)."""
        if self.held >= 0:
            return
        body = self.objects[i]
        rx, ry = self.robot.position
        ox, oy = body.position
        d = math.hypot(ox - rx, oy - ry) or 1.0
        self.grip_anchor = ((ox - rx) / d * HOLD_DIST, (oy - ry) / d * HOLD_DIST)
        joint = pymunk.PivotJoint(self.robot, body, self.grip_anchor, (0, 0))
        joint.max_force = GRIP_FORCE
        joint.max_bias = 3.0
        self.object_shapes[i].filter = _NOTHING
        self.space.add(joint)
        self._grip = joint
        self.held = i

    def release(self) -> None:
        """Open the gripper (place, or a slip); the object collides again."""
        if self.held < 0:
            return
        self.space.remove(self._grip)
        self.object_shapes[self.held].filter = _EVERYTHING
        self._grip = None
        self.held = -1
