"""The detector over many walks of the simulated person and over the static scenes, as the tests of
test/python/detection judge one: per seed of each moving-obstacle world, the latency of every
start of a motion, the share of scans with the person MOVING, and the scans with furniture or a
standing person MOVING; per static scene, the false MOVING reports per 1000 scans. The figures of
the README's "How good it is" come from it. With --json the figures are also written to a file, and
with --compare an earlier such file is set against this run, run by run: how a parameter file or a
change of the code moves them."""
import json
import multiprocessing
import os
import sys
import tempfile

import numpy as np

from laser_moving_obstacles.tool_errors import ArgumentParser

from laser_moving_obstacles.evaluation.detection import (false_moving_in_static_scenes, moving_coverage,
                                                         moving_reports_on_static_things, onset_latencies,
                                                         stop_latencies)
from laser_moving_obstacles.evaluation.loaders import run_and_truth_pairs

from laser_moving_obstacles.package_files import default_params_file
from laser_moving_obstacles.progress import Progress

from .pipeline_runs import process, simulate

# As the tests judge a run (test/python/detection).
GATE = 0.5                 # m, a MOVING detection to the true person
SETTLE = 0.5               # s, allowed to see a start or a stop
STRUCTURE_CLEARANCE = 0.75  # m, a MOVING report farther than this from the person is structure
STOP_LIMIT = 0.3            # s, a walker who stops is not MOVING this long after (the target)
MAX_TIME_DIFFERENCE = 0.02  # s, a run's scan to its ground truth

# (label, world, duration in s): the paper's experiments 3 and 4, and 1 and 2.
MOVING_WORLDS = (('standing', 'lab_static_robot_moving_obstacle', 30.0),
                 ('driving', 'lab_moving_robot_moving_obstacle', 40.0))
STATIC_SCENES = ((('standing', 'lab_static_robot_static_scene', 20.0), (11, 12)),
                 (('driving', 'lab_moving_robot_static_scene', 40.0), (2, 3, 4, 5, 11, 12, 13)))


def _run(world, duration, seed, work, params, reuse):
    """Simulates (unless `reuse` finds the simulation in `work` already) and processes one run in
    `work`; returns its scans paired with the ground truth."""
    stem = os.path.join(work, '%s_%d_%gs' % (world, seed, duration))
    simulated, run = stem + '_sim.bag', stem + '_run.bag'
    if not (reuse and os.path.isfile(simulated)):
        simulate(world, simulated, duration, seed)
    process(simulated, run, (), params)
    return run_and_truth_pairs(run, simulated, MAX_TIME_DIFFERENCE)


def moving_obstacle_run(job):
    """The figures of one walk: job = (label, world, duration, seed, work, params, reuse)."""
    label, world, duration, seed, work, params, reuse = job
    pairs = _run(world, duration, seed, work, params, reuse)
    latency = onset_latencies(pairs, GATE)
    structure, standing = moving_reports_on_static_things(pairs, STRUCTURE_CLEARANCE, SETTLE)
    return {'robot': label, 'seed': seed, 'onsets': [event.get('latency_s') for event in latency['events']],
            'worst_latency_s': latency['max_s'] if latency['detected_onsets'] == latency['onsets'] else None,
            'coverage': moving_coverage(pairs, GATE, SETTLE)['coverage'],
            'stops': stop_latencies(pairs, GATE, STOP_LIMIT)['latencies_s'],
            'furniture_scans': int((structure > 0).sum()), 'standing_person_scans': int((standing > 0).sum())}


def static_scene_run(job):
    """The false MOVING reports of one static scene: job = (label, world, duration, seed, work, params,
    reuse)."""
    label, world, duration, seed, work, params, reuse = job
    result = false_moving_in_static_scenes(_run(world, duration, seed, work, params, reuse))
    return {'robot': label, 'seed': seed, 'per_1000_scans': result['per_1000_scans'],
            'scans': result['static_scans']}


def _call(task):
    function, job = task
    return function(job)


def _describe(result):
    kind = 'walk' if 'onsets' in result else 'static scene'
    return '%s, %s robot, seed %d done' % (kind, result['robot'], result['seed'])


def sweep(seeds, work, params, jobs=1, static_scenes=True, duration=None, quiet=True, reuse=False):
    """Runs every walk of `seeds` from both robots, and the static scenes when asked; `duration`
    (s) shortens every run; progress on stderr unless `quiet`; `reuse` takes the simulated bags
    already in `work`. Returns {'walks': [...], 'static': [...]}, in the order run."""
    tasks = [(moving_obstacle_run, (label, world, duration or world_duration, seed, work, params, reuse))
             for label, world, world_duration in MOVING_WORLDS for seed in seeds]
    if static_scenes:
        tasks += [(static_scene_run, (label, world, duration or world_duration, seed, work, params, reuse))
                  for (label, world, world_duration), scene_seeds in STATIC_SCENES for seed in scene_seeds]
    progress = Progress('detection_sweep', len(tasks), quiet)
    results = []
    if jobs > 1:
        with multiprocessing.Pool(jobs) as pool:
            for result in pool.imap(_call, tasks):  # in order, as each is done
                results.append(result)
                progress.step(_describe(result))
    else:
        for task in tasks:
            results.append(_call(task))
            progress.step(_describe(results[-1]))
    walks = [result for result in results if 'onsets' in result]
    return {'walks': walks, 'static': [result for result in results if 'onsets' not in result]}


