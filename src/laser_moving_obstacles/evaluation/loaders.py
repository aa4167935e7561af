"""Loaders of runs and ground truth: bags (MovingObstacleArray, Odometry, PoseStamped, LaserScan),
TUM trajectory files and CSV object annotations."""
import csv
import functools
import math

import numpy as np

from .objects import ScanObjects, pair_scans
from .sensor_frame import world_to_sensor
from .trajectory import Trajectory

MOVING_STATE = 2
UNKNOWN_STATE = 0
NO_REASON = -1  # an obstacle of a bag older than the reasons


@functools.lru_cache(maxsize=None)
def _state_and_reason_words():
    """{state: word}, {reason: words} from the message's constants (``MovingObstacle.REASON_*``)."""
    from laser_moving_obstacles.msg import MovingObstacle  # built with the package
    states = {MovingObstacle.UNKNOWN: 'UNKNOWN', MovingObstacle.STATIC: 'STATIC', MovingObstacle.MOVING: 'MOVING'}
    reasons = {getattr(MovingObstacle, name): name[len('REASON_'):].lower().replace('_', ' ')
               for name in dir(MovingObstacle) if name.startswith('REASON_')}
    return states, reasons


def state_reason_label(state, reason):
    """'STATIC displacement', 'UNKNOWN too young', ...: a detection's state and reason in words."""
    states, reasons = _state_and_reason_words()
    words = states.get(state, 'state %d' % state)
    return words if reason == NO_REASON else '%s %s' % (words, reasons.get(reason, 'reason %d' % reason))


def yaw_of(orientation):
    """Yaw of a quaternion (planar rotation assumed)."""
    return math.atan2(2.0 * (orientation.w * orientation.z + orientation.x * orientation.y),
                      1.0 - 2.0 * (orientation.y ** 2 + orientation.z ** 2))


def read_tum(path):
    """TUM trajectory ``t x y z qx qy qz qw`` (comments with #) as a planar Trajectory."""
    rows = []
    with open(str(path)) as stream:
        for number, line in enumerate(stream, start=1):
            fields = line.split('#', 1)[0].split()
            if not fields:
                continue
            if len(fields) != 8:
                raise ValueError('%s: line %d: expected 8 fields (t x y z qx qy qz qw), found %d'
                                 % (path, number, len(fields)))
            t, x, y, _, qx, qy, qz, qw = (float(value) for value in fields)
            rows.append((t, x, y, math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))))
    if not rows:
        raise ValueError('%s: no pose' % path)
    data = np.array(rows)
    return Trajectory(data[:, 0], data[:, 1:3], data[:, 3])


def read_object_csv(path):
    """CSV with header ``stamp,id,x,y`` and optional ``moving`` (0/1), ``beams`` (0 = hidden),
    ``vx,vy`` (m/s, sensor axes): one ScanObjects per stamp, sensor frame. Without ``moving`` every
    object counts as moving. A row with a stamp and no id is a scan without any object."""
    by_stamp = {}
    with open(str(path), newline='') as stream:
        reader = csv.DictReader(stream)
        missing = {'stamp', 'id', 'x', 'y'} - set(reader.fieldnames or [])
        if missing:
            raise ValueError('%s: header lacks %s' % (path, ', '.join(sorted(missing))))
        has_velocity = {'vx', 'vy'} <= set(reader.fieldnames)
        for number, row in enumerate(reader, start=2):
            try:
                if not (row.get('id') or '').strip():
                    by_stamp.setdefault(float(row['stamp']), [])
                    continue
                entry = (int(row['id']), float(row['x']), float(row['y']),
                         bool(int(row.get('moving') or 1)), int(row.get('beams') or 1) > 0,
                         float(row['vx']) if has_velocity else 0.0, float(row['vy']) if has_velocity else 0.0)
                by_stamp.setdefault(float(row['stamp']), []).append(entry)
            except (TypeError, ValueError) as error:
                raise ValueError('%s: line %d: %s' % (path, number, error))
    scans = []
    for stamp in sorted(by_stamp):
        rows = by_stamp[stamp]
        scans.append(ScanObjects(
            stamp, [r[0] for r in rows], [(r[1], r[2]) for r in rows], [r[3] for r in rows],
            velocities=[(r[5], r[6]) for r in rows] if has_velocity else None,
            visible=[r[4] for r in rows]))
    return scans


