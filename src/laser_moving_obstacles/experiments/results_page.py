"""docs/results.md: the tables and figures of the reproduction, and the command that regenerates it."""
import datetime

from laser_moving_obstacles.evaluation.report import number

from .table2 import PAPER_CIRCLE_COMPRESSION
from .table2_explanation import explain_object, verdict


def _table2_lines(table2):
    world = table2['world']
    objects = {o.id: o for o in world.static_objects}
    lines = ['## Table 2: simplification error per object', '',
             'Scene `%s` (%s), %.0f s at 40 Hz, seed %d: %d scans, each object measured in every scan. '
             'RMSE against the noise-free beams (`scan_ideal`) by eqs. 17-18; "filtered" is a median over 3 '
             'beams; compression is beams per outline vertex. Detected outlines are attributed to the '
             "world's objects by the mean distance of their vertices to the object's surface (at most 0.10 m)."
             % (table2['scene'].world, table2['scene'].title, table2['scene'].duration, table2['scene'].seed,
                table2['summary']['scans']), '',
             '| object | shape | noise (mm) | paper | filtered (mm) | paper | simplified (mm) | paper | simplified vs paper | compression |',
             '|---|---|---|---|---|---|---|---|---|---|']
    for row in table2['comparison']:
        measured, paper = row['measured_mm'], row['paper_mm']
        lines.append('| %d | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %s | 1:%.0f |' % (
            row['id'], row['kind'], measured[0], paper[0], measured[1], paper[1], measured[2], paper[2],
            verdict(measured[2], paper[2]), row['compression']))
    circle = next((row for row in table2['comparison'] if row['kind'] in ('circle', 'cylinder')), None)
    lines += ['', 'Overall compression 1:%s.' % number(table2['summary']['compression'], 1)]
    if circle:
        lines[-1] += (' The circular object %d: 1:%.0f here, 1:%.0f in the paper (1080 points to 24).'
                      % (circle['id'], circle['compression'], PAPER_CIRCLE_COMPRESSION))
        lines[-1] += (' With M = 5 (`simplify_max_skipped`) read as the maximum number of points'
                      ' skipped in a row, as the paper\'s text and Table 1 say, no object can be'
                      ' compressed beyond 1:6: the published 1:45 contradicts Table 1 (eq. 4 read'
                      ' literally, "skip while k < M", would make M a minimum instead).')
    lines += ['', '![Table 2 against the paper](results/table2.png)', '', '### Object by object', '']
    for row in table2['comparison']:
        lines.append('- **Object %d (%s).** %s' % (row['id'], row['kind'], explain_object(row, objects[row['id']])))
    missing = sorted(set(objects) - {row['id'] for row in table2['comparison']})
    if missing:
        lines.append('- Objects without a row (no outline attributed to them): %s.' % ', '.join(map(str, missing)))
    return lines + ['']


