"""Detection statistics on hand-made scans with known answers."""
import numpy as np
import pytest

from laser_moving_obstacles.evaluation.detection import (
    MotionStarts, clear_mot, errors_by_state, evaluate_detection, false_moving_in_static_scenes, labelled_errors,
    moving_coverage, onset_latencies, precision_recall,
    precision_recall_curve, stop_latencies, velocity_rmse)
from laser_moving_obstacles.evaluation.matching import gated_assignment
from laser_moving_obstacles.evaluation.objects import ScanObjects, pair_scans


def scan(stamp, ids, positions, moving, **extra):
    return ScanObjects(stamp, ids, positions, moving, **extra)


def test_hungarian_matching_respects_the_gate_and_minimises_total_distance():
    detected = np.array([[0.0, 0.0], [1.0, 0.0], [5.0, 5.0]])
    true = np.array([[0.9, 0.0], [0.2, 0.0]])
    assert sorted(gated_assignment(detected, true, 0.5)) == [(0, 1), (1, 0)]
    assert gated_assignment(detected, np.array([[3.0, 3.0]]), 0.5) == []


def test_known_false_positives_and_misses_give_exact_precision_and_recall():
    truth = [scan(t, [1, 2], [[2.0, 0.0], [0.0, 3.0]], [True, True]) for t in range(10)]
    detections = []
    for t in range(10):
        positions, moving = [[2.1, 0.0]], [True]           # object 1 found at 0.1 m every scan
        if t < 4:
            positions.append([0.0, 3.4]); moving.append(True)   # object 2 found at 0.4 m in 4 scans
        if t % 5 == 0:
            positions.append([-4.0, 0.0]); moving.append(True)  # a false MOVING object, twice
        positions.append([1.0, 1.0]); moving.append(False)      # a static object: never counted
        detections.append(scan(t, list(range(len(moving))), positions, moving))
    pairs = list(zip(detections, truth))
    loose = precision_recall(pairs, 0.5)
    assert (loose['true_positives'], loose['false_positives'], loose['false_negatives']) == (14, 2, 6)
    assert loose['precision'] == pytest.approx(14 / 16)
    assert loose['recall'] == pytest.approx(14 / 20)
    assert loose['f1'] == pytest.approx(2 * (14 / 16) * (14 / 20) / (14 / 16 + 14 / 20))
    assert loose['on_moving_objects'] == 0 and loose['report_precision'] == pytest.approx(14 / 16)
    tight = precision_recall(pairs, 0.3)            # the 0.4 m detections no longer count
    assert (tight['true_positives'], tight['false_positives'], tight['false_negatives']) == (10, 6, 10)
    assert tight['on_moving_objects'] == 0          # 0.4 m from object 2: outside this gate too


def test_a_second_report_of_one_moving_object_is_a_false_positive_but_lies_on_it():
    # One walking person, reported as two MOVING legs 0.15 m either side, and a MOVING report 3 m away.
    truth = [scan(t, [1], [[2.0, 0.0]], [True]) for t in range(4)]
    detected = [scan(t, [5, 6, 7], [[2.0, 0.15], [2.0, -0.15], [-1.0, 0.0]], [True, True, True]) for t in range(4)]
    result = precision_recall(list(zip(detected, truth)), 0.5)
    assert (result['true_positives'], result['false_positives'], result['false_negatives']) == (4, 8, 0)
    assert result['precision'] == pytest.approx(1 / 3)
    assert result['on_moving_objects'] == 4
    assert result['report_precision'] == pytest.approx(2 / 3)
    tight = precision_recall(list(zip(detected, truth)), 0.1)   # the legs are 0.15 m from the person
    assert (tight['true_positives'], tight['on_moving_objects'], tight['report_precision']) == (0, 0, 0.0)


def test_moving_detections_near_hidden_moving_objects_are_not_false_alarms():
    truth = scan(0.0, [1], [[2.0, 0.0]], [True], visible=[False])
    detected = scan(0.0, [7], [[2.1, 0.0]], [True])
    result = precision_recall([(detected, truth)], 0.5)
    assert (result['true_positives'], result['false_positives'], result['false_negatives']) == (0, 0, 0)


def test_an_id_swap_counts_as_one_switch_per_object_and_lowers_mota():
    pairs = []
    for t in range(6):
        ids = [10, 20] if t < 3 else [20, 10]                  # the tracker swaps ids at scan 3
        truth = scan(t, [1, 2], [[1.0, 0.0], [1.0, 2.0]], [True, True])
        detected = scan(t, ids, [[1.05, 0.0], [1.0, 2.05]], [True, True])
        pairs.append((detected, truth))
    result = clear_mot(pairs, 0.75)
    assert result['id_switches'] == 2
    assert result['misses'] == 0 and result['false_positives'] == 0
    assert result['mota'] == pytest.approx(1.0 - 2 / 12)
    assert result['motp_m'] == pytest.approx(0.05)


def test_a_stable_track_has_no_switch_and_perfect_mota():
    pairs = [(scan(t, [4], [[t * 0.1, 0.0]], [True]), scan(t, [1], [[t * 0.1, 0.0]], [True]))
             for t in range(5)]
    result = clear_mot(pairs)
    assert (result['id_switches'], result['mota'], result['motp_m']) == (0, 1.0, 0.0)


