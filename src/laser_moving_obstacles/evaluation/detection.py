"""Detection statistics of MOVING objects against truly moving objects, per scan pair
(``objects.pair_scans``): precision/recall/F1, CLEAR-MOT, motion-onset latency, coverage (how
much of a motion stays reported once seen), false MOVING objects in static scenes, velocity RMSE
and the precision-recall curve over the moving threshold.

A true object counts when it moves and beams hit it (``visible``). A MOVING detection near a moving
object that no beam hits is neither a hit nor a false alarm: the detector may still carry it.
"""
import numpy as np

from .loaders import MOVING_STATE
from .matching import distance_matrix, gated_assignment

DEFAULT_GATES = (0.5, 0.3)   # m, detection matching gates
DEFAULT_MOT_GATE = 0.75      # m, CLEAR-MOT gate


def _ratio(numerator, denominator):
    return float(numerator) / denominator if denominator > 0 else None


def moving_mask(detected, threshold=None):
    """MOVING detections: the detector's state, or, for a threshold t (m), decided objects whose
    displacement over the window exceeds t (eq. 16)."""
    if threshold is None:
        return detected.moving.copy()
    if detected.score is None:
        raise ValueError('detections carry no displacement to threshold')
    return detected.decided & (detected.score > threshold)


def match_moving(detected, truth, gate, threshold=None):
    """Matches of one scan. Returns (matches as (detection, truth) index pairs into the full arrays,
    false alarm detection indices, missed truth indices)."""
    predicted = np.nonzero(moving_mask(detected, threshold))[0]
    targets = np.nonzero(truth.moving & truth.visible)[0]
    hidden = np.nonzero(truth.moving & ~truth.visible)[0]
    local = gated_assignment(detected.positions[predicted], truth.positions[targets], gate)
    matches = [(int(predicted[d]), int(targets[t])) for d, t in local]
    matched_detections = {d for d, _ in matches}
    unmatched = [int(d) for d in predicted if d not in matched_detections]
    if len(hidden) and unmatched:
        near_hidden = distance_matrix(detected.positions[unmatched], truth.positions[hidden]).min(axis=1) < gate
        unmatched = [d for d, excused in zip(unmatched, near_hidden) if not excused]
    matched_truth = {t for _, t in matches}
    missed = [int(t) for t in targets if t not in matched_truth]
    return matches, unmatched, missed


def precision_recall(pairs, gate, threshold=None):
    """Per-scan counts summed over the run: true positives, false positives, misses, and
    precision, recall and F1 (None where undefined).

    The matching is one to one, so a second MOVING report of one moving object (a person's other
    leg: the detector reports objects, the truth has persons) is a false positive. Of those,
    ``on_moving_objects`` lie within the gate of a moving object; ``report_precision`` counts them
    as right: the fraction of MOVING reports that lie on something moving."""
    tp = fp = fn = on_moving = 0
    for detected, truth in pairs:
        matches, false_alarms, missed = match_moving(detected, truth, gate, threshold)
        tp, fp, fn = tp + len(matches), fp + len(false_alarms), fn + len(missed)
        targets = np.nonzero(truth.moving & truth.visible)[0]
        if false_alarms and len(targets):
            nearest = distance_matrix(detected.positions[false_alarms], truth.positions[targets]).min(axis=1)
            on_moving += int((nearest < gate).sum())
    precision, recall = _ratio(tp, tp + fp), _ratio(tp, tp + fn)
    f1 = (2.0 * precision * recall / (precision + recall)
          if precision is not None and recall is not None and precision + recall > 0 else None)
    return {'gate_m': gate, 'true_positives': tp, 'false_positives': fp, 'false_negatives': fn,
            'on_moving_objects': on_moving, 'report_precision': _ratio(tp + on_moving, tp + fp),
            'precision': precision, 'recall': recall, 'f1': f1}