def _seconds(value):
    return 'missed' if value is None else '%.3f' % value


def _walk_figures(walk):
    stops = '  MOVING after stops %s s' % ' '.join('%.3f' % s for s in walk['stops']) if walk.get('stops') else ''
    return 'worst latency %s s (onsets %s)  coverage %.3f  furniture %d  standing person %d%s' % (
        _seconds(walk['worst_latency_s']), ' '.join(_seconds(onset) for onset in walk['onsets']), walk['coverage'],
        walk['furniture_scans'], walk['standing_person_scans'], stops)


def format_report(results):
    """One line per walk and static scene, then per robot the worst latencies, the mean coverage
    and the scans with furniture MOVING."""
    lines = []
    for walk in results['walks']:
        lines.append('%-8s seed %3d  %s' % (walk['robot'], walk['seed'], _walk_figures(walk)))
    for scene in results['static']:
        lines.append('%-8s static scene seed %3d  false MOVING %.2f per 1000 scans (%d scans)' % (
            scene['robot'], scene['seed'], scene['per_1000_scans'], scene['scans']))
    for label, _, _ in MOVING_WORLDS:
        figures = _summary(results, label)
        if figures is None:
            continue
        found = figures['best'] is not None
        lines.append('%s robot, %d walks: worst latency %s-%s s%s, mean coverage %.3f, furniture MOVING in %d '
                     'scans; %s' % (label, figures['walks'], _seconds(figures['best']) if found else '-',
                                    _seconds(figures['worst']) if found else '-',
                                    ', %d with a start missed' % figures['missed'] if figures['missed'] else '',
                                    figures['coverage'], figures['furniture'], _stops_text(figures)))
    return '\n'.join(lines)


def _run_key(result, static):
    return ('static' if static else 'walk', result['robot'], result['seed'])


def _summary(results, label):
    """The per-robot figures the comparison sets side by side; None when the robot has no walk."""
    walks = [walk for walk in results['walks'] if walk['robot'] == label]
    if not walks:
        return None
    found = [walk['worst_latency_s'] for walk in walks if walk['worst_latency_s'] is not None]
    return {'walks': len(walks), 'missed': len(walks) - len(found),
            'best': min(found) if found else None, 'worst': max(found) if found else None,
            'above_0.5': sum(latency > GATE for latency in found),
            'coverage': float(np.mean([walk['coverage'] for walk in walks])),
            'furniture': sum(walk['furniture_scans'] for walk in walks),
            'standing_person': sum(walk['standing_person_scans'] for walk in walks),
            'stops': [stop for walk in walks for stop in walk.get('stops', [])]}


def _stops_text(figures):
    """How long the walkers stayed MOVING after they stopped, over a robot's walks."""
    stops = figures['stops']
    if not stops:
        return 'no stop seen'
    return 'MOVING after a stop: median %.3f s, at most %.3f s, %d of %d stops longer than %.1f s' % (
        float(np.median(stops)), max(stops), sum(stop > STOP_LIMIT for stop in stops), len(stops), STOP_LIMIT)


def _summary_line(figures):
    if figures is None:
        return 'no walks'
    return ('worst latency %s s%s, %d above %.1f s, mean coverage %.3f, furniture %d, standing person %d; %s' % (
        _seconds(figures['worst']), ', %d missed' % figures['missed'] if figures['missed'] else '',
        figures['above_0.5'], GATE, figures['coverage'], figures['furniture'], figures['standing_person'],
        _stops_text(figures)))


