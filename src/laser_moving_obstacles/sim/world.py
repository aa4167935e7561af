"""A simulated world: static shapes, moving obstacles, the robot's trajectory, the scanner and
its mounting, and the odometry's errors. Builds the ray-casting primitives."""
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from .materials import material_index
from .raycast import Primitives
from .robot_trajectory import RobotTrajectory
from .scanner import ScannerModel


@dataclass
class StaticObject:
    """A static shape (wall, box, circle, table, chair) with its primitives in the world frame."""
    id: int
    kind: str
    material: str
    position: np.ndarray   # (2,) m, reference point reported in the ground truth
    outline: np.ndarray    # (K, 2) m, corner points (empty for round shapes)
    segments: np.ndarray   # (S, 4) m
    circles: np.ndarray    # (C, 3) m


@dataclass
class MovingObject:
    """A moving obstacle (RigidObstacle or WalkingPerson) with its id and material."""
    id: int
    kind: str
    material: str
    obstacle: object


@dataclass
class SensorMount:
    """Pose of the scanner on base_link (m, rad), and the random jitter of a loose mounting:
    per scan, Gaussian offsets of sigma jitter_xy (m, each axis) and jitter_yaw (rad)."""
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    jitter_xy: float = 0.0
    jitter_yaw: float = 0.0


@dataclass
class OdometryErrors:
    """Wheel odometry of a differential drive. Relative errors are (assumed / true - 1)."""
    track: float = 0.4                     # m, true distance between the wheels
    wheel_radius_error_left: float = 0.0   # relative
    wheel_radius_error_right: float = 0.0  # relative
    track_error: float = 0.0               # relative
    wheel_noise: float = 0.0               # m / sqrt(m): sigma of a wheel's travel per sqrt(m)
    # Slip: episodes start at random (this many per metre travelled); in each, both wheels report
    # a travel the robot did not make, drawn in [slip_distance_min, slip_distance_max] m and spread
    # over slip_duration s.
    slip_per_metre: float = 0.0
    slip_distance_min: float = 0.2         # m
    slip_distance_max: float = 1.0         # m
    slip_duration: float = 1.0             # s


@dataclass
class World:
    name: str
    description: str
    duration: float                 # s, default length of an offline run
    scanner: ScannerModel
    mount: SensorMount
    motion_during_sweep: bool
    robot: RobotTrajectory
    odometry: OdometryErrors
    static_objects: List[StaticObject] = field(default_factory=list)
    moving_objects: List[MovingObject] = field(default_factory=list)
    source: Optional[str] = None

    @property
    def object_ids(self):
        """Ids of all objects: static ones first, then moving ones (the object index order)."""
        return np.array([o.id for o in self.static_objects] + [o.id for o in self.moving_objects],
                        dtype=int)

    def static_primitives(self):
        """Primitives of the static objects in the world frame."""
        parts = []
        for index, obj in enumerate(self.static_objects):
            code = material_index(obj.material)
            parts.append(_primitives(obj.segments, obj.circles, 0, index, code))
        return Primitives.concatenate(parts)

    def moving_primitives(self):
        """Primitives of the moving obstacles in their bodies' frames, and per body the index of
        its obstacle in moving_objects."""
        parts = []
        body_owner = []
        offset = len(self.static_objects)
        for index, obj in enumerate(self.moving_objects):
            code = material_index(obj.material)
            for segments, circles in obj.obstacle.body_primitives():
                parts.append(_primitives(segments, circles, len(body_owner), offset + index, code))
                body_owner.append(index)
        return Primitives.concatenate(parts), np.array(body_owner, dtype=int)


def _primitives(segments, circles, body, object_index, material_code):
    segments = np.asarray(segments, dtype=float).reshape(-1, 4)
    circles = np.asarray(circles, dtype=float).reshape(-1, 3)
    s, c = len(segments), len(circles)
    return Primitives(segments[:, :2], segments[:, 2:], np.full(s, body), np.full(s, object_index),
                      np.full(s, material_code), circles[:, :2], circles[:, 2], np.full(c, body),
                      np.full(c, object_index), np.full(c, material_code))