def clear_mot(pairs, gate=DEFAULT_MOT_GATE):
    """CLEAR-MOT (Bernardin and Stiefelhagen 2008) of MOVING detections on visible moving objects:
    correspondences of the previous scan are kept while within the gate, the rest assigned by the
    Hungarian method; an id switch is a true object matched to another detection id than before.
    MOTA = 1 - (misses + false positives + switches) / true objects; MOTP = mean matched distance."""
    last_match = {}
    previous = {}
    misses = false_positives = switches = objects = matches_count = 0
    distance_sum = 0.0
    for detected, truth in pairs:
        predicted = np.nonzero(detected.moving)[0]
        targets = np.nonzero(truth.moving & truth.visible)[0]
        hidden = np.nonzero(truth.moving & ~truth.visible)[0]
        objects += len(targets)
        detection_by_id = {int(detected.ids[d]): int(d) for d in predicted}
        matches, used_detections, used_targets = [], set(), set()
        for t in targets:
            true_id = int(truth.ids[t])
            d = detection_by_id.get(previous.get(true_id, -1))
            if d is not None and d not in used_detections and \
                    np.linalg.norm(detected.positions[d] - truth.positions[t]) < gate:
                matches.append((d, int(t)))
                used_detections.add(d)
                used_targets.add(int(t))
        free_detections = [int(d) for d in predicted if int(d) not in used_detections]
        free_targets = [int(t) for t in targets if int(t) not in used_targets]
        for d, t in gated_assignment(detected.positions[free_detections], truth.positions[free_targets], gate):
            matches.append((free_detections[d], free_targets[t]))
        current = {}
        matched_detections = set()
        for d, t in matches:
            true_id, detection_id = int(truth.ids[t]), int(detected.ids[d])
            if true_id in last_match and last_match[true_id] != detection_id:
                switches += 1
            last_match[true_id] = detection_id
            current[true_id] = detection_id
            matched_detections.add(d)
            distance_sum += float(np.linalg.norm(detected.positions[d] - truth.positions[t]))
        previous = current
        matches_count += len(matches)
        misses += len(targets) - len(matches)
        unmatched = [d for d in predicted if int(d) not in matched_detections]
        if len(hidden) and unmatched:
            near = distance_matrix(detected.positions[unmatched], truth.positions[hidden]).min(axis=1) < gate
            unmatched = [d for d, excused in zip(unmatched, near) if not excused]
        false_positives += len(unmatched)
    mota = 1.0 - (misses + false_positives + switches) / objects if objects else None
    return {'gate_m': gate, 'mota': mota, 'motp_m': _ratio(distance_sum, matches_count),
            'id_switches': switches, 'misses': misses, 'false_positives': false_positives,
            'matches': matches_count, 'true_objects': objects}


class MotionStarts:
    """When each true object's current motion started, as far as beams could tell: a start is a
    scan in which the object moves, is visible, and was static (or not in the scene) when last
    seen. An object that starts moving while hidden starts when it is seen again; one that keeps
    moving while hidden does not start again."""

    def __init__(self):
        self._was_moving = {}
        self._since = {}

    def update(self, truth):
        """Reads one scan of ground truth. Returns the ids whose motion starts in it."""
        started, present = set(), set()
        for t, true_id in enumerate(truth.ids):
            true_id = int(true_id)
            present.add(true_id)
            moving_now = bool(truth.moving[t])
            if not moving_now:
                self._since.pop(true_id, None)
            elif truth.visible[t] and not self._was_moving.get(true_id, False):
                self._since[true_id] = truth.stamp
                started.add(true_id)
            if truth.visible[t] or not moving_now:
                self._was_moving[true_id] = moving_now
        for true_id in list(self._was_moving):
            if true_id not in present:
                self._was_moving[true_id] = False
        return started

    def since(self, true_id):
        """s, stamp of the start of the object's current motion, or None."""
        return self._since.get(int(true_id))


def onset_latencies(pairs, gate=DEFAULT_GATES[0]):
    """For every start of a motion (``MotionStarts``), the scans and seconds until a MOVING
    detection first matches it. Motions that end before one does are listed as missed."""
    starts, pending, events = MotionStarts(), {}, []
    for index, (detected, truth) in enumerate(pairs):
        matched_truth = {t for _, t in match_moving(detected, truth, gate)[0]}
        started = starts.update(truth)
        for t, true_id in enumerate(truth.ids):
            true_id = int(true_id)
            if true_id in started and true_id not in pending:
                pending[true_id] = (index, truth.stamp)
            if not truth.moving[t] and true_id in pending:
                _, onset_stamp = pending.pop(true_id)
                events.append({'id': true_id, 'onset_stamp': onset_stamp, 'detected': False})
            if true_id in pending and t in matched_truth:
                onset_index, onset_stamp = pending.pop(true_id)
                events.append({'id': true_id, 'onset_stamp': onset_stamp, 'detected': True,
                               'latency_scans': index - onset_index,
                               'latency_s': float(truth.stamp - onset_stamp)})
    for true_id, (_, onset_stamp) in pending.items():
        events.append({'id': true_id, 'onset_stamp': onset_stamp, 'detected': False})
    detected_events = [event for event in events if event['detected']]
    scans = [event['latency_scans'] for event in detected_events]
    seconds = [event['latency_s'] for event in detected_events]
    return {
        'gate_m': gate, 'onsets': len(events), 'detected_onsets': len(detected_events),
        'mean_scans': float(np.mean(scans)) if scans else None,
        'median_scans': float(np.median(scans)) if scans else None,
        'max_scans': int(max(scans)) if scans else None,
        'mean_s': float(np.mean(seconds)) if seconds else None,
        'median_s': float(np.median(seconds)) if seconds else None,
        'max_s': float(max(seconds)) if seconds else None,
        'events': events,
    }


