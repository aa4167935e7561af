"""Command line of hokuyo_sim: live node, offline bag generator and benchmark."""
import argparse
import math
import os
import sys

from laser_moving_obstacles.tool_errors import ArgumentParser, report_failure

from .ros_messages import FrameNames
from .scanner import SCANNER_FIELDS
from .scanner_presets import PRESET_NAMES
from .world_clearance import describe_collision, moving_obstacle_collisions
from .world_file import WorldFileError, load_world, shipped_worlds


def parse_scanner_parameter(text):
    """'name=value' into (name, number)."""
    name, separator, value = text.partition('=')
    if not separator or name not in SCANNER_FIELDS or name == 'name':
        raise argparse.ArgumentTypeError('expected NAME=VALUE with NAME one of: %s'
                                         % ', '.join(f for f in SCANNER_FIELDS if f != 'name'))
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError('%s: %r is not a number' % (name, value))
    if not math.isfinite(number):
        raise argparse.ArgumentTypeError('%s: %r is not a finite number' % (name, value))
    return name, int(number) if name == 'beams' else number


def time_origin(text):
    """Seconds of the first scan's stamp: a ROS time, 0 to 2^31 s."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError('%r is not a number of seconds' % text)
    if not 0.0 <= value < 2.0 ** 31:
        raise argparse.ArgumentTypeError('%r is not a ROS time (0 to 2^31 s)' % text)
    return value


def preset_name(text):
    """A scanner preset name, or None for an empty string (launch files pass empty args)."""
    if not text:
        return None
    if text not in PRESET_NAMES:
        raise argparse.ArgumentTypeError('%r is not one of: %s' % (text, ', '.join(PRESET_NAMES)))
    return text


def optional_seconds(text):
    """A positive duration in seconds, or None for an empty string."""
    if not text:
        return None
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError('%r is not a number of seconds' % text)
    if value <= 0:
        raise argparse.ArgumentTypeError('must be positive')
    return value


def argument_parser():
    parser = ArgumentParser(
        prog='hokuyo_sim', description='Simulates a planar laser scanner (default Hokuyo UTM-30LX) in a '
        'world file, live on ROS topics with /clock, or into a bag with --output.')
    parser.add_argument('--world', help='world YAML file or the name of a shipped world')
    parser.add_argument('--preset', type=preset_name,
                        help="scanner preset, one of %s (default or empty: the world's)" % ', '.join(PRESET_NAMES))
    parser.add_argument('--seed', type=int, default=0, help='random seed (default 0)')
    parser.add_argument('--scanner-param', action='append', default=[], type=parse_scanner_parameter,
                        metavar='NAME=VALUE', help='override a scanner parameter (SI units), repeatable')
    parser.add_argument('--output', help='write a bag here instead of publishing live')
    parser.add_argument('--duration', type=optional_seconds,
                        help="seconds to simulate (offline default: the world's duration; live: forever)")
    parser.add_argument('--rate', type=float, default=1.0, help='live speed, multiple of real time (default 1)')
    parser.add_argument('--time-origin', type=time_origin, default=1.0,
                        help='ROS time (s) of the scenario start (default 1; 0 means "no time" in ROS)')
    parser.add_argument('--world-frame', default='world')
    parser.add_argument('--odom-frame', default='odom')
    parser.add_argument('--base-frame', default='base_link')
    parser.add_argument('--laser-frame', default='laser')
    parser.add_argument('--list-worlds', action='store_true', help='print the shipped worlds and exit')
    parser.add_argument('--benchmark', action='store_true',
                        help='measure offline generation speed (default world: benchmark_50_shapes)')
    parser.add_argument('--benchmark-scans', type=int, default=2000)
    return parser


def main(argv=None):
    import rospy  # only here, so argument parsing works without ROS
    argv = rospy.myargv(sys.argv if argv is None else argv)
    parser = argument_parser()
    args = parser.parse_args(argv[1:])
    if args.list_worlds:
        print('\n'.join(shipped_worlds()))
        return 0
    if args.benchmark:
        from .benchmark import BENCHMARK_WORLD, benchmark, format_benchmark
        args.world = args.world or BENCHMARK_WORLD
    if not args.world:
        parser.error('--world is required')
    if args.rate <= 0:
        parser.error('--rate must be positive')
    try:
        world = load_world(args.world, args.preset, dict(args.scanner_param))
    except WorldFileError as error:
        return report_failure('hokuyo_sim', error)
    for collision in moving_obstacle_collisions(world):
        print('hokuyo_sim: warning: %s: the scan shows them merged' % describe_collision(collision),
              file=sys.stderr)
    frames = FrameNames(args.world_frame.lstrip('/'), args.odom_frame.lstrip('/'),
                        args.base_frame.lstrip('/'), args.laser_frame.lstrip('/'))
    if args.benchmark:
        print(format_benchmark(benchmark(world, args.benchmark_scans, args.seed)))
        return 0
    if args.output and not os.path.isdir(os.path.dirname(os.path.abspath(args.output))):
        print('hokuyo_sim: %s: its folder does not exist' % args.output, file=sys.stderr)
        return 2
    if args.output:
        from .bag_output import write_bag
        duration = args.duration if args.duration is not None else world.duration
        count, seconds = write_bag(world, args.output, duration, args.seed, frames, args.time_origin)
        print('%s: %d scans (%.1f s simulated) in %.1f s, %.0f scans/s'
              % (args.output, count, duration, seconds, count / max(seconds, 1e-9)))
        return 0
    from .live_node import LiveSimulator
    rospy.init_node('hokuyo_sim')
    if not rospy.get_param('/use_sim_time', False):
        rospy.logwarn('/use_sim_time is not true: nodes started before this one use wall time; '
                      'set it in the launch file (launch/hokuyo_sim.launch does)')
        rospy.set_param('/use_sim_time', True)
    LiveSimulator(world, args.seed, args.rate, frames, args.time_origin, duration=args.duration).run()
    return 0
