"""The detector over many walks of the simulated person and over the static scenes, as the tests of
test/python/detection judge one: per seed of each moving-obstacle world, the latency of every
start of a motion, the share of scans with the person MOVING, and the scans with furniture or a
standing person MOVING; per static scene, the false MOVING reports per 1000 scans. The figures of
the README's "What it reaches" come from it."""
import argparse
import multiprocessing
import os
import sys
import tempfile

import numpy as np

from laser_moving_obstacles.evaluation.detection import (false_moving_in_static_scenes, moving_coverage,
                                                         moving_reports_on_static_things, onset_latencies)
from laser_moving_obstacles.evaluation.loaders import run_and_truth_pairs

from .pipeline_runs import process, simulate
from .reproduce import default_params_file

# As the tests judge a run (test/python/detection).
GATE = 0.5                 # m, a MOVING detection to the true person
SETTLE = 0.5               # s, allowed to see a start or a stop
STRUCTURE_CLEARANCE = 0.75  # m, a MOVING report farther than this from the person is structure
MAX_TIME_DIFFERENCE = 0.02  # s, a run's scan to its ground truth

# (label, world, duration in s): the paper's experiments 3 and 4, and 1 and 2.
MOVING_WORLDS = (('standing', 'lab_static_robot_moving_obstacle', 30.0),
                 ('driving', 'lab_moving_robot_moving_obstacle', 40.0))
STATIC_SCENES = ((('standing', 'lab_static_robot_static_scene', 20.0), (11, 12)),
                 (('driving', 'lab_moving_robot_static_scene', 40.0), (2, 3, 4, 5, 11, 12, 13)))


def _run(world, duration, seed, work, params):
    """Simulates and processes one run in `work`; returns its scans paired with the ground truth."""
    stem = os.path.join(work, '%s_%d' % (world, seed))
    simulated, run = stem + '_sim.bag', stem + '_run.bag'
    simulate(world, simulated, duration, seed)
    process(simulated, run, (), params)
    return run_and_truth_pairs(run, simulated, MAX_TIME_DIFFERENCE)


def moving_obstacle_run(job):
    """The figures of one walk: job = (label, world, duration, seed, work, params)."""
    label, world, duration, seed, work, params = job
    pairs = _run(world, duration, seed, work, params)
    latency = onset_latencies(pairs, GATE)
    structure, standing = moving_reports_on_static_things(pairs, STRUCTURE_CLEARANCE, SETTLE)
    return {'robot': label, 'seed': seed, 'onsets': [event.get('latency_s') for event in latency['events']],
            'worst_latency_s': latency['max_s'] if latency['detected_onsets'] == latency['onsets'] else None,
            'coverage': moving_coverage(pairs, GATE, SETTLE)['coverage'],
            'furniture_scans': int((structure > 0).sum()), 'standing_person_scans': int((standing > 0).sum())}


def static_scene_run(job):
    """The false MOVING reports of one static scene: job = (label, world, duration, seed, work, params)."""
    label, world, duration, seed, work, params = job
    result = false_moving_in_static_scenes(_run(world, duration, seed, work, params))
    return {'robot': label, 'seed': seed, 'per_1000_scans': result['per_1000_scans'],
            'scans': result['static_scans']}


def _call(task):
    function, job = task
    return function(job)


def sweep(seeds, work, params, jobs=1, static_scenes=True, duration=None):
    """Runs every walk of `seeds` from both robots, and the static scenes when asked; `duration`
    (s) shortens every run. Returns {'walks': [...], 'static': [...]}, in the order run."""
    tasks = [(moving_obstacle_run, (label, world, duration or world_duration, seed, work, params))
             for label, world, world_duration in MOVING_WORLDS for seed in seeds]
    if static_scenes:
        tasks += [(static_scene_run, (label, world, duration or world_duration, seed, work, params))
                  for (label, world, world_duration), scene_seeds in STATIC_SCENES for seed in scene_seeds]
    if jobs > 1:
        with multiprocessing.Pool(jobs) as pool:
            results = pool.map(_call, tasks)
    else:
        results = [_call(task) for task in tasks]
    walks = [result for result in results if 'onsets' in result]
    return {'walks': walks, 'static': [result for result in results if 'onsets' not in result]}