def stop_latencies(pairs, gate=DEFAULT_GATES[0], limit=0.3):
    """For every stop of a true object (a scan in which it is seen still after it was seen moving),
    the seconds until no MOVING detection lies within `gate` of it any more: how long a walker who
    stopped stays MOVING. A stop followed by a new motion before that is not counted (censored);
    `after_limit` counts the stops still MOVING `limit` s after them."""
    was_moving, stopped_at, events = {}, {}, []
    for detected, truth in pairs:
        moving_detections = detected.positions[detected.moving]
        for t, true_id in enumerate(truth.ids):
            true_id = int(true_id)
            if not truth.visible[t]:
                continue
            if truth.moving[t]:
                stopped_at.pop(true_id, None)  # set off again before the reports ended: censored
                was_moving[true_id] = True
                continue
            if was_moving.pop(true_id, False):
                stopped_at[true_id] = truth.stamp
            if true_id not in stopped_at:
                continue
            near = len(moving_detections) > 0 and np.min(
                np.hypot(*(moving_detections - truth.positions[t]).T)) <= gate
            if not near:
                events.append(float(truth.stamp - stopped_at.pop(true_id)))
    return {'gate_m': gate, 'limit_s': limit, 'stops': len(events),
            'median_s': float(np.median(events)) if events else None,
            'max_s': float(max(events)) if events else None,
            'after_limit': sum(latency > limit for latency in events), 'latencies_s': events}


def moving_coverage(pairs, gate=DEFAULT_GATES[0], settle=0.5):
    """How well a motion stays reported once the detector had `settle` s to see it: over the scans
    in which a true object moves, is visible, and its motion started (``MotionStarts``) at least
    `settle` s ago, the fraction in which a MOVING detection matches it."""
    starts = MotionStarts()
    covered = total = 0
    for detected, truth in pairs:
        matched = {t for _, t in match_moving(detected, truth, gate)[0]}
        starts.update(truth)
        for t, true_id in enumerate(truth.ids):
            since = starts.since(true_id)
            if truth.moving[t] and truth.visible[t] and since is not None and truth.stamp - since >= settle:
                total += 1
                covered += t in matched
    return {'gate_m': gate, 'settle_s': settle, 'scans': total, 'covered_scans': covered,
            'coverage': _ratio(covered, total)}


def false_moving_in_static_scenes(pairs, settle=0.5):
    """MOVING detections per 1000 scans over the scans in which no true object moves, nor moved in
    the last `settle` s: a detector needs that long to see a stop, as it does to see a start (in a
    static scene, every scan)."""
    static_scans, last_motion = [], None
    for detected, truth in pairs:
        if truth.moving.any():
            last_motion = truth.stamp
        elif last_motion is None or truth.stamp - last_motion >= settle:
            static_scans.append(detected)
    false_moving = int(sum(int(detected.moving.sum()) for detected in static_scans))
    return {'settle_s': settle, 'static_scans': len(static_scans), 'false_moving': false_moving,
            'per_1000_scans': 1000.0 * false_moving / len(static_scans) if static_scans else None}


def velocity_rmse(pairs, gate=DEFAULT_GATES[0]):
    """RMSE (m/s) of the velocity of MOVING detections matched to moving objects."""
    squared = []
    for detected, truth in pairs:
        if detected.velocities is None or truth.velocities is None:
            continue
        for d, t in match_moving(detected, truth, gate)[0]:
            squared.append(float(np.sum((detected.velocities[d] - truth.velocities[t]) ** 2)))
    return {'gate_m': gate, 'matches': len(squared),
            'rmse_m_per_s': float(np.sqrt(np.mean(squared))) if squared else None}


def precision_recall_curve(pairs, thresholds, gate=DEFAULT_GATES[0]):
    """Precision and recall when MOVING means 'decided and displacement above t', for each t (m)."""
    return [dict(precision_recall(pairs, gate, threshold), threshold_m=float(threshold))
            for threshold in thresholds]


