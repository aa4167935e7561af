"""Evaluation of one run against its ground truth: loads both, computes every metric the data
allows, writes DIR/metrics.json, DIR/report.md and the PNG plots."""
import os
from dataclasses import dataclass, field

import numpy as np

from . import plots
from laser_moving_obstacles.progress import Progress
from .detection import DEFAULT_GATES, DEFAULT_MOT_GATE, evaluate_detection, labelled_errors
from .loaders import (bag_topics, outlines_in_sensor_frame, read_bag_topics, read_object_csv,
                      read_tum, sensor_frame_objects, state_reason_label, trajectory_from_messages)
from .objects import ScanObjects, pair_scans
from .odometry_error import (DEFAULT_MAX_TIME_DIFFERENCE, DEFAULT_SEGMENT_LENGTH,
                             absolute_trajectory_error, relative_error)
from .report import markdown_report, write_json
from .simplification import SimplificationTable

TRUTH_POSE_TOPICS = ('/ground_truth/pose', '/reference_pose')
TRUTH_OBJECTS_TOPIC = '/ground_truth/obstacles'


@dataclass
class EvaluationOptions:
    obstacles_topic: str = '/moving_obstacles'
    odometry_topics: tuple = ('/laser_odom', '/odom')    # evaluated when present in the run
    scan_topic: str = '/scan'
    ideal_scan_topic: str = '/scan_ideal'
    gates: tuple = DEFAULT_GATES
    mot_gate: float = DEFAULT_MOT_GATE
    max_time_difference: float = DEFAULT_MAX_TIME_DIFFERENCE
    segment_length: float = DEFAULT_SEGMENT_LENGTH
    median_window: int = 3
    thresholds: list = field(default_factory=lambda: list(np.round(np.arange(0.02, 0.62, 0.02), 3)))
    plots: bool = True


def ground_truth_kind(path):
    lower = str(path).lower()
    if lower.endswith('.bag'):
        return 'bag'
    if lower.endswith('.csv'):
        return 'csv'
    return 'tum'


def load_ground_truth(path, options):
    """{'trajectory': Trajectory or None, 'objects': [ScanObjects] or None, 'scans': {...}}."""
    kind = ground_truth_kind(path)
    truth = {'kind': kind, 'trajectory': None, 'objects': None, 'scan': None, 'scan_ideal': None,
             'pose_topic': None}
    if kind == 'tum':
        truth['trajectory'] = read_tum(path)
    elif kind == 'csv':
        truth['objects'] = read_object_csv(path)
    else:
        available = bag_topics(path)
        wanted = [t for t in TRUTH_POSE_TOPICS + (TRUTH_OBJECTS_TOPIC, options.scan_topic,
                                                  options.ideal_scan_topic) if t in available]
        messages = read_bag_topics(path, wanted)
        pose_topic = next((t for t in TRUTH_POSE_TOPICS if messages.get(t)), None)
        if pose_topic:
            truth['trajectory'] = trajectory_from_messages(messages[pose_topic])
            truth['pose_topic'] = pose_topic
        if messages.get(TRUTH_OBJECTS_TOPIC):
            truth['objects'] = [sensor_frame_objects(m, truth=True) for m in messages[TRUTH_OBJECTS_TOPIC]]
            if not any(objects.visible.any() for objects in truth['objects']):
                for objects in truth['objects']:
                    objects.visible[:] = True
                truth['all_visible'] = True
        if messages.get(options.ideal_scan_topic) and messages.get(options.scan_topic):
            truth['scan'] = {m.header.stamp.to_sec(): m for m in messages[options.scan_topic]}
            truth['scan_ideal'] = {m.header.stamp.to_sec(): m for m in messages[options.ideal_scan_topic]}
    return truth


def _nearest(stamped, stamp, tolerance):
    if not stamped:
        return None
    keys = np.fromiter(stamped.keys(), dtype=float)
    index = int(np.argmin(np.abs(keys - stamp)))
    return stamped[keys[index]] if abs(keys[index] - stamp) <= tolerance else None


def simplification_table(arrays, truth, options):
    table = SimplificationTable(options.median_window)
    for array in arrays:
        stamp = array.header.stamp.to_sec()
        measured = _nearest(truth['scan'], stamp, options.max_time_difference)
        ideal = _nearest(truth['scan_ideal'], stamp, options.max_time_difference)
        if measured is None or ideal is None:
            continue
        table.add_scan(outlines_in_sensor_frame(array), np.asarray(measured.ranges, dtype=float),
                       np.asarray(ideal.ranges, dtype=float), measured.angle_min, measured.angle_increment)
    return table.summary()


def object_tracks(arrays):
    """{id: (times from the run's start, positions N x 2 in the fixed frame)}."""
    start = arrays[0].header.stamp.to_sec() if arrays else 0.0
    tracks = {}
    for array in arrays:
        for obstacle in array.obstacles:
            times, positions = tracks.setdefault(obstacle.id, ([], []))
            times.append(array.header.stamp.to_sec() - start)
            positions.append((obstacle.position.x, obstacle.position.y))
    return {key: (np.array(times), np.array(positions)) for key, (times, positions) in tracks.items()}


def input_odometry(ground_truth_path, truth, options, run_topics):
    """The odometry topics a ground-truth bag holds and the run does not: the input's own wheel
    odometry, the yardstick of the laser odometry. {label: Trajectory}."""
    if truth['kind'] != 'bag':
        return {}
    missing = [t for t in options.odometry_topics if t not in run_topics and t in bag_topics(ground_truth_path)]
    messages = read_bag_topics(ground_truth_path, missing)
    return {'%s (input)' % topic.lstrip('/'): trajectory_from_messages(messages[topic])
            for topic in missing if messages.get(topic)}


