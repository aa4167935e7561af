"""Command line of ``evaluate``."""
import os
import sys

from laser_moving_obstacles.tool_errors import ArgumentParser, report_failure

from laser_moving_obstacles.datasets.errors import DatasetError
from laser_moving_obstacles.progress import Progress

from .evaluate_run import EvaluationOptions, evaluate


def build_parser():
    parser = ArgumentParser(
        prog='evaluate',
        description='Evaluates a run (bag with moving_obstacles and laser_odom) against ground truth '
                    '(simulator bag, TUM trajectory or CSV stamp,id,x,y[,moving,beams]). Writes '
                    'DIR/metrics.json, DIR/report.md and PNG plots.')
    parser.add_argument('--run', required=True, help='bag of the run')
    parser.add_argument('--ground-truth', required=True, help='bag, TUM file (.txt/.tum) or CSV')
    parser.add_argument('--out', required=True, help='output folder')
    parser.add_argument('--obstacles-topic', default='/moving_obstacles')
    parser.add_argument('--odometry-topics', nargs='+', default=['/laser_odom', '/odom'],
                        help='nav_msgs/Odometry topics of the run to evaluate (those present)')
    parser.add_argument('--gates', nargs='+', type=float, default=[0.5, 0.3],
                        help='m, detection matching gates (the first one also for latency and velocity)')
    parser.add_argument('--mot-gate', type=float, default=0.75, help='m, CLEAR-MOT gate')
    parser.add_argument('--max-time-difference', type=float, default=0.02,
                        help='s, stamps closer than this are the same scan')
    parser.add_argument('--segment-length', type=float, default=1.0,
                        help='m travelled per relative-error segment')
    parser.add_argument('--median-window', type=int, default=3, help='beams, "filtered" column')
    parser.add_argument('--no-plots', action='store_true')
    parser.add_argument('--quiet', action='store_true', help='no progress lines on stderr')
    return parser


def _three_decimals(value):
    return 'n/a' if value is None else '%.3f' % value


def summary_lines(metrics):
    """A few lines for the terminal, rounded to what they mean."""
    lines = []
    for label, result in (metrics.get('odometry') or {}).items():
        relative = result['relative'] or {}
        lines.append('%s: ATE %.3f m over %d poses, drift %s %% / %s deg/m' % (
            label, result['absolute']['rmse_m'], result['absolute']['poses'],
            '%.2f' % relative['translation_percent'] if relative else 'n/a',
            '%.2f' % relative['rotation_deg_per_m'] if relative else 'n/a'))
    detection = metrics.get('detection')
    if detection:
        first = detection['precision_recall'][0]
        lines.append('moving objects (gate %.2f m): precision %s, recall %s, F1 %s; MOTA %s; MOVING reports on a '
                     'moving object %s' % (first['gate_m'], *(_three_decimals(value) for value in (
                         first['precision'], first['recall'], first['f1'], detection['clear_mot']['mota'],
                         first['report_precision']))))
        static = detection['static_scenes']
        lines.append('false MOVING per 1000 scans without motion: %s (%d MOVING reports in %d scans)' % (
            '%.1f' % static['per_1000_scans'] if static['per_1000_scans'] is not None else 'n/a',
            static['false_moving'], static['static_scans']))
        stops = detection.get('stop_latency')
        if stops and stops['stops']:
            lines.append('MOVING after a stop: median %.3f s, at most %.3f s (%d stops, %d still MOVING %.1f s '
                         'after)' % (stops['median_s'], stops['max_s'], stops['stops'], stops['after_limit'],
                                     stops['limit_s']))
        errors = detection.get('errors')
        if errors and errors['missed']:
            lines.append('missed, nearest report: %s' % _most_frequent(errors['missed'], 'what'))
        if errors and errors['false_moving']:
            lines.append('false MOVING, by reason: %s' % _most_frequent(errors['false_moving'], 'reason'))
    return lines


def _most_frequent(rows, name, shown=3):
    """'283 STATIC displacement, 160 UNKNOWN too young, ...': the first `shown` rows of a count table."""
    text = ', '.join('%d %s' % (row['count'], row[name]) for row in rows[:shown])
    return text + (', ...' if len(rows) > shown else '')


def main(argv=None):
    arguments = build_parser().parse_args(sys.argv[1:] if argv is None else argv[1:])
    options = EvaluationOptions(
        obstacles_topic=arguments.obstacles_topic, odometry_topics=tuple(arguments.odometry_topics),
        gates=tuple(arguments.gates), mot_gate=arguments.mot_gate,
        max_time_difference=arguments.max_time_difference, segment_length=arguments.segment_length,
        median_window=arguments.median_window, plots=not arguments.no_plots)
    command = 'evaluate ' + ' '.join((sys.argv if argv is None else argv)[1:])
    try:
        progress = Progress('evaluate', quiet=arguments.quiet, delay_first=True)
        metrics = evaluate(arguments.run, arguments.ground_truth, arguments.out, options, command, progress)
    except (OSError, ValueError, DatasetError) as error:
        return report_failure('evaluate', error, sys.stderr)
    for line in summary_lines(metrics):
        print(line)
    print('report: %s' % os.path.join(arguments.out, 'report.md'))
    return 0