def errors_by_state(pairs, gate=DEFAULT_GATES[0]):
    """Why the detector erred, where its detections carry their states and reasons: each moving
    object missed by what the detector reported nearest to it within ``gate`` ((state, reason),
    'moving elsewhere' for a MOVING report matched to another object, or 'nothing'), and each false
    MOVING report by its reason. Returns {'gate_m', 'missed': {key: count}, 'false_moving':
    {reason: count}}, keys as in the message (None where the run has no states)."""
    if not pairs or any(detected.states is None for detected, _ in pairs):
        return None
    missed, false_moving = {}, {}
    for detected, truth in pairs:
        _, false_alarms, missed_truth = match_moving(detected, truth, gate)
        for d in false_alarms:
            reason = int(detected.reasons[d])
            false_moving[reason] = false_moving.get(reason, 0) + 1
        if not missed_truth:
            continue
        if not len(detected):
            missed['nothing'] = missed.get('nothing', 0) + len(missed_truth)
            continue
        distances = distance_matrix(truth.positions[missed_truth], detected.positions)
        for nearest, distance in zip(distances.argmin(axis=1), distances.min(axis=1)):
            if distance > gate:
                key = 'nothing'
            elif detected.moving[nearest]:
                key = 'moving elsewhere'
            else:
                key = (int(detected.states[nearest]), int(detected.reasons[nearest]))
            missed[key] = missed.get(key, 0) + 1
    return {'gate_m': gate, 'missed': missed, 'false_moving': false_moving}


def labelled_errors(errors, label):
    """``errors_by_state`` for people and JSON: {'gate_m', 'missed': [{'what', 'count'}],
    'false_moving': [{'reason', 'count'}]}, most frequent first; ``label(state, reason)`` names a
    (state, reason) key."""
    def ordered(counts, name, describe):
        rows = [{name: describe(key), 'count': count} for key, count in counts.items()]
        return sorted(rows, key=lambda row: (-row['count'], row[name]))
    return {'gate_m': errors['gate_m'],
            'missed': ordered(errors['missed'], 'what', lambda key: key if isinstance(key, str) else label(*key)),
            'false_moving': ordered(errors['false_moving'], 'reason', lambda reason: label(MOVING_STATE, reason))}


def evaluate_detection(pairs, gates=DEFAULT_GATES, mot_gate=DEFAULT_MOT_GATE, thresholds=None):
    """Every detection statistic in one dict."""
    result = {
        'scans': len(pairs),
        'precision_recall': [precision_recall(pairs, gate) for gate in gates],
        'clear_mot': clear_mot(pairs, mot_gate),
        'latency': onset_latencies(pairs, gates[0]),
        'stop_latency': stop_latencies(pairs, gates[0]),
        'coverage': moving_coverage(pairs, gates[0]),
        'static_scenes': false_moving_in_static_scenes(pairs),
        'velocity': velocity_rmse(pairs, gates[0]),
    }
    errors = errors_by_state(pairs, gates[0])
    if errors is not None:
        result['errors'] = errors
    if thresholds is not None and all(detected.score is not None for detected, _ in pairs):
        result['precision_recall_curve'] = precision_recall_curve(pairs, thresholds, gates[0])
    return result


def moving_reports_on_static_things(pairs, clearance, settle):
    """Per scan, (MOVING detections farther than `clearance` (m) from every object that moves at
    some time of the run: structure reported as moving; MOVING detections within `clearance` of
    such an object while it has stood still for at least `settle` s and farther than `clearance`
    from every object moving now: a person reported moving after they stopped). Several MOVING
    reports near one moving object (a person's leg reported on its own beside the person) are
    not counted here, as the one-to-one matching counts them."""
    movers = {int(i) for _, truth in pairs for i, moving in zip(truth.ids, truth.moving) if moving}
    still_since = {}
    structure, standing = [], []
    for detected, truth in pairs:
        is_mover = np.array([int(i) in movers for i in truth.ids], dtype=bool)
        for true_id, moving in zip(truth.ids[is_mover], truth.moving[is_mover]):
            if moving:
                still_since.pop(int(true_id), None)
            else:
                still_since.setdefault(int(true_id), truth.stamp)
        moving = detected.positions[detected.moving]
        if len(moving) == 0:
            structure.append(0)
            standing.append(0)
            continue
        distances = (distance_matrix(moving, truth.positions[is_mover]) if is_mover.any()
                     else np.full((len(moving), 0), np.inf))
        near_mover = distances.min(axis=1, initial=np.inf) <= clearance
        structure.append(int((~near_mover).sum()))
        mover_ids = truth.ids[is_mover]
        moving_now = truth.moving[is_mover]
        stood = np.array([not m and truth.stamp - still_since.get(int(i), truth.stamp) >= settle
                          for i, m in zip(mover_ids, moving_now)], dtype=bool)
        near_moving_now = (distances[:, moving_now] <= clearance).any(axis=1)
        near_stood = (distances[:, stood] <= clearance).any(axis=1)
        standing.append(int((near_stood & ~near_moving_now).sum()))
    return np.array(structure), np.array(standing)