def _experiment_lines(results):
    lines = ['## The four experiments of "Verification and experiments"', '',
             'Simulated laboratory (10 m x 7 m, tables, chairs, paper boxes, a metal cabinet, a dark sofa), '
             'Hokuyo UTM-30LX at 40 Hz; the moving-robot worlds have a loose scanner mount (3 mm, 0.004 rad '
             'of jitter per scan) and miscalibrated wheels, as the paper\'s loosely attached LRF. Each '
             'experiment is run twice through `process_bag`: with the wheel odometry (TF odom -> base_link) '
             'as the prior of the laser odometry, and with the laser odometry alone (`--no-wheel-odometry`, '
             'constant-velocity prior). The paper compares "odometry" and "laser odometry" as the '
             'localisation; here the detector always localises with its ICP, and the wheel odometry itself is '
             'evaluated as a trajectory in the odometry table below.', '',
             '| experiment | localisation | scans | objects per scan | MOVING per scan | scans with MOVING | precision | recall | F1 | MOVING reports on the person | latency (s) | coverage | false MOVING / 1000 static scans | MOTA | id switches | ms/scan |',
             '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for result in results['experiments']:
        for mode, run in result['runs'].items():
            counts, detection = run['counts'], run['detection'] or {}
            lines.append('| %s | %s | %d | %s +- %s | %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |' % (
                result['experiment'].title, mode.replace('_', ' '), counts['scans'],
                number(counts['objects_mean'], 1), number(counts['objects_std'], 1), number(counts['moving_mean'], 2),
                counts['scans_with_moving'], number(detection.get('precision')), number(detection.get('recall')),
                number(detection.get('f1')), number(detection.get('report_precision')),
                number(detection.get('latency_mean_s'), 2),
                number(detection.get('coverage'), 2), number(detection.get('false_moving_per_1000_static_scans'), 0), number(detection.get('mota')),
                number(detection.get('id_switches')),
                number(run['speed'].get('us_per_scan_median', 0.0) / 1000.0, 2)))
    lines += ['', 'Precision, recall and F1: per scan, MOVING objects against the truly moving person while beams '
              'hit it, Hungarian matching within 0.5 m. MOVING reports on the person: the share of MOVING objects '
              'within 0.5 m of it (a second report of the person, such as a leg reported on its own, is a false positive '
              'of the one-to-one precision, not of this share). Latency: from the start of the motion to the first '
              'matched MOVING report. Coverage: the share of the scans, from 0.5 s after the motion was first seen, '
              'in which the moving person is matched by a MOVING report. False MOVING per 1000 static scans: MOVING reports in the scans where '
              'nothing moves nor moved in the last 0.5 s (the whole run in the static scenes). ms/scan: median of process_bag.', '',
              '### Objects over time (Figs. 25-27)', '', '![objects over time](results/objects_over_time.png)', '',
              '### MOVING objects over time (Figs. 32-33)', '',
              '![MOVING objects over time](results/moving_objects_over_time.png)', '',
              '### Displacements, static robot with one moving obstacle (Figs. 28-31)', '',
              'Between consecutive scans (Figs. 28-29) and from where each object was first seen (Figs. 30-31), '
              'in x and y of the odom frame, laser odometry with the wheel prior.', '',
              '![displacement between scans](results/step_displacements.png)', '',
              '![overall displacement](results/overall_displacements.png)', '']
    return lines


def _odometry_lines(results, files):
    lines = ['## Odometry on the simulated runs', '',
             '| experiment | trajectory | ATE RMSE (m) | heading RMSE (deg) | drift (% of distance, 1 m segments) |',
             '|---|---|---|---|---|']
    for result in results['experiments']:
        for label, odometry in result['odometry'].items():
            lines.append('| %s | %s | %s | %s | %s |' % (
                result['experiment'].title, label, number(odometry['ate_m']), number(odometry['heading_rmse_deg'], 2),
                number(odometry['drift_percent'], 2)))
    lines += ['', 'ATE after the SE(2) alignment of the whole trajectory onto the true base_link pose. Drift is '
              'n/a where the robot stands.', '']
    for name in sorted(files):
        if name.startswith('trajectories_'):
            lines += ['![%s](results/%s)' % (name, files[name]), '']
    return lines


def _figure8_lines(figure8):
    lines = ['## Real recording: the figure-eight (odometry)', '']
    if figure8 is None:
        return lines + ['The recording `sick_figure8_malaga_with_reference.bag` was not found: no figures.', '']
    lines += ['`%s` (SICK, about 1 Hz keyframes, up to 0.6 m and 21 deg between scans) against `%s`.'
              % (figure8['bag'], figure8['reference']), '',
              '| trajectory | poses | ATE RMSE (m) | heading RMSE (deg) | drift (% of distance) |', '|---|---|---|---|---|']
    for label, result in figure8['trajectories'].items():
        absolute, relative = result['absolute'], result.get('relative') or {}
        lines.append('| %s | %d | %s | %s | %s |' % (label, absolute['poses'], number(absolute['rmse_m']),
                                                    number(absolute['heading_rmse_deg'], 2),
                                                    number(relative.get('translation_percent'), 2)))
    lines += ['', 'This recording has no annotation of moving objects: it gives no detection figures.', '']
    return lines


def write_results_page(path, results, files, command, params):
    lines = ['# Results: reproducing Dekan et al. (2018)', '',
             'Generated by `%s` (%s, %.0f s on this machine) with the detector parameters of `%s`. '
             'Every figure below comes from that run; run it again after changing the detector.'
             % (command, datetime.date.today().isoformat(), results['seconds'],
                params or 'the built-in defaults'), '',
             'Regenerate (after `source devel/setup.bash`):', '', '    %s' % command, '',
             'Options: `--docs DIR` (where results.md goes), `--work DIR` (keep the bags), `--params P.yaml`, '
             '`--data DIR` (real recordings). All numbers are also in `results/results.json`.', '']
    lines += _table2_lines(results['table2'])
    lines += _experiment_lines(results)
    lines += _odometry_lines(results, files)
    lines += _figure8_lines(results['figure8'])
    with open(str(path), 'w') as stream:
        stream.write('\n'.join(lines))
