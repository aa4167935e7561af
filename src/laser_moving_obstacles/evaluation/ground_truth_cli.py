"""Command line of ``make_ground_truth``: ground truth of moving objects for a real recording,
without hand annotation, as the CSV ``evaluate`` reads."""
import os
import sys

from laser_moving_obstacles.tool_errors import ArgumentParser, report_failure

from ..datasets.errors import DatasetError
from .background_truth import BackgroundParameters, static_robot_truth
from .free_space_truth import FreeSpaceParameters, moving_robot_truth
from .laser_scans import read_scans
from .object_csv import write_object_csv
from .person_clusters import ClusterParameters
from .reference_poses import scan_poses
from .truth_tracks import TrackParameters


def build_parser():
    parser = ArgumentParser(
        prog='make_ground_truth',
        description='Ground truth of moving objects of a recording (CSV stamp,id,x,y,moving,beams in the '
                    'sensor frame, for evaluate). Without --reference-topic the robot must stand still: '
                    'foreground is what lies in front of the range each beam sees most of the time. With '
                    'it, foreground is what lies in the free space of a map drawn from the reference poses.')
    parser.add_argument('--input', required=True, help='bag with the scans')
    parser.add_argument('--scan-topic', default='/scan', help='sensor_msgs/LaserScan topic (default /scan)')
    parser.add_argument('--reference-topic', default=None,
                        help='PoseStamped or Odometry topic of reference poses of the robot (moving robot)')
    parser.add_argument('--output', required=True, help='CSV to write')
    parser.add_argument('--plot', metavar='DIR', help='write PNG plots to check the truth by eye')
    parser.add_argument('--margin', type=float, default=BackgroundParameters.margin,
                        help='m, foreground lies this far in front of the background or off occupied cells '
                             '(default %(default)s)')
    parser.add_argument('--person-size', type=float, default=ClusterParameters.person_size,
                        help='m, largest distance between the leg centres of one person (default %(default)s)')
    parser.add_argument('--moving-speed', type=float, default=TrackParameters.moving_speed,
                        help='m/s, a track moves above this (default %(default)s)')
    parser.add_argument('--still-speed', type=float, default=TrackParameters.still_speed,
                        help='m/s, a moving track stops below this (default %(default)s)')
    return parser


def make_truth(arguments):
    """(GroundTruth, plot writer) for the arguments."""
    series = read_scans(arguments.input, arguments.scan_topic)
    clusters = ClusterParameters(person_size=arguments.person_size)
    tracking = TrackParameters(moving_speed=arguments.moving_speed, still_speed=arguments.still_speed)
    if arguments.reference_topic is None:
        parameters = BackgroundParameters(margin=arguments.margin)
        truth, background = static_robot_truth(series, parameters, clusters, tracking)
        return truth, lambda directory: static_plots(directory, series, background, truth)
    indices, poses, notes = scan_poses(arguments.input, series, arguments.reference_topic)
    if len(indices) == 0:
        raise ValueError('no scan of %s has a reference pose on %s' % (arguments.scan_topic, arguments.reference_topic))
    series = series.subset(indices)
    truth, grid = moving_robot_truth(series, poses, FreeSpaceParameters(margin=arguments.margin), clusters, tracking)
    truth.notes.extend(notes)
    return truth, lambda directory: moving_plots(directory, series, poses, grid, truth)


def static_plots(directory, series, background, truth):
    from . import truth_plots
    return [truth_plots.plot_background(os.path.join(directory, 'background.png'), series, background, truth),
            truth_plots.plot_foreground(os.path.join(directory, 'foreground.png'), series, truth),
            truth_plots.plot_tracks_plane(os.path.join(directory, 'tracks_plane.png'), truth),
            truth_plots.plot_tracks_time(os.path.join(directory, 'tracks_time.png'), truth)]


def moving_plots(directory, series, poses, grid, truth):
    from . import truth_plots
    return [truth_plots.plot_free_space_map(os.path.join(directory, 'map.png'), grid, series, poses, truth),
            truth_plots.plot_foreground(os.path.join(directory, 'foreground.png'), series, truth),
            truth_plots.plot_tracks_plane(os.path.join(directory, 'tracks_plane.png'), truth),
            truth_plots.plot_tracks_time(os.path.join(directory, 'tracks_time.png'), truth)]


def summary_line(path, truth):
    counts = truth.summary()
    return ('wrote %s: %d scans, %d tracks (%d moving, %d too short to tell: still), %d object-scans '
            '(%d hidden), %d moving and seen in %d scans' % (
                path, counts['scans'], counts['tracks'], counts['moving_tracks'], counts['undecided_tracks'],
                counts['object_scans'], counts['hidden_object_scans'], counts['moving_object_scans'],
                counts['scans_with_moving_object']))


def run(arguments, stdout=None, stderr=None):
    """Runs the tool; returns the exit status (2 on a bad input, with one line on stderr)."""
    stdout, stderr = stdout or sys.stdout, stderr or sys.stderr
    try:
        if not os.path.isfile(arguments.input):
            raise DatasetError(arguments.input, '', 'no such file')
        if not os.path.isdir(os.path.dirname(os.path.abspath(arguments.output))):
            raise DatasetError(arguments.output, '', 'its folder does not exist')
        truth, write_plots = make_truth(arguments)
        write_object_csv(arguments.output, truth.stamps, truth.rows)
    except DatasetError as error:
        return report_failure('make_ground_truth', error, stderr)
    except ValueError as error:
        return report_failure('make_ground_truth', ValueError('%s: %s' % (arguments.input, error)), stderr)
    except OSError as error:
        if not error.filename:
            error.filename = arguments.output
        return report_failure('make_ground_truth', error, stderr)
    for note in truth.notes:
        stdout.write('note: %s\n' % note)
    stdout.write(summary_line(arguments.output, truth) + '\n')
    if arguments.plot:
        os.makedirs(arguments.plot, exist_ok=True)
        for written in write_plots(arguments.plot):
            stdout.write('plot: %s\n' % written)
    return 0


def main(argv=None):
    argv = sys.argv if argv is None else argv
    return run(build_parser().parse_args(argv[1:]))
