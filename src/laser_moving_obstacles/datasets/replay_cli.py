"""Command line of ``replay_dataset``: play a dataset with /clock, or convert it to a bag."""
import sys

from laser_moving_obstacles.progress import Progress
from laser_moving_obstacles.tool_errors import ArgumentParser, report_failure

from .bag_output import write_bag
from .bag_source import parse_remappings
from .errors import DatasetError, summarize_skipped
from .source import open_dataset


def build_parser():
    parser = ArgumentParser(
        prog='replay_dataset',
        description='Plays a ROS bag, CARMEN log (.clf/.log) or MRPT rawlog (.rawlog) as ROS topics '
                    'with /clock (scan, odom, /tf, /tf_static, reference_pose), or converts it '
                    'to a bag with --output.')
    parser.add_argument('input', help='dataset file')
    parser.add_argument('--output', help='write a bag instead of playing')
    parser.add_argument('--rate', type=float, default=1.0, help='playing speed factor (default 1)')
    parser.add_argument('--start', type=float, default=0.0,
                        help='s, offset from the first message (default 0)')
    parser.add_argument('--duration', type=float, default=None,
                        help='s, length of the played window (default: to the end)')
    parser.add_argument('--loop', action='store_true',
                        help='play again from the start, /clock jumping back (time reset)')
    parser.add_argument('--topics', nargs='+', default=None,
                        help='bags only: topics to play (default: all)')
    parser.add_argument('--remap', nargs='+', default=[], metavar='FROM:=TO',
                        help='rename topics, e.g. /front_scan:=scan (also when writing a bag); a '
                        'FROM:=TO outside --remap is a ROS remapping of the played topics')
    parser.add_argument('--quiet', action='store_true', help='no progress lines while playing')
    parser.add_argument('--clock-frequency', type=float, default=100.0,
                        help='Hz, /clock rate between messages (default 100)')
    return parser


def run(arguments, stdout=sys.stdout, stderr=sys.stderr):
    """Runs the tool; returns the exit status."""
    try:
        source = open_dataset(arguments.input, arguments.topics, parse_remappings(arguments.remap))
        if source.skipped:
            stderr.write('replay_dataset: %s: %s\n' % (arguments.input, summarize_skipped(source.skipped)))
        if arguments.output:
            counts = write_bag(source, arguments.output, arguments.start, arguments.duration)
            stdout.write('wrote %s: %s\n' % (arguments.output, ', '.join(
                '%s %d' % (topic, count) for topic, count in sorted(counts.items()))))
            return 0
        import rospy
        from .player import DatasetPlayer
        rospy.init_node('replay_dataset', disable_signals=False)
        player = DatasetPlayer(source, rate=arguments.rate, start=arguments.start,
                               duration=arguments.duration, loop=arguments.loop,
                               clock_frequency=arguments.clock_frequency,
                               progress=Progress('replay_dataset', quiet=arguments.quiet, every=10.0))
        player.play()
        rospy.loginfo('replay_dataset: %d messages in %d pass(es)', player.published, player.passes)
        return 0
    except (DatasetError, ValueError, OSError) as error:
        return report_failure('replay_dataset', error, stderr)


def split_own_remappings(argv):
    """(argv without the values of --remap, those values): rospy.myargv() drops every FROM:=TO
    argument as a ROS remapping, those given to --remap included."""
    rest, remappings, in_remap = [], [], False
    for argument in argv:
        if in_remap and ':=' in argument and not argument.startswith('-'):
            remappings.append(argument)
            continue
        in_remap = argument == '--remap'
        if not in_remap:
            rest.append(argument)
    return rest, remappings


def main(argv=None):
    import rospy
    rest, remappings = split_own_remappings(sys.argv if argv is None else argv)
    # A FROM:=TO outside --remap is ROS's: rospy applies it to the published topics.
    arguments = build_parser().parse_args(rospy.myargv(rest)[1:])
    arguments.remap = remappings
    return run(arguments)
