"""The simulator's ground truth as GroundTruthObjectArray messages (msg/), one per scan. The world's
static objects lead every frame in the same order and change only in their beam counts: their
messages are built once and reused."""
from geometry_msgs.msg import Point, Vector3
from laser_moving_obstacles.msg import GroundTruthObject, GroundTruthObjectArray

from laser_moving_obstacles.ros_output import planar_pose

from .stamps import ros_time


def _object_message(truth, k, time_origin):
    """GroundTruthObject of the k-th object of an ObjectTruth."""
    return GroundTruthObject(
        id=int(truth.ids[k]), kind=str(truth.kinds[k]), moving=bool(truth.moving[k]),
        position=Point(float(truth.positions[k, 0]), float(truth.positions[k, 1]), 0.0),
        velocity=Vector3(float(truth.velocities[k, 0]), float(truth.velocities[k, 1]), 0.0),
        beams=int(truth.beams[k]), displacement=float(truth.displacements[k]),
        first_seen=ros_time(time_origin + float(truth.first_seen[k])),
        outline=[Point(float(x), float(y), 0.0) for x, y in truth.outlines[k]])


class GroundTruthMessages:
    """Builds the ground-truth array of SimFrames whose first `static_count` objects are the
    world's static ones. The array and the static objects' messages are reused from call to
    call: publish or serialise one before asking for the next."""

    def __init__(self, world_frame, time_origin, static_count):
        self.time_origin = time_origin
        self.static_count = static_count
        self._static = None
        self._array = GroundTruthObjectArray()
        self._array.header.frame_id = world_frame

    def message(self, stamp, frame):
        truth = frame.objects
        if self._static is None:
            self._static = [_object_message(truth, k, self.time_origin) for k in range(self.static_count)]
        beams = truth.beams.tolist()
        for k, static in enumerate(self._static):
            static.beams = beams[k]
        moving = [_object_message(truth, k, self.time_origin) for k in range(self.static_count, len(truth.ids))]
        self._array.header.stamp = stamp
        self._array.sensor_pose = planar_pose(*frame.sensor_pose)
        self._array.objects = self._static + moving
        return self._array
