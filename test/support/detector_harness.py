"""What the rostest nodes of test/ros share: scans of a synthetic room seen by a scanner on a robot
that drives along x, a thread that publishes them live as a driver does, the detector's outputs
recorded by stamp with their arrival times, a check that every float of a message is finite, the
detector's process memory and diagnostics, a TF publisher that can leave the graph and come
back, and how a test node waits for the detector, drives its robot through phases of the stream and
runs.

The test nodes run through catkin's relays in devel/lib, which execute their source file: each
puts its own folder's ../support on sys.path to import this module.
"""
import collections
import math
import sys
import threading
import time
import xmlrpc.client

import numpy
import rosgraph
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from laser_moving_obstacles.msg import MovingObstacleArray
from laser_moving_obstacles.ros_output import planar_transform
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

SCAN_PERIOD = 0.025          # s, a 40 Hz scanner (Hokuyo UTM-30LX)
BEAM_COUNT = 1081            # 270 deg at 0.25 deg
ANGLE_MIN = -math.radians(135.0)
ANGLE_INCREMENT = math.radians(0.25)

# A scanner on base_link: x ahead of base_link's origin (m) and heading (rad).
Mounting = collections.namedtuple('Mounting', 'x yaw')
FRONT_MOUNTING = Mounting(0.2, 0.0)       # frame 'laser', as the .test files publish it
REAR_MOUNTING = Mounting(-0.2, math.pi)    # frame 'laser_rear', where a .test publishes it
MOUNTING_X = FRONT_MOUNTING.x

ROOM_WALLS = (
    # Outer walls of an 8 m x 5 m room, then a pillar and a cabinet that break its symmetry.
    ((-3.0, -2.0), (5.0, -2.0)), ((5.0, -2.0), (5.0, 3.0)), ((5.0, 3.0), (-3.0, 3.0)),
    ((-3.0, 3.0), (-3.0, -2.0)),
    ((2.0, 1.0), (2.4, 1.0)), ((2.4, 1.0), (2.4, 1.4)), ((2.4, 1.4), (2.0, 1.4)), ((2.0, 1.4), (2.0, 1.0)),
    ((-2.0, -2.0), (-2.0, -1.2)), ((-2.0, -1.2), (-1.0, -1.2)), ((-1.0, -1.2), (-1.0, -2.0)),
)


def box_walls(center_x, center_y, half_size):
    """The four walls of a square box, to add to ROOM_WALLS as an object that moves."""
    x0, x1, y0, y1 = center_x - half_size, center_x + half_size, center_y - half_size, center_y + half_size
    return (((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0)))


def room_ranges(sensor_x, sensor_y, angle_min, angle_increment, beam_count, range_max=30.0, heading=0.0,
                walls=ROOM_WALLS):
    """Ranges of a scanner at (sensor_x, sensor_y) facing `heading` among `walls`; +inf where nothing is hit."""
    angles = heading + angle_min + angle_increment * numpy.arange(beam_count)
    directions = numpy.stack([numpy.cos(angles), numpy.sin(angles)], axis=1)
    walls = numpy.array(walls, dtype=float)
    start = walls[:, 0, :] - (sensor_x, sensor_y)
    along = walls[:, 1, :] - walls[:, 0, :]
    # Ray t * d meets wall start + s * along: solve [d, -along] [t, s]^T = start.
    determinant = directions[:, None, 0] * -along[None, :, 1] + along[None, :, 0] * directions[:, None, 1]
    with numpy.errstate(divide='ignore', invalid='ignore'):
        t = (start[None, :, 0] * -along[None, :, 1] + along[None, :, 0] * start[None, :, 1]) / determinant
        s = (directions[:, None, 0] * start[None, :, 1] - directions[:, None, 1] * start[None, :, 0]) / determinant
    hit = (numpy.abs(determinant) > 1e-12) & (t > 0.0) & (s >= 0.0) & (s <= 1.0)
    distances = numpy.where(hit, t, numpy.inf).min(axis=1)
    distances[distances >= range_max] = numpy.inf
    return distances


def scanner_ranges(robot_x, mounting=FRONT_MOUNTING, walls=ROOM_WALLS):
    """The ranges of the standard scan seen by a scanner so mounted on a robot at (robot_x, 0) heading +x."""
    return room_ranges(robot_x + mounting.x, 0.0, ANGLE_MIN, ANGLE_INCREMENT, BEAM_COUNT, heading=mounting.yaw,
                       walls=walls)