def format_comparison(before, after):
    """The runs whose figures differ between two sweeps (before -> after), the runs only one of them
    has, and per robot the worst latency, the walks above 0.5 s, the mean coverage and the scans with
    furniture or a standing person MOVING; then the static scenes' false MOVING per 1000 scans."""
    def indexed(results):
        runs = {_run_key(walk, False): walk for walk in results['walks']}
        runs.update({_run_key(scene, True): scene for scene in results['static']})
        return runs

    def figures(key, run):
        return '%.2f per 1000 scans' % run['per_1000_scans'] if key[0] == 'static' else _walk_figures(run)

    old, new = indexed(before), indexed(after)
    lines = []
    for key in sorted(set(old) | set(new), key=lambda key: (key[0] == 'static', key[1], key[2])):
        name = '%-8s %sseed %3d' % (key[1], 'static scene ' if key[0] == 'static' else '', key[2])
        if key not in old or key not in new:
            lines.append('%s: only %s: %s' % (name, 'after' if key in new else 'before',
                                              figures(key, new.get(key) or old.get(key))))
        elif figures(key, old[key]) != figures(key, new[key]):
            lines.append('%s: %s -> %s' % (name, figures(key, old[key]), figures(key, new[key])))
    if not lines:
        lines.append('no run changed')
    for label, _, _ in MOVING_WORLDS:
        first, second = _summary(before, label), _summary(after, label)
        if first is None and second is None:
            continue
        lines.append('%s robot: %s -> %s' % (label, _summary_line(first), _summary_line(second)))
    for results, when in ((before, 'before'), (after, 'after')):
        scenes = results['static']
        if scenes:
            lines.append('static scenes %s: %s false MOVING per 1000 scans in all' % (
                when, '%.2f' % sum(scene['per_1000_scans'] for scene in scenes)))
    return '\n'.join(lines)


def _seed_list(text):
    """'5-12' or '5,7,9' or '5-8,13'."""
    seeds = []
    for part in text.split(','):
        first, _, last = part.partition('-')
        seeds += list(range(int(first), int(last or first) + 1))
    return seeds


def build_parser():
    parser = ArgumentParser(
        prog='detection_sweep',
        description='Simulates the walking person of the paper\'s experiments 3 and 4 at several seeds, and '
                    'the static scenes of experiments 1 and 2, runs process_bag over each, and prints what '
                    'the tests of test/python/detection judge: latencies, coverage, furniture MOVING, false '
                    'MOVING per 1000 scans.')
    parser.add_argument('--seeds', type=_seed_list, default=_seed_list('5-12'),
                        help='seeds of the walks, e.g. 5-12 or 5,7,13-20 (default 5-12)')
    parser.add_argument('--params', help="detector parameter file (default: the package's config/default.yaml)")
    parser.add_argument('--work', help='folder for the bags (default: a temporary folder, removed at the end)')
    parser.add_argument('--reuse-simulations', action='store_true',
                        help='take the simulated bags an earlier run left in --work (same seeds and duration) '
                             'instead of simulating them again: for comparing parameter files or builds')
    parser.add_argument('--jobs', type=int, default=1, help='runs at once (default 1)')
    parser.add_argument('--no-static', action='store_true', help='leave out the static scenes')
    parser.add_argument('--duration', type=float, help='s of every run, shorter for a quick look (default: '
                                                       'each world\'s, 30 s or 40 s; static scenes 20 s or 40 s)')
    parser.add_argument('--json', help='also write the figures of every run to this file, for --compare')
    parser.add_argument('--quiet', action='store_true', help='no progress lines on stderr')
    parser.add_argument('--compare', help='a file written by --json: print, after the report, what changed '
                                          'from those runs to these')
    return parser


def main(argv=None):
    arguments = build_parser().parse_args(sys.argv[1:] if argv is None else argv[1:])
    params = arguments.params or default_params_file()
    before = None
    if arguments.compare:
        try:
            with open(arguments.compare) as stream:
                before = json.load(stream)
            if not isinstance(before, dict) or 'walks' not in before or 'static' not in before:
                raise ValueError('not a detection_sweep --json file')
        except (OSError, ValueError) as error:
            sys.stderr.write('detection_sweep: error: --compare %s: %s\n' % (arguments.compare, error))
            return 2
    if arguments.reuse_simulations and not arguments.work:
        sys.stderr.write('detection_sweep: error: --reuse-simulations needs --work\n')
        return 2
    try:
        if arguments.work:
            os.makedirs(arguments.work, exist_ok=True)
            results = sweep(arguments.seeds, arguments.work, params, max(1, arguments.jobs),
                            not arguments.no_static, arguments.duration, arguments.quiet,
                            arguments.reuse_simulations)
        else:
            with tempfile.TemporaryDirectory(prefix='detection_sweep_') as work:
                results = sweep(arguments.seeds, work, params, max(1, arguments.jobs),
                                not arguments.no_static, arguments.duration, arguments.quiet)
    except (OSError, RuntimeError, ValueError) as error:
        sys.stderr.write('detection_sweep: error: %s\n' % error)
        return 2
    print(format_report(results))
    if arguments.json:
        try:
            with open(arguments.json, 'w') as stream:
                json.dump(results, stream, indent=1, default=lambda value: value.item())  # numpy scalars
        except OSError as error:
            sys.stderr.write('detection_sweep: error: --json %s: %s\n' % (arguments.json, error))
            return 2
    if before is not None:
        print('\nCompared with %s:' % arguments.compare)
        print(format_comparison(before, results))
    return 0
