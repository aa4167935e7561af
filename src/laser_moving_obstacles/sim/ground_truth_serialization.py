"""Fast serialisation of ground-truth MovingObstacleArray messages for bags: the same bytes as
the generated message's serialize(), with the parts of static objects that never change (all
but the beam count) packed once."""
import math
import struct

import numpy as np

from laser_moving_obstacles.msg import MovingObstacle, MovingObstacleArray

from .stamps import split_time

_OBSTACLE_HEAD = struct.Struct('<IBf3d3d4f')
_COUNT = struct.Struct('<I')
_TAIL = struct.Struct('<If2I')
# A true object is whole (no parts), and its state is that of its own motion.
_NO_PARTS = struct.pack('<IB', 0, MovingObstacle.REASON_DISPLACEMENT)
_HEADER = struct.Struct('<3I')
_POSE = struct.Struct('<7d')


def _points(points):
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    xyz = np.zeros((len(points), 3))
    xyz[:, :2] = points
    return _COUNT.pack(len(points)) + xyz.astype('<f8').tobytes()


def _obstacle_head(object_id, moving, position, velocity, outline):
    state = MovingObstacle.MOVING if moving else MovingObstacle.STATIC
    head = _OBSTACLE_HEAD.pack(int(object_id), state, 1.0, float(position[0]), float(position[1]), 0.0,
                               float(velocity[0]), float(velocity[1]), 0.0, 0.0, 0.0, 0.0, 0.0)
    # no significant points, no apparent flags
    return head + _COUNT.pack(0) + _COUNT.pack(0) + _points(outline)


class GroundTruthSerializer:
    """Serialises the ground-truth array of SimFrames; `static_count` leading objects of every
    frame are the world's static objects, in the same order."""

    def __init__(self, static_objects, world_frame, time_origin):
        self.time_origin = time_origin
        frame_id = world_frame.encode()
        self.frame_id = _COUNT.pack(len(frame_id)) + frame_id
        self.static_heads = [_obstacle_head(o.id, False, o.position, (0.0, 0.0), o.outline)
                             for o in static_objects]
        self.static_tail = struct.pack('<f2I', 0.0, *split_time(time_origin)) + _NO_PARTS

    @property
    def message_type(self):
        return MovingObstacleArray

    def serialize(self, frame):
        """Bytes of the frame's ground-truth MovingObstacleArray (header.seq 0)."""
        truth = frame.objects
        stamp = split_time(self.time_origin + frame.stamp)
        pose = frame.sensor_pose
        parts = [_HEADER.pack(0, *stamp), self.frame_id,
                 _POSE.pack(float(pose[0]), float(pose[1]), 0.0, 0.0, 0.0,
                            math.sin(0.5 * pose[2]), math.cos(0.5 * pose[2])),
                 _COUNT.pack(len(truth.ids))]
        static_count = len(self.static_heads)
        beams = truth.beams.tolist()
        for k in range(static_count):
            parts.append(self.static_heads[k])
            parts.append(_COUNT.pack(beams[k]))
            parts.append(self.static_tail)
        for k in range(static_count, len(truth.ids)):
            parts.append(_obstacle_head(truth.ids[k], truth.moving[k], truth.positions[k],
                                        truth.velocities[k], truth.outlines[k]))
            parts.append(_TAIL.pack(beams[k], float(truth.displacements[k]),
                                    *split_time(self.time_origin + float(truth.first_seen[k]))))
            parts.append(_NO_PARTS)
        return b''.join(parts)
