"""JSON and Markdown output of an evaluation."""
import json
import math

import numpy as np


def _plain(value):
    """JSON-ready copy: numpy scalars and arrays to Python, NaN and inf to None."""
    if isinstance(value, dict):
        return {str(key): _plain(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(item) for item in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return _plain(value.item())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_json(path, metrics):
    with open(str(path), 'w') as stream:
        json.dump(_plain(metrics), stream, indent=2, sort_keys=True)
        stream.write('\n')


def number(value, digits=3):
    """Text of a figure for a table: 'n/a' for None."""
    if value is None:
        return 'n/a'
    if isinstance(value, int):
        return str(value)
    return '%.*f' % (digits, value)


def _odometry_lines(odometry):
    lines = ['## Odometry', '',
             '| trajectory | poses | ATE RMSE (m) | ATE max (m) | heading RMSE (deg) | drift (% of distance) | drift (deg/m) |',
             '|---|---|---|---|---|---|---|']
    for label, result in odometry.items():
        ate, relative = result['absolute'], result.get('relative') or {}
        lines.append('| %s | %d | %s | %s | %s | %s | %s |' % (
            label, ate['poses'], number(ate['rmse_m']), number(ate['max_m']),
            number(ate['heading_rmse_deg'], 2), number(relative.get('translation_percent'), 2),
            number(relative.get('rotation_deg_per_m'), 2)))
    segment = next((r['relative']['segment_length_m'] for r in odometry.values() if r.get('relative')), None)
    lines += ['', 'ATE after SE(2) alignment of the whole trajectory; drift over segments of %s m '
              'travelled.' % number(segment, 1), '']
    return lines


def _detection_lines(detection):
    lines = ['## Detection of moving objects', '', 'Scans compared: %d.' % detection['scans'], '',
             '| gate (m) | TP | FP | FN | precision | recall | F1 | FP on a moving object | MOVING reports on a moving object |',
             '|---|---|---|---|---|---|---|---|---|']
    for result in detection['precision_recall']:
        lines.append('| %.2f | %d | %d | %d | %s | %s | %s | %d | %s |' % (
            result['gate_m'], result['true_positives'], result['false_positives'], result['false_negatives'],
            number(result['precision']), number(result['recall']), number(result['f1']),
            result['on_moving_objects'], number(result['report_precision'])))
    mot, latency = detection['clear_mot'], detection['latency']
    static, velocity = detection['static_scenes'], detection['velocity']
    coverage = detection['coverage']
    lines += ['', '| statistic | value |', '|---|---|',
              '| MOTA (gate %.2f m) | %s |' % (mot['gate_m'], number(mot['mota'])),
              '| MOTP (m) | %s |' % number(mot['motp_m']),
              '| id switches | %d |' % mot['id_switches'],
              '| motion onsets detected | %d of %d |' % (latency['detected_onsets'], latency['onsets']),
              '| latency, mean (scans / s) | %s / %s |' % (number(latency['mean_scans'], 1), number(latency['mean_s'])),
              '| latency, max (scans / s) | %s / %s |' % (number(latency['max_scans']), number(latency['max_s'])),
              '| coverage, %.1f s after onset | %s (%d scans) |' % (coverage['settle_s'], number(coverage['coverage']), coverage['scans']),
              '| false MOVING per 1000 scans without motion, %.1f s after any | %s (%d scans) |'
              % (static['settle_s'], number(static['per_1000_scans'], 1), static['static_scans']),
              '| velocity RMSE (m/s) | %s (%d matches) |' % (number(velocity['rmse_m_per_s']), velocity['matches']),
              '']
    return lines + _error_lines(detection.get('errors'))


def _error_lines(errors):
    """Why the detector erred: what it reported at the moving objects it missed, and the reasons
    of its false MOVING reports."""
    if not errors:
        return []
    lines = ['### What the detector reported where it erred (gate %.2f m)' % errors['gate_m'], '',
             '| missed moving object: nearest report | scans |', '|---|---|']
    lines += ['| %s | %d |' % (row['what'], row['count']) for row in errors['missed']]
    lines += ['', '| false MOVING report: its reason | reports |', '|---|---|']
    lines += ['| %s | %d |' % (row['reason'], row['count']) for row in errors['false_moving']]
    return lines + ['']


def _simplification_lines(simplification):
    lines = ['## Simplification (Table 2: eqs. 17-18)', '',
             '| object | RMSE noise (mm) | RMSE filtered (mm) | RMSE simplified (mm) | beams | vertices | compression |',
             '|---|---|---|---|---|---|---|']
    for row in simplification['objects']:
        lines.append('| %d | %.4f | %.4f | %.4f | %d | %d | 1:%.1f |' % (
            row['id'], row['rmse_noise_mm'], row['rmse_filtered_mm'], row['rmse_simplified_mm'],
            row['beams'], row['vertices'], row['compression']))
    lines += ['', 'Overall compression 1:%s; filtered: median over %d beams.'
              % (number(simplification['compression'], 1), simplification['median_window']), '']
    return lines


def markdown_report(metrics, plots):
    """The report for people: inputs, the tables of every section present, the plots."""
    lines = ['# Evaluation report', '', '- run: `%s`' % metrics['inputs']['run'],
             '- ground truth: `%s` (%s)' % (metrics['inputs']['ground_truth'], metrics['inputs']['ground_truth_kind']),
             '- command: `%s`' % metrics['inputs']['command'], '']
    if metrics.get('odometry'):
        lines += _odometry_lines(metrics['odometry'])
    if metrics.get('detection'):
        lines += _detection_lines(metrics['detection'])
    if metrics.get('simplification'):
        lines += _simplification_lines(metrics['simplification'])
    for note in metrics.get('notes', []):
        lines.append('- ' + note)
    if metrics.get('notes'):
        lines.append('')
    if plots:
        lines += ['## Plots', '']
        lines += ['![%s](%s)' % (name, file_name) for name, file_name in sorted(plots.items())]
        lines.append('')
    return '\n'.join(lines)
