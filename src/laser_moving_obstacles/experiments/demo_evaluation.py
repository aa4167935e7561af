"""The evaluation the demo ends with: one simulated run (moving robot, one walking person, 20 s)
through process_bag, evaluated against its ground truth; a short table and the report's path."""
import os
import sys

from laser_moving_obstacles.evaluation.report import number
from laser_moving_obstacles.tool_errors import ArgumentParser

from .detection_summary import detection_summary
from .odometry_comparison import WHEEL_ODOMETRY_LABEL, read_truth_and_wheel_odometry, trajectory_errors
from .pipeline_runs import evaluate_run, process, simulate
from laser_moving_obstacles.package_files import default_params_file
from .scenarios import DEMO_SCENE, WHEEL_PRIOR


def demo_evaluation(out_dir, params=None, duration=DEMO_SCENE.duration, seed=DEMO_SCENE.seed):
    """Simulates, processes and evaluates the demo scene into out_dir; returns the figures of the
    table: detection summary, ATE of the laser and the wheel odometry, process_bag speed, report path."""
    os.makedirs(out_dir, exist_ok=True)
    simulation_bag, run_bag = os.path.join(out_dir, 'simulation.bag'), os.path.join(out_dir, 'run.bag')
    simulation, _ = simulate(DEMO_SCENE.world, simulation_bag, duration, seed)
    speed = process(simulation_bag, run_bag, WHEEL_PRIOR.process_bag_flags, params)
    metrics = evaluate_run(run_bag, simulation_bag, out_dir, odometry_topics=('/laser_odom', ), plots=True)
    truth, wheel = read_truth_and_wheel_odometry(simulation_bag)
    wheel_error = trajectory_errors(truth, {WHEEL_ODOMETRY_LABEL: wheel})[WHEEL_ODOMETRY_LABEL]
    return {'world': DEMO_SCENE.world, 'duration_s': duration, 'seed': seed, 'scans': simulation['scans'],
            'detection': detection_summary(metrics),
            'laser_odometry_ate_m': metrics['odometry']['laser_odom']['absolute']['rmse_m'],
            'wheel_odometry_ate_m': wheel_error['ate_m'], 'speed': speed,
            'report': os.path.join(out_dir, 'report.md')}


def format_table(figures):
    """The demo's closing table, one figure a line."""
    detection = figures['detection'] or {}
    rows = [
        ('scenario', '%s, %.0f s, seed %d, %d scans' % (figures['world'], figures['duration_s'], figures['seed'],
                                                         figures['scans'])),
        ('moving person: precision / recall / F1 (gate %s m)' % number(detection.get('gate_m'), 2),
         '%s / %s / %s' % (number(detection.get('precision')), number(detection.get('recall')),
                           number(detection.get('f1')))),
        ('MOVING reports on the moving person (several may count)', number(detection.get('report_precision'))),
        ('latency from motion onset to MOVING', '%s s (%s of %s onsets detected)' % (
            number(detection.get('latency_mean_s'), 2), number(detection.get('onsets_detected')),
            number(detection.get('onsets')))),
        ('scans with the person MOVING, from 0.5 s after onset', number(detection.get('coverage'), 2)),
        ('false MOVING per 1000 scans without motion, from 0.5 s after any', '%s (%s such scans)' % (
            number(detection.get('false_moving_per_1000_static_scans'), 0), number(detection.get('static_scans')))),
        ('ATE laser odometry / wheel odometry', '%s m / %s m' % (number(figures['laser_odometry_ate_m']),
                                                                number(figures['wheel_odometry_ate_m']))),
        ('detector time per scan (median)', '%s ms' % number(figures['speed'].get('us_per_scan_median', 0.0) / 1000.0, 2)),
    ]
    width = max(len(name) for name, _ in rows)
    return '\n'.join('%-*s  %s' % (width, name, value) for name, value in rows)


def build_parser():
    parser = ArgumentParser(
        prog='demo_evaluation',
        description='Simulates %s (moving robot, one walking person), runs process_bag over it, evaluates the '
                    'output and prints a short table and the path of the report.' % DEMO_SCENE.world)
    parser.add_argument('--out', required=True, help='folder for the bags, metrics.json, report.md and plots')
    parser.add_argument('--params', help="detector parameter file (default: the package's config/default.yaml)")
    parser.add_argument('--duration', type=float, default=DEMO_SCENE.duration, help='s simulated (default %(default)s)')
    parser.add_argument('--seed', type=int, default=DEMO_SCENE.seed)
    return parser


def main(argv=None):
    arguments = build_parser().parse_args(sys.argv[1:] if argv is None else argv[1:])
    try:
        figures = demo_evaluation(arguments.out, arguments.params or default_params_file(),
                                  arguments.duration, arguments.seed)
    except (OSError, RuntimeError, ValueError) as error:
        sys.stderr.write('demo_evaluation: error: %s\n' % error)
        return 2
    print(format_table(figures))
    print('report: %s' % figures['report'])
    return 0
