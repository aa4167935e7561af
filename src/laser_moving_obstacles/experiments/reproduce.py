"""The whole reproduction: Table 2 on its scene, the four experiments with each localisation mode,
the real figure-eight recording; writes docs/results.md and its figures in docs/results/."""
import os
import shutil
import sys
import tempfile
import time

from laser_moving_obstacles.package_files import default_params_file, package_share_dir
from laser_moving_obstacles.tool_errors import ArgumentParser

from laser_moving_obstacles.evaluation.report import write_json

from . import figures
from .detection_summary import detection_summary
from .odometry_comparison import WHEEL_ODOMETRY_LABEL, read_truth_and_wheel_odometry, trajectory_errors
from .pipeline_runs import evaluate_run, process, simulate
from .real_recordings import figure8_odometry
from .results_page import write_results_page
from .run_series import read_run_series, summary_statistics
from .scenarios import LOCALISATION_MODES, PAPER_EXPERIMENTS, TABLE2_SCENE, WHEEL_PRIOR
from .table2 import compare_with_paper, measure_table2

REGENERATE_COMMAND = 'rosrun laser_moving_obstacles reproduce_paper --docs docs'


def package_root():
    return package_share_dir()


def shown_path(path):
    """A path relative to the package when inside it, for the page."""
    if not path:
        return None
    relative = os.path.relpath(os.path.abspath(path), package_root())
    return path if relative.startswith('..') else relative


def run_table2(work_dir, params=None):
    """Table 2 rows, their comparison with the paper and the world (for the explanations)."""
    scene = TABLE2_SCENE
    simulation_bag, run_bag = os.path.join(work_dir, 'table2_simulation.bag'), os.path.join(work_dir, 'table2_run.bag')
    _, world = simulate(scene.world, simulation_bag, scene.duration, scene.seed)
    speed = process(simulation_bag, run_bag, WHEEL_PRIOR.process_bag_flags, params)
    summary = measure_table2(run_bag, simulation_bag, world)
    return {'scene': scene, 'world': world, 'summary': summary, 'comparison': compare_with_paper(summary['objects']),
            'speed': speed}


def run_experiment(experiment, work_dir, params=None):
    """Both localisation modes on one simulated experiment: detection, counts, odometry errors."""
    folder = os.path.join(work_dir, experiment.key)
    os.makedirs(folder, exist_ok=True)
    simulation_bag = os.path.join(folder, 'simulation.bag')
    simulation, _ = simulate(experiment.world, simulation_bag, experiment.duration, experiment.seed)
    runs, series, estimates = {}, {}, {}
    for mode in LOCALISATION_MODES:
        run_bag = os.path.join(folder, mode.key + '.bag')
        speed = process(simulation_bag, run_bag, mode.process_bag_flags, params)
        metrics = evaluate_run(run_bag, simulation_bag, os.path.join(folder, mode.key))
        series[mode.key] = read_run_series(run_bag)
        estimates[mode.label] = series[mode.key].laser_odometry
        runs[mode.key] = {'label': mode.label, 'speed': speed, 'detection': detection_summary(metrics),
                          'counts': summary_statistics(series[mode.key])}
    truth, wheel = read_truth_and_wheel_odometry(simulation_bag)
    odometry = trajectory_errors(truth, dict([(WHEEL_ODOMETRY_LABEL, wheel)] + list(estimates.items())))
    return {'experiment': experiment, 'simulation': simulation, 'runs': runs, 'series': series,
            'odometry': odometry}


def make_figures(results, figure_dir):
    """The PNGs of the page; returns {name: file name}."""
    os.makedirs(figure_dir, exist_ok=True)
    files = {}
    experiments = [r['experiment'] for r in results['experiments']]
    series = {(r['experiment'].key, mode): run for r in results['experiments'] for mode, run in r['series'].items()}

    def path(name):
        files[name] = name + '.png'
        return os.path.join(figure_dir, files[name])

    figures.plot_counts_per_experiment(path('objects_over_time'), experiments, series, 'object_counts', 'objects')
    figures.plot_counts_per_experiment(path('moving_objects_over_time'), experiments, series, 'moving_counts',
                                       'MOVING objects')
    moving_obstacle = next(r for r in results['experiments'] if r['experiment'].key == 'static_robot_moving_obstacle')
    tracks = moving_obstacle['series'][WHEEL_PRIOR.key].tracks
    figures.plot_step_displacements(path('step_displacements'), tracks,
                                    'Displacement between consecutive scans, %s' % moving_obstacle['experiment'].title)
    from laser_moving_obstacles.evaluation.plots import plot_displacements
    plot_displacements(path('overall_displacements'), tracks)
    figures.plot_table2(path('table2'), results['table2']['comparison'])
    for result in results['experiments']:
        if result['experiment'].robot_moves:
            odometry = result['odometry']
            reference = next(iter(odometry.values()))['reference']
            figures.plot_trajectories(path('trajectories_' + result['experiment'].key), reference,
                                      {label: o['aligned'] for label, o in odometry.items()},
                                      result['experiment'].title)
    return files