def make_scan(stamp, robot_x=0.0, frame_id='laser', beam_count=BEAM_COUNT, angle_increment=ANGLE_INCREMENT,
              ranges=None):
    """A LaserScan of the room seen from the front scanner of a robot at (robot_x, 0), or of `ranges`;
    angle_max agrees with beam_count."""
    scan = LaserScan()
    scan.header.stamp = stamp
    scan.header.frame_id = frame_id
    scan.angle_min = ANGLE_MIN
    scan.angle_increment = angle_increment
    scan.angle_max = scan.angle_min + (beam_count - 1) * angle_increment
    scan.time_increment = SCAN_PERIOD / 1440.0
    scan.scan_time = SCAN_PERIOD
    scan.range_min = 0.05
    scan.range_max = 30.0
    if ranges is None:
        ranges = room_ranges(robot_x + MOUNTING_X, 0.0, scan.angle_min, angle_increment, beam_count)
    scan.ranges = ranges if isinstance(ranges, list) else numpy.asarray(ranges, dtype=float).tolist()
    return scan


def wait_for(condition, timeout=20.0):
    """Waits until condition() holds, at most `timeout` s of wall time; returns whether it holds."""
    deadline = time.monotonic() + timeout
    while not condition() and time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.05)
    return condition()


def wait_for_detector(stream, wheels=None):
    """Waits until the detector subscribed to the scans of `stream` (a ScanStream) and, given `wheels`
    (a TransformPublisher), its TF listener to /tf; then half a second for the test's own subscriptions."""
    if not stream.wait_for_subscriber():
        raise AssertionError('the detector never subscribed to scan')
    if wheels is not None and not wait_for(lambda: wheels.publisher.get_num_connections() > 0):
        raise AssertionError("the detector's TF listener never subscribed to /tf")
    time.sleep(0.5)


def stamps_in_phase(stamps, phase_starts, index):
    """Those of `stamps` in phase `index` of a test whose phases began at `phase_starts` (in order)."""
    begin = phase_starts[index]
    end = phase_starts[index + 1] if index + 1 < len(phase_starts) else None
    return [stamp for stamp in stamps if stamp >= begin and (end is None or stamp < end)]


def run_test_node(node_name, test_case):
    """Runs `test_case` (a unittest.TestCase) as the rostest node `node_name` of this package."""
    rospy.init_node(node_name)
    rostest.rosrun('laser_moving_obstacles', node_name, test_case, sys.argv)


def non_finite_fields(message, path='message'):
    """The paths of the float fields of a message (nested messages and arrays included) that are NaN or
    infinite."""
    if isinstance(message, float):
        return [] if math.isfinite(message) else [path]
    if isinstance(message, (list, tuple)):
        return [bad for index, item in enumerate(message)
                for bad in non_finite_fields(item, '%s[%d]' % (path, index))]
    return [bad for slot in getattr(message, '__slots__', ())
            for bad in non_finite_fields(getattr(message, slot), path + '.' + slot)]


def planar_distance(a, b):
    """Distance in the plane between two geometry_msgs Points."""
    return math.hypot(a.x - b.x, a.y - b.y)


class DetectorOutputs(object):
    """What a detector published on `moving_obstacles` and `laser_odom` (under `namespace`), by stamp,
    when each laser_odom arrived (time.monotonic()), what it logged on /rosout, and the errors any
    node logged there."""

    def __init__(self, detector_name, namespace='', keep_obstacles_every=1):
        """`keep_obstacles_every` > 1 keeps only every so many moving_obstacles messages (all their
        stamps are in obstacle_order): under load, thousands of them would fill the test's memory."""
        self.detector_tag = '[%s]' % detector_name
        self.keep_obstacles_every = keep_obstacles_every
        self.obstacles = {}
        self.odometry = {}
        self.arrival = {}
        self.obstacle_order = []
        self.log = []
        self.logged_errors = []   # (node, message) of every ERROR and FATAL on /rosout
        prefix = namespace.rstrip('/') + '/' if namespace else ''
        rospy.Subscriber(prefix + 'moving_obstacles', MovingObstacleArray, self.on_obstacles, queue_size=500)
        rospy.Subscriber(prefix + 'laser_odom', Odometry, self.on_odometry, queue_size=500)
        rospy.Subscriber('/rosout', Log, self.on_log, queue_size=500)

    def on_obstacles(self, message):
        self.obstacle_order.append(message.header.stamp)
        if len(self.obstacle_order) % self.keep_obstacles_every == 0:
            self.obstacles[message.header.stamp] = message

    def on_odometry(self, message):
        self.arrival[message.header.stamp] = time.monotonic()
        self.odometry[message.header.stamp] = message

    def on_log(self, message):
        if self.detector_tag in message.msg:
            self.log.append(message)
        if message.level >= Log.ERROR:
            self.logged_errors.append((message.name, message.msg))

    def forget(self, stamp):
        self.obstacles.pop(stamp, None)
        self.odometry.pop(stamp, None)

    def log_count(self, level, text):
        return sum(1 for entry in self.log if entry.level == level and text in entry.msg)

    def errors(self):
        """What the detector logged at ERROR or worse (an exception in a callback)."""
        return [entry.msg for entry in list(self.log) if entry.level >= Log.ERROR]

    def errors_of_node(self, node):
        """What `node` (a nodelet manager, say) logged at ERROR or worse."""
        return [text for name, text in list(self.logged_errors) if name == node]

    def odometry_by_stamp(self):
        """laser_odom in stamp order."""
        return [self.odometry[stamp] for stamp in sorted(list(self.odometry))]


