"""detector_rviz: RViz with the detector's display configuration, its fixed frame chosen from the
graph when not given.

The fixed frame is `odom_frame` when TF connects it to the scan's frame (a robot with its
mounting TF, a bag with it), else the scan's own frame (a recording with no TF at all), so that
the scan, its markers and the obstacles show on the first run either way."""
import os

from laser_moving_obstacles.tool_errors import ArgumentParser, report_failure

TOOL = 'detector_rviz'


def choose_fixed_frame(scan_frame, odom_frame, connected):
    """(frame, why): `odom_frame` when `connected(odom_frame, scan_frame)`, else `scan_frame`."""
    if connected(odom_frame, scan_frame):
        return odom_frame, 'TF connects %s to the scan frame %s' % (odom_frame, scan_frame)
    return scan_frame, 'no TF from %s to the scan frame %s' % (odom_frame, scan_frame)


def parse_arguments(argv):
    parser = ArgumentParser(prog=TOOL, description=__doc__.split('\n\n')[0])
    parser.add_argument('--fixed-frame', default='', help='RViz fixed frame (empty: chosen from the graph)')
    parser.add_argument('--scan', default='scan', help='LaserScan topic whose frame is looked at (default: scan)')
    parser.add_argument('--odom-frame', default='odom', help='the detector\'s odom_frame (default: odom)')
    parser.add_argument('--wait', type=float, default=10.0, help='s to wait for a scan and its TF (default: 10)')
    parser.add_argument('--config', default='', help='RViz configuration (default: the package\'s rviz/detector.rviz)')
    return parser.parse_known_args(argv)


def graph_fixed_frame(options):
    """The fixed frame from the first scan on options.scan and TF; raises RuntimeError without a scan."""
    import rospy
    import tf2_ros
    from sensor_msgs.msg import LaserScan

    # Its own name, whatever roslaunch passes for RViz; it leaves the graph before RViz starts.
    rospy.init_node('detector_rviz_frame', anonymous=True, disable_signals=True, argv=[])
    buffer = tf2_ros.Buffer()
    listener = tf2_ros.TransformListener(buffer)  # noqa: F841 (kept for the lookups below)
    try:
        scan = rospy.wait_for_message(options.scan, LaserScan, timeout=options.wait)
    except rospy.ROSException:
        raise RuntimeError('no scan on %s within %.0f s: pass --fixed-frame' % (rospy.resolve_name(options.scan),
                                                                             options.wait))
    scan_frame = scan.header.frame_id.lstrip('/')
    timeout = rospy.Duration(min(options.wait, 3.0))
    choice = choose_fixed_frame(scan_frame, options.odom_frame,
                                lambda target, source: buffer.can_transform(target, source, rospy.Time(0), timeout))
    rospy.signal_shutdown('the fixed frame is chosen')
    return choice


def main(argv=None):
    import sys
    # What is not ours (roslaunch's __name:=, remappings) goes to RViz.
    options, for_rviz = parse_arguments(sys.argv[1:] if argv is None else argv)
    config = options.config
    if not config:
        import rospkg
        config = os.path.join(rospkg.RosPack().get_path('laser_moving_obstacles'), 'rviz', 'detector.rviz')
    frame = options.fixed_frame
    if not frame:
        try:
            frame, why = graph_fixed_frame(options)
        except RuntimeError as error:
            return report_failure(TOOL, error)
        print('%s: fixed frame %s (%s)' % (TOOL, frame, why), flush=True)
    os.execvp('rviz', ['rviz', '-d', config, '-f', frame] + for_rviz)