def plain_results(results):
    """The JSON-ready figures of the page (no trajectories, no series)."""
    table2 = results['table2']
    plain = {'table2': {'objects': table2['summary']['objects'], 'compression': table2['summary']['compression'],
                        'comparison': table2['comparison']},
             'experiments': {}, 'figure8': None, 'seconds': results['seconds']}
    for result in results['experiments']:
        plain['experiments'][result['experiment'].key] = {
            'world': result['experiment'].world, 'duration_s': result['experiment'].duration,
            'seed': result['experiment'].seed, 'runs': result['runs'],
            'odometry': {label: {k: v for k, v in o.items() if k not in ('aligned', 'reference')}
                         for label, o in result['odometry'].items()}}
    if results['figure8']:
        plain['figure8'] = {'trajectories': {label: t['absolute'] for label, t in results['figure8']['trajectories'].items()},
                            'speed': results['figure8']['speed']}
    return plain


def reproduce(docs_dir, work_dir, params=None, data_dir=None, log=print):
    """Runs everything and writes docs_dir/results.md, docs_dir/results/*.png and
    docs_dir/results/results.json. Returns the results dict."""
    begin = time.perf_counter()
    log('Table 2 scene ...')
    results = {'table2': run_table2(work_dir, params), 'experiments': []}
    for experiment in PAPER_EXPERIMENTS:
        log('experiment: %s ...' % experiment.title)
        results['experiments'].append(run_experiment(experiment, work_dir, params))
    log('real figure-eight recording ...')
    results['figure8'] = figure8_odometry(os.path.join(work_dir, 'figure8'), data_dir, params)
    results['seconds'] = time.perf_counter() - begin
    figure_dir = os.path.join(docs_dir, 'results')
    files = make_figures(results, figure_dir)
    write_json(os.path.join(figure_dir, 'results.json'), plain_results(results))
    page = os.path.join(docs_dir, 'results.md')
    write_results_page(page, results, files, REGENERATE_COMMAND, shown_path(params))
    log('%s written in %.0f s' % (page, time.perf_counter() - begin))
    return results


def build_parser():
    parser = ArgumentParser(
        prog='reproduce_paper',
        description='Reproduces Dekan et al. (2018): Table 2 and the four experiments of "Verification and '
                    'experiments" on simulated runs, and the laser odometry on the real figure-eight recording. '
                    'Writes DOCS/results.md and DOCS/results/*.png.')
    parser.add_argument('--docs', default='paper_results',
                        help='folder of results.md and its figures (default: paper_results/ in the '
                        'current folder; the checkout\'s own page is made with --docs docs)')
    parser.add_argument('--work', help='folder for the bags (default: a temporary folder, removed at the end)')
    parser.add_argument('--params', help="detector parameter file (default: the package's config/default.yaml)")
    parser.add_argument('--data', help='folder of the real recordings (default: ../shared/data/real)')
    return parser


def main(argv=None):
    arguments = build_parser().parse_args(sys.argv[1:] if argv is None else argv[1:])
    params = arguments.params or default_params_file()
    work = arguments.work or tempfile.mkdtemp(prefix='reproduce_paper_')
    os.makedirs(work, exist_ok=True)
    try:
        reproduce(arguments.docs, work, params, arguments.data)
    except (OSError, RuntimeError, ValueError) as error:
        sys.stderr.write('reproduce_paper: error: %s\n' % error)
        return 2
    finally:
        if not arguments.work:
            shutil.rmtree(work, ignore_errors=True)
    return 0