class ScanStream(object):
    """Publishes scans on `topic` in a thread, each stamped with the time it is published, as a
    driver does. `scan_at(stamp, index)` builds each scan; `before_scan` are called with the stamp
    first (a wheel-odometry TF of that stamp), `after_scan` once it is published (a late one). `published` holds (stamp, monotonic time) of each.
    Scans late by a thread switch are made up for by publishing the next ones at once while the
    stream is less than MAX_CATCH_UP behind; beyond, it gives up the lost time rather than burst."""

    MAX_CATCH_UP = 0.02  # s: 8 scans at 400 Hz, less than one at 40 Hz

    def __init__(self, scan_at, topic='scan', before_scan=(), after_scan=()):
        self.scan_at = scan_at
        self.before_scan = list(before_scan)
        self.after_scan = list(after_scan)
        self.publisher = rospy.Publisher(topic, LaserScan, queue_size=50)
        self.published = []
        self.period = SCAN_PERIOD
        self.stopping = threading.Event()
        self.thread = None

    def wait_for_subscriber(self, timeout=20.0):
        return wait_for(lambda: self.publisher.get_num_connections() > 0, timeout)

    def start(self, rate=1.0 / SCAN_PERIOD):
        """Publishes at `rate` Hz until stop()."""
        self.period = 1.0 / rate
        self.stopping.clear()
        self.thread = threading.Thread(target=self.run, name='scan stream', daemon=True)
        self.thread.start()

    def stop(self):
        self.stopping.set()
        self.thread.join()

    def run(self):
        next_time = time.monotonic()
        while not self.stopping.is_set() and not rospy.is_shutdown():
            stamp = rospy.Time.now()
            for callback in self.before_scan:
                callback(stamp)
            self.publisher.publish(self.scan_at(stamp, len(self.published)))
            self.published.append((stamp, time.monotonic()))
            for callback in self.after_scan:
                callback(stamp)
            next_time += self.period
            delay = next_time - time.monotonic()
            if delay > 0.0:
                time.sleep(delay)
            elif delay < -self.MAX_CATCH_UP:
                next_time = time.monotonic()

    def stamps(self):
        return [stamp for stamp, _ in self.published]


class TransformPublisher(object):
    """Publishes one transform on /tf, as a wheel-odometry node publishes odom -> base_link, and can
    leave the graph (its publisher unregistered: the detector's connection to it closes) and come
    back (a new publisher the detector must connect to again)."""

    def __init__(self, parent_frame, child_frame):
        self.parent_frame = parent_frame
        self.child_frame = child_frame
        self.lock = threading.Lock()
        self.publisher = None
        self.come_back()

    def leave(self):
        with self.lock:
            self.publisher.unregister()
            self.publisher = None

    def come_back(self):
        with self.lock:
            self.publisher = rospy.Publisher('/tf', TFMessage, queue_size=100)

    def publish(self, stamp, x, y=0.0, yaw=0.0):
        """Publishes child_frame at (x, y, yaw) in parent_frame at `stamp`; nothing while it is away."""
        transform = planar_transform(stamp, self.parent_frame, self.child_frame, x, y, yaw)
        with self.lock:
            if self.publisher is not None:
                self.publisher.publish(TFMessage([transform]))