def test_latency_from_motion_onset_to_first_moving_is_measured_exactly():
    period = 0.025
    pairs = []
    for index in range(20):
        stamp = 100.0 + period * index
        truth = scan(stamp, [1], [[3.0, 0.0]], [index >= 5])      # starts moving at scan 5
        detected = scan(stamp, [9], [[3.1, 0.0]], [index >= 12])  # reported MOVING at scan 12
        pairs.append((detected, truth))
    result = onset_latencies(pairs)
    assert (result['onsets'], result['detected_onsets']) == (1, 1)
    assert result['events'][0]['latency_scans'] == 7
    assert result['mean_s'] == pytest.approx(7 * period, abs=1e-9)


def test_a_motion_never_reported_is_a_missed_onset():
    pairs = [(scan(t, [], [], []), scan(t, [1], [[1.0, 1.0]], [2 <= t < 6])) for t in range(8)]
    result = onset_latencies(pairs)
    assert (result['onsets'], result['detected_onsets'], result['mean_s']) == (1, 0, None)


def walk(period, moving, visible, reported):
    """Scan pairs of one object at 2 m, moving/visible/reported MOVING per scan as given."""
    pairs = []
    for index, (is_moving, is_visible, is_reported) in enumerate(zip(moving, visible, reported)):
        stamp = 10.0 + period * index
        truth = scan(stamp, [1], [[2.0, 0.0]], [is_moving], visible=[is_visible])
        pairs.append((scan(stamp, [7], [[2.05, 0.0]], [is_reported]), truth))
    return pairs


def test_a_motion_that_starts_while_hidden_starts_when_it_is_seen():
    #          scan: 0  1  2  3  4  5  6  7  8  9
    moving = [False, False, True, True, True, True, True, True, True, True]
    visible = [True, False, False, False, True, True, False, True, True, True]
    starts = MotionStarts()
    started = [starts.update(truth) for _, truth in walk(0.1, moving, visible, [False] * 10)]
    # Starts at scan 4, when first seen moving; hidden again at 6 while moving: no new start.
    assert [sorted(s) for s in started] == [[], [], [], [], [1], [], [], [], [], []]
    assert starts.since(1) == pytest.approx(10.4)
    assert onset_latencies(walk(0.1, moving, visible, [False] * 8 + [True] * 2))['events'][0]['latency_s'] \
        == pytest.approx(0.4)


def test_how_long_a_walker_who_stopped_stays_moving_is_measured_from_the_stop():
    #            scan: 0     1     2     3      4      5      6      7      8      9
    moving = [True, True, True, False, False, False, False, False, False, False]
    reported = [True, True, True, True, True, True, True, False, False, True]
    result = stop_latencies(walk(0.1, moving, [True] * 10, reported), limit=0.3)
    # Stopped at scan 3, MOVING up to scan 6, no more at 7: 0.4 s; a later report is not a stop.
    assert result['stops'] == 1 and result['latencies_s'] == [pytest.approx(0.4)]
    assert result['after_limit'] == 1
    assert stop_latencies(walk(0.1, moving, [True] * 10, reported), limit=0.5)['after_limit'] == 0


def test_a_stop_seen_only_later_or_ended_by_a_new_motion_is_not_a_stop_latency():
    # Hidden while it stopped (scans 2-3), seen still at 4 and no longer MOVING: a stop of 0 s.
    hidden_stop = stop_latencies(walk(0.1, [True, True, False, False, False], [True, True, False, False, True],
                                      [True, True, False, False, False]))
    assert hidden_stop['latencies_s'] == [pytest.approx(0.0)]
    # Sets off again while still reported MOVING: censored, no stop counted.
    restarted = stop_latencies(walk(0.1, [True, False, False, True, True], [True] * 5, [True] * 5))
    assert restarted['stops'] == 0 and restarted['median_s'] is None


def test_coverage_counts_the_scans_after_the_settling_time_since_the_motion_was_seen():
    moving = [False] * 2 + [True] * 18
    visible = [True] * 2 + [False] * 4 + [True] * 14   # seen moving from scan 6 (10.6 s)
    reported = [False] * 10 + [True, False] * 5         # MOVING on every other scan from 10
    result = moving_coverage(walk(0.1, moving, visible, reported), settle=0.5)
    # Counted: visible, moving, 0.5 s or more after 10.6 s: scans 11-19; reported at 12, 14, 16, 18.
    assert (result['scans'], result['covered_scans']) == (9, 4)
    assert result['coverage'] == pytest.approx(4 / 9)
    assert moving_coverage(walk(0.1, moving, [True] * 20, [False] * 20))['scans'] == 13


def test_false_moving_per_1000_scans_counts_only_static_scenes():
    pairs = []
    for t in range(200):
        moving_truth = t >= 150
        truth = scan(t, [1], [[1.0, 0.0]], [moving_truth])
        false_alarm = t in (10, 20, 30)                         # 3 in the 150 static scans
        detected = scan(t, [5], [[4.0, 0.0]], [false_alarm or moving_truth])
        pairs.append((detected, truth))
    result = false_moving_in_static_scenes(pairs)
    assert (result['static_scans'], result['false_moving']) == (150, 3)
    assert result['per_1000_scans'] == pytest.approx(20.0)