def sensor_frame_objects(array_message, truth=False):
    """A detector's MovingObstacleArray, or the simulator's GroundTruthObjectArray, as ScanObjects
    in the sensor frame (its ``sensor_pose``). Bags of older simulators carry the ground truth as a
    MovingObstacleArray (``truth``): there ``observations`` is the number of beams hitting it."""
    if hasattr(array_message, 'objects'):
        return _ground_truth_objects(array_message)
    obstacles = array_message.obstacles
    states = None if truth else [o.state for o in obstacles]
    reasons = None if truth else [getattr(o, 'reason', NO_REASON) for o in obstacles]  # none in 0.1.0 bags
    return _scan_objects(array_message, obstacles, [o.state == MOVING_STATE for o in obstacles],
                         visible=[o.observations > 0 for o in obstacles] if truth else None,
                         decided=[o.state != UNKNOWN_STATE for o in obstacles], states=states, reasons=reasons)


def _ground_truth_objects(array_message):
    objects = array_message.objects
    return _scan_objects(array_message, objects, [o.moving for o in objects],
                         visible=[o.beams > 0 for o in objects], decided=None)


def _scan_objects(array_message, objects, moving, visible, decided, states=None, reasons=None):
    """ScanObjects of the positions, velocities and displacements of objects (of the array), in
    the array's sensor frame."""
    sensor_pose = _sensor_pose(array_message)
    positions = np.array([[o.position.x, o.position.y] for o in objects]).reshape(-1, 2)
    velocities = np.array([[o.velocity.x, o.velocity.y] for o in objects]).reshape(-1, 2)
    return ScanObjects(
        array_message.header.stamp.to_sec(), [o.id for o in objects], world_to_sensor(positions, sensor_pose),
        moving, velocities=world_to_sensor(velocities, (0.0, 0.0, sensor_pose[2])), visible=visible,
        score=[o.displacement for o in objects], decided=decided, states=states, reasons=reasons)


def outlines_in_sensor_frame(array_message):
    """(id, outline N x 2) of every obstacle in the sensor frame; of an obstacle seen in parts (a
    person), one per part, with the part's id: a person's outline joins its legs'."""
    sensor_pose = _sensor_pose(array_message)
    pieces = [piece for o in array_message.obstacles for piece in (getattr(o, 'parts', None) or [o])]
    return [(piece.id, world_to_sensor([[p.x, p.y] for p in piece.outline], sensor_pose)) for piece in pieces]


def _sensor_pose(array_message):
    """(x, y, yaw) of a MovingObstacleArray's sensor_pose."""
    pose = array_message.sensor_pose
    return pose.position.x, pose.position.y, yaw_of(pose.orientation)


def trajectory_from_messages(messages):
    """Trajectory of nav_msgs/Odometry or geometry_msgs/PoseStamped messages."""
    stamps, xy, yaw = [], [], []
    for message in messages:
        pose = message.pose.pose if hasattr(message.pose, 'pose') else message.pose
        stamps.append(message.header.stamp.to_sec())
        xy.append((pose.position.x, pose.position.y))
        yaw.append(yaw_of(pose.orientation))
    return Trajectory(np.array(stamps), np.array(xy).reshape(-1, 2), np.unwrap(np.array(yaw)) if yaw else np.zeros(0))


def read_bag_topics(path, topics):
    """{topic: [messages]} of the given topics (absolute names), in bag order; DatasetError for a
    file that is not a readable bag."""
    from laser_moving_obstacles.datasets.bag_source import open_bag
    found = {topic: [] for topic in topics}
    if not found:
        return found  # rosbag reads every topic when given none
    with open_bag(path) as bag:
        for topic, message, _ in bag.read_messages(topics=list(topics)):
            found[topic].append(message)
    return found


def bag_topics(path):
    from laser_moving_obstacles.datasets.bag_source import open_bag
    with open_bag(path) as bag:
        return set(bag.get_type_and_topic_info().topics)


def run_and_truth_pairs(run_bag, truth_bag, max_time_difference):
    """A detector run's scans paired with the ground truth of the simulated bag it ran over
    (``objects.pair_scans``), both in the sensor frame."""
    arrays = read_bag_topics(str(run_bag), ['/moving_obstacles'])['/moving_obstacles']
    truth = read_bag_topics(str(truth_bag), ['/ground_truth/obstacles'])['/ground_truth/obstacles']
    return pair_scans([sensor_frame_objects(array) for array in arrays],
                      [sensor_frame_objects(message, truth=True) for message in truth], max_time_difference)