class TransformRecorder(object):
    """(publisher, stamp) of every parent_frame -> child_frame transform that comes on /tf."""

    def __init__(self, parent_frame='odom', child_frame='base_link'):
        self.frames = (parent_frame, child_frame)
        self.sent = []
        rospy.Subscriber('/tf', TFMessage, self.on_tf, queue_size=500)

    def on_tf(self, message):
        publisher = message._connection_header.get('callerid', '')
        for transform in message.transforms:
            if (transform.header.frame_id.lstrip('/'), transform.child_frame_id.lstrip('/')) == self.frames:
                self.sent.append((publisher, transform.header.stamp))

    def stamps(self):
        return [stamp for _, stamp in list(self.sent)]

    def stamps_from_others_than(self, node):
        return [stamp for publisher, stamp in list(self.sent) if publisher != node]


def node_pid(node_name):
    """The process id of a ROS node (a nodelet manager, a node), asked of the node itself."""
    caller = rospy.get_name()
    uri = rosgraph.Master(caller).lookupNode(node_name)
    _, _, pid = xmlrpc.client.ServerProxy(uri).getPid(caller)
    return pid


def resident_kb(pid):
    """Resident set size of a process in kB, from /proc/PID/status."""
    with open('/proc/%d/status' % pid) as status:
        for line in status:
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    raise RuntimeError('no VmRSS in /proc/%d/status' % pid)


class DetectorDiagnostics(object):
    """The newest values of a detector's diagnostic status on /diagnostics, by key, how many updates
    came, and (monotonic time, level, message) of each."""

    def __init__(self, detector_name):
        self.detector_name = detector_name
        self.values = {}
        self.updates = 0
        self.statuses = []
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.on_diagnostics, queue_size=20)

    def on_diagnostics(self, message):
        for status in message.status:
            if status.hardware_id == self.detector_name:
                self.values = {entry.key: entry.value for entry in status.values}
                self.updates += 1
                self.statuses.append((time.monotonic(), status.level, status.message))

    def count(self, key):
        return int(self.values[key])


class LiveOutputChecks(object):
    """Assertions on what a detector published over a live stream (a unittest.TestCase mixin)."""

    # At 40 Hz: 20 scans in a row unanswered is an interruption, not a scan dropped on a busy machine.
    MAX_ANSWER_GAP = 0.5  # s
    MIN_ANSWERED = 0.9    # share of the scans answered on both outputs

    def assert_answered(self, outputs, stamps, what):
        """The detector answered nearly every scan of `stamps` on both outputs, without an interruption."""
        self.assertGreater(len(stamps), 0, 'no scans published %s' % what)
        answered = [stamp for stamp in stamps if stamp in outputs.odometry and stamp in outputs.obstacles]
        self.assertGreaterEqual(len(answered), self.MIN_ANSWERED * len(stamps),
                                '%s: %d of %d scans answered' % (what, len(answered), len(stamps)))
        edges = [stamps[0]] + answered + [stamps[-1]]
        gap, after = max(((later - earlier).to_sec(), earlier) for earlier, later in zip(edges, edges[1:]))
        self.assertLessEqual(gap, self.MAX_ANSWER_GAP,
                             '%s: no answer for %.2f s after the scan at %.3f' % (what, gap, after.to_sec()))

    def assert_outputs_finite(self, outputs):
        """No field of any laser_odom or moving_obstacles message is NaN or infinite."""
        for name, messages in (('laser_odom', outputs.odometry), ('moving_obstacles', outputs.obstacles)):
            for stamp, message in list(messages.items()):
                self.assertEqual(non_finite_fields(message), [], '%s at %.3f' % (name, stamp.to_sec()))

    def assert_odometry_continuous(self, odometry, max_speed, tolerance=0.03):
        """Between consecutive laser_odom messages base_link moves no farther than `max_speed` (m/s) takes
        it, plus `tolerance` (m): no jump. Prints the largest step beyond the motion."""
        self.assertGreater(len(odometry), 1, 'no laser_odom')
        steps = []  # (beyond the motion, step, interval, stamp after it)
        for before, after in zip(odometry, odometry[1:]):
            interval = (after.header.stamp - before.header.stamp).to_sec()
            step = planar_distance(before.pose.pose.position, after.pose.pose.position)
            steps.append((step - max_speed * interval, step, interval, after.header.stamp))
        excess, step, interval, stamp = max(steps)
        print('largest laser_odom step beyond the motion: %.4f m (allowed %.3f m)' % (excess, tolerance))
        self.assertLessEqual(excess, tolerance, 'laser_odom jumped %.3f m in %.3f s at %.3f'
                             % (step, interval, stamp.to_sec()))

    def assert_odometry_follows(self, odometry, true_x, tolerance=0.1):
        """laser_odom puts base_link within `tolerance` (m) of where it is, (true_x(stamp), 0). Prints
        the largest error."""
        self.assertGreater(len(odometry), 0, 'no laser_odom')
        error, stamp = max((math.hypot(message.pose.pose.position.x - true_x(message.header.stamp),
                                       message.pose.pose.position.y), message.header.stamp)
                           for message in odometry)
        print('largest laser_odom error: %.4f m (allowed %.3f m)' % (error, tolerance))
        self.assertLessEqual(error, tolerance,
                             'laser_odom at %.3f is %.3f m from the robot' % (stamp.to_sec(), error))

    def assert_sensor_mounted(self, outputs, stamps, mounting_at):
        """The sensor_pose of each answer is the scan's mounting, `mounting_at(stamp)`, on laser_odom's
        base_link (a robot heading along +x)."""
        for stamp in stamps:
            if stamp not in outputs.obstacles or stamp not in outputs.odometry:
                continue
            mounting = mounting_at(stamp)
            sensor = outputs.obstacles[stamp].sensor_pose
            base = outputs.odometry[stamp].pose.pose.position
            what = 'the scanner at %.3f' % stamp.to_sec()
            self.assertAlmostEqual(sensor.position.x - base.x, mounting.x, delta=0.01, msg=what)
            self.assertAlmostEqual(sensor.position.y - base.y, 0.0, delta=0.01, msg=what)
            heading_error = yaw_of(sensor.orientation) - mounting.yaw
            self.assertAlmostEqual(math.remainder(heading_error, 2.0 * math.pi), 0.0, delta=0.02, msg=what)