def test_false_moving_leaves_out_the_settling_time_after_a_stop():
    # 0.1 s scans: the object moves in scans 0-49 and stands from scan 50 (5.0 s). The detector
    # still reports it MOVING in scans 50-53, and falsely in scan 80.
    pairs = []
    for t in range(100):
        truth = scan(t * 0.1, [1], [[1.0, 0.0]], [t < 50])
        detected = scan(t * 0.1, [1], [[1.0, 0.0]], [t < 54 or t == 80])
        pairs.append((detected, truth))
    result = false_moving_in_static_scenes(pairs, settle=0.5)
    # Counted from 0.5 s after the last moving scan (4.9 s): scans 54-99.
    assert (result['static_scans'], result['false_moving']) == (46, 1)
    without_settling = false_moving_in_static_scenes(pairs, settle=0.0)
    assert (without_settling['static_scans'], without_settling['false_moving']) == (50, 5)


def test_velocity_rmse_of_matched_moving_objects():
    pairs = [(scan(t, [1], [[1.0, 0.0]], [True], velocities=[[1.0, 0.3]]),
              scan(t, [1], [[1.0, 0.0]], [True], velocities=[[1.0, -0.1]])) for t in range(4)]
    assert velocity_rmse(pairs)['rmse_m_per_s'] == pytest.approx(0.4)


def test_precision_recall_curve_over_the_moving_threshold():
    truth = scan(0.0, [1, 2], [[1.0, 0.0], [3.0, 0.0]], [True, False])
    detected = scan(0.0, [1, 2], [[1.0, 0.0], [3.0, 0.0]], [True, False], score=[0.5, 0.15])
    curve = precision_recall_curve([(detected, truth)], [0.1, 0.2, 0.6])
    assert [(point['precision'], point['recall']) for point in curve] == [(0.5, 1.0), (1.0, 1.0), (None, 0.0)]
    everything = evaluate_detection([(detected, truth)], thresholds=[0.1, 0.2])
    assert everything['precision_recall'][0]['precision'] == 1.0
    assert len(everything['precision_recall_curve']) == 2


def test_scans_are_paired_by_stamp_within_tolerance():
    detections = [scan(t, [], [], []) for t in (0.0, 0.1, 0.5)]
    truth = [scan(t, [], [], []) for t in (0.001, 0.1005)]
    pairs = pair_scans(detections, truth, 0.005)
    assert [(a.stamp, b.stamp) for a, b in pairs] == [(0.0, 0.001), (0.1, 0.1005)]


def test_every_miss_is_told_by_what_was_reported_nearest_and_every_false_report_by_its_reason():
    STATIC, UNKNOWN, MOVING = 1, 0, 2
    DISPLACEMENT, TOO_YOUNG, PARTS, FREE_SPACE_ENTRY = 1, 0, 5, 2
    truth = [scan(t, [1, 2, 3], [[2.0, 0.0], [0.0, 3.0], [-3.0, 0.0]], [True, True, True]) for t in range(4)]
    detections = []
    for t in range(4):
        # Object 1 found; object 2 reported STATIC (displacement) 0.2 m away; object 3 UNKNOWN in
        # the first two scans and unseen after; a false MOVING report (parts) in every scan, one more
        # (free space entry) in the last.
        positions = [[2.1, 0.0], [0.0, 3.2], [5.0, 5.0]]
        moving, states, reasons = [True, False, True], [MOVING, STATIC, MOVING], [DISPLACEMENT, DISPLACEMENT, PARTS]
        if t < 2:
            positions.append([-3.1, 0.0]); moving.append(False); states.append(UNKNOWN); reasons.append(TOO_YOUNG)
        if t == 3:
            positions.append([6.0, 6.0]); moving.append(True); states.append(MOVING); reasons.append(FREE_SPACE_ENTRY)
        detections.append(scan(t, list(range(len(moving))), positions, moving, states=states, reasons=reasons))
    errors = errors_by_state(list(zip(detections, truth)), 0.5)
    assert errors['missed'] == {(STATIC, DISPLACEMENT): 4, (UNKNOWN, TOO_YOUNG): 2, 'nothing': 2}
    assert errors['false_moving'] == {PARTS: 4, FREE_SPACE_ENTRY: 1}
    named = labelled_errors(errors, lambda state, reason: '%d/%d' % (state, reason))
    assert named['missed'] == [{'what': '1/1', 'count': 4}, {'what': '0/0', 'count': 2}, {'what': 'nothing', 'count': 2}]
    assert named['false_moving'] == [{'reason': '2/5', 'count': 4}, {'reason': '2/2', 'count': 1}]
    # Ground truth read as detections (no states) tells nothing of the sort.
    assert errors_by_state([(truth[0], truth[0])], 0.5) is None
    assert 'errors' not in evaluate_detection([(truth[0], truth[0])])