def _odometry_metrics(metrics, plot_files, estimates, truth, options, out_dir):
    """ATE and relative error of each estimated trajectory against the reference, into metrics."""
    metrics['odometry'], aligned = {}, {}
    for label, estimate in estimates.items():
        absolute = absolute_trajectory_error(estimate, truth['trajectory'], options.max_time_difference)
        aligned[label] = absolute.pop('aligned')
        reference = absolute.pop('reference')
        try:
            relative = relative_error(estimate, truth['trajectory'], options.segment_length,
                                      options.max_time_difference)
        except ValueError as error:
            relative = None
            metrics['notes'].append('%s: no relative error: %s' % (label, error))
        metrics['odometry'][label] = {'absolute': absolute, 'relative': relative}
    if options.plots:
        plot_files['trajectory'] = os.path.basename(plots.plot_trajectories(
            os.path.join(out_dir, 'trajectory.png'), reference, aligned))


def _detection_metrics(metrics, plot_files, arrays, truth, options, out_dir, progress):
    """Detection statistics (and the simplification table, with ideal scans) of the run's arrays."""
    detections = [sensor_frame_objects(array) for array in arrays]
    if options.plots:
        plot_files['objects'] = os.path.basename(plots.plot_object_counts(
            os.path.join(out_dir, 'objects_over_time.png'), detections))
        plot_files['displacement'] = os.path.basename(plots.plot_displacements(
            os.path.join(out_dir, 'displacement.png'), object_tracks(arrays)))
    if truth['objects'] is not None:
        progress.report('matching %d scans of detections with the ground truth' % len(detections))
        truth_objects = truth['objects']
        if not truth_objects:
            truth_objects = [ScanObjects(detected.stamp) for detected in detections]
            metrics['notes'].append('the ground truth has no object at all: every scan of the run is '
                                    'one where nothing moves')
        pairs = pair_scans(detections, truth_objects, options.max_time_difference)
        metrics['detection'] = evaluate_detection(pairs, options.gates, options.mot_gate, options.thresholds)
        if 'errors' in metrics['detection']:
            metrics['detection']['errors'] = labelled_errors(metrics['detection']['errors'], state_reason_label)
        if truth.get('all_visible'):
            metrics['notes'].append('ground truth gives no beam counts: every true object counted as visible')
        if options.plots and 'precision_recall_curve' in metrics['detection']:
            plot_files['precision_recall'] = os.path.basename(plots.plot_precision_recall(
                os.path.join(out_dir, 'precision_recall.png'), metrics['detection']['precision_recall_curve'],
                metrics['detection']['precision_recall'][0]))
    if truth['scan_ideal'] is not None:
        progress.report('simplification error of %d scans' % len(arrays))
        metrics['simplification'] = simplification_table(arrays, truth, options)


def evaluate(run_path, ground_truth_path, out_dir, options=None, command='', progress=None):
    """Runs every metric the inputs allow; returns the metrics dict (also written to out_dir).
    Reports each stage to `progress` (a Progress; none by default)."""
    options = options or EvaluationOptions()
    progress = progress or Progress('evaluate', quiet=True)
    progress.report('reading the ground truth %s' % ground_truth_path)
    truth = load_ground_truth(ground_truth_path, options)
    available = bag_topics(run_path)
    wanted = [t for t in (options.obstacles_topic,) + tuple(options.odometry_topics) if t in available]
    if not wanted:
        raise ValueError('%s: no %s: not a detector run (process_bag --output writes one)'
                         % (run_path, ' or '.join((options.obstacles_topic,) + tuple(options.odometry_topics))))
    if truth['trajectory'] is None and truth['objects'] is None:
        raise ValueError('%s: holds no ground truth (reference poses or objects)' % ground_truth_path)
    os.makedirs(str(out_dir), exist_ok=True)
    progress.report('reading the run %s' % run_path)
    run = read_bag_topics(run_path, wanted)
    parameters = {key: value for key, value in vars(options).items() if key != 'plots'}
    metrics = {'inputs': {'run': str(run_path), 'ground_truth': str(ground_truth_path),
                          'ground_truth_kind': truth['kind'], 'ground_truth_pose_topic': truth['pose_topic'],
                          'run_topics': sorted(available), 'command': command},
               'parameters': parameters, 'notes': []}
    plot_files = {}

    estimates = {topic.lstrip('/'): trajectory_from_messages(run[topic])
                 for topic in options.odometry_topics if run.get(topic)}
    estimates.update(input_odometry(ground_truth_path, truth, options, set(run)))
    if truth['trajectory'] is not None and estimates:
        progress.report('odometry error of %s' % ', '.join(sorted(estimates)))
        _odometry_metrics(metrics, plot_files, estimates, truth, options, out_dir)
    elif not estimates:
        metrics['notes'].append('the run has none of the odometry topics %s' % ', '.join(options.odometry_topics))

    arrays = run.get(options.obstacles_topic) or []
    if arrays:
        _detection_metrics(metrics, plot_files, arrays, truth, options, out_dir, progress)
    else:
        metrics['notes'].append('the run has no %s topic: no detection statistics' % options.obstacles_topic)

    metrics['plots'] = plot_files
    write_json(os.path.join(out_dir, 'metrics.json'), metrics)
    with open(os.path.join(out_dir, 'report.md'), 'w') as stream:
        stream.write(markdown_report(metrics, plot_files))
    return metrics