def _seconds(value):
    return 'missed' if value is None else '%.3f' % value


def format_report(results):
    """One line per walk and static scene, then per robot the worst latencies, the mean coverage
    and the scans with furniture MOVING."""
    lines = []
    for walk in results['walks']:
        lines.append('%-8s seed %3d  worst latency %s s (onsets %s)  coverage %.3f  furniture %d  '
                     'standing person %d' % (
                         walk['robot'], walk['seed'], _seconds(walk['worst_latency_s']),
                         ' '.join(_seconds(onset) for onset in walk['onsets']), walk['coverage'],
                         walk['furniture_scans'], walk['standing_person_scans']))
    for scene in results['static']:
        lines.append('%-8s static scene seed %3d  false MOVING %.2f per 1000 scans (%d scans)' % (
            scene['robot'], scene['seed'], scene['per_1000_scans'], scene['scans']))
    for label, _, _ in MOVING_WORLDS:
        walks = [walk for walk in results['walks'] if walk['robot'] == label]
        if not walks:
            continue
        latencies = [walk['worst_latency_s'] for walk in walks]
        missed = sum(latency is None for latency in latencies)
        found = [latency for latency in latencies if latency is not None]
        lines.append('%s robot, %d walks: worst latency %s-%s s%s, mean coverage %.3f, furniture MOVING in %d '
                     'scans' % (label, len(walks), _seconds(min(found)) if found else '-',
                                _seconds(max(found)) if found else '-',
                                ', %d with a start missed' % missed if missed else '',
                                float(np.mean([walk['coverage'] for walk in walks])),
                                sum(walk['furniture_scans'] for walk in walks)))
    return '\n'.join(lines)


def _seed_list(text):
    """'5-12' or '5,7,9' or '5-8,13'."""
    seeds = []
    for part in text.split(','):
        first, _, last = part.partition('-')
        seeds += list(range(int(first), int(last or first) + 1))
    return seeds


def build_parser():
    parser = argparse.ArgumentParser(
        prog='detection_sweep',
        description='Simulates the walking person of the paper\'s experiments 3 and 4 at several seeds, and '
                    'the static scenes of experiments 1 and 2, runs process_bag over each, and prints what '
                    'the tests of test/python/detection judge: latencies, coverage, furniture MOVING, false '
                    'MOVING per 1000 scans.')
    parser.add_argument('--seeds', type=_seed_list, default=_seed_list('5-12'),
                        help='seeds of the walks, e.g. 5-12 or 5,7,13-20 (default 5-12)')
    parser.add_argument('--params', help="detector parameter file (default: the package's config/default.yaml)")
    parser.add_argument('--work', help='folder for the bags (default: a temporary folder, removed at the end)')
    parser.add_argument('--jobs', type=int, default=1, help='runs at once (default 1)')
    parser.add_argument('--no-static', action='store_true', help='leave out the static scenes')
    parser.add_argument('--duration', type=float, help='s of every run, shorter for a quick look (default: '
                                                       'each world\'s, 30 s or 40 s; static scenes 20 s or 40 s)')
    return parser


def main(argv=None):
    arguments = build_parser().parse_args(sys.argv[1:] if argv is None else argv[1:])
    params = arguments.params or default_params_file()
    try:
        if arguments.work:
            os.makedirs(arguments.work, exist_ok=True)
            results = sweep(arguments.seeds, arguments.work, params, max(1, arguments.jobs),
                            not arguments.no_static, arguments.duration)
        else:
            with tempfile.TemporaryDirectory(prefix='detection_sweep_') as work:
                results = sweep(arguments.seeds, work, params, max(1, arguments.jobs),
                                not arguments.no_static, arguments.duration)
    except (OSError, RuntimeError, ValueError) as error:
        sys.stderr.write('detection_sweep: error: %s\n' % error)
        return 2
    print(format_report(results))
    return 0