class LiveDrive(LiveOutputChecks):
    """A unittest.TestCase mixin for a test node whose robot drives along x at ROBOT_SPEED (m/s) from
    ROBOT_START_X (m), both set by the test, while `stream` (a ScanStream) publishes its scans live:
    `outputs` (and `diagnostics`) of the detector named by ~detector_name, `wheels` its wheel odometry
    (odom -> base_link), `start` when the robot set off and `phase_starts` when each phase began."""

    @classmethod
    def watch_detector(cls, diagnostics=False):
        """Subscribes to the detector's outputs (and, given `diagnostics`, its diagnostics) and makes
        `wheels`, the wheel odometry's TF publisher."""
        detector_name = rospy.get_param('~detector_name', '/moving_obstacle_detector')
        cls.outputs = DetectorOutputs(detector_name)
        if diagnostics:
            cls.diagnostics = DetectorDiagnostics(detector_name)
        cls.wheels = TransformPublisher('odom', 'base_link')

    @classmethod
    def true_x(cls, stamp):
        """m, where the robot is along x at `stamp`."""
        return cls.ROBOT_START_X + cls.ROBOT_SPEED * (stamp - cls.start).to_sec()

    @classmethod
    def drive_through(cls, phases):
        """Sets off and streams the scans through `phases` ((phase, seconds), ...), calling
        begin_phase(phase) as each begins; stops the stream when the last is over."""
        cls.start = rospy.Time.now()
        cls.phase_starts = []
        cls.stream.start()
        for phase, seconds in phases:
            cls.phase_starts.append(rospy.Time.now())
            cls.begin_phase(phase)
            time.sleep(seconds)
        cls.stream.stop()

    @classmethod
    def begin_phase(cls, phase):
        """What the test changes as `phase` begins: here nothing."""

    def stamps_of(self, phase_index):
        """The stamps of the scans published during a phase."""
        return stamps_in_phase(self.stream.stamps(), self.phase_starts, phase_index)

    def assert_odometry_on_the_robot(self, odometry, tolerance=0.1):
        """assert_odometry_continuous at ROBOT_SPEED and assert_odometry_follows the robot within
        `tolerance` (m), for `odometry` (laser_odom in stamp order)."""
        self.assert_odometry_continuous(odometry, self.ROBOT_SPEED)
        self.assert_odometry_follows(odometry, self.true_x, tolerance=tolerance)


def yaw_of(quaternion):
    """The heading of a geometry_msgs Quaternion of a rotation about z."""
    return 2.0 * math.atan2(quaternion.z, quaternion.w)
