"""Ground truth made from a still robot's scans: background per beam, people found, legs merged,
people kept apart, tracks and their moving flags, on scans cast here and on the real recording."""
import collections
import os
import pathlib

import numpy as np
import pytest

from laser_moving_obstacles.evaluation.background_truth import (BackgroundParameters, beam_background,
                                                                 foreground_mask, static_robot_truth)
from laser_moving_obstacles.evaluation.laser_scans import read_scans
from laser_moving_obstacles.evaluation.matching import gated_assignment
from laser_moving_obstacles.evaluation.person_clusters import person_clusters
from laser_moving_obstacles.evaluation.truth_tracks import TrackParameters, hysteresis
from synthetic_scans import PERIOD, legs, scan_ranges, series, walking_person

REPO = pathlib.Path(__file__).resolve().parents[3]
DATA = pathlib.Path(os.environ.get('LMO_SHARED', REPO.parent / 'shared')) / 'data' / 'real'
PEOPLE_BAG = DATA / 'people_walking_static_robot_leg_tracker_demo.bag'


def scans_of(people_per_scan, seed=3, **kwargs):
    """A ScanSeries of the room with, per scan, the leg circles of every person."""
    rng = np.random.default_rng(seed)
    return series([scan_ranges([c for person in people for c in person], rng=rng, **kwargs)
                   for people in people_per_scan])


def rows_by_id(truth):
    by_id = collections.defaultdict(list)
    for row in truth.rows:
        by_id[row[1]].append(row)
    return by_id


def test_the_background_is_the_range_seen_most_of_the_time():
    person = walking_person(40, 0, (2.0, -3.0), (0.0, 1.5))
    scans = scans_of([[legs_] for _, legs_ in person])
    background = beam_background(scans.ranges, BackgroundParameters.window)
    empty = scan_ranges([], noise=0.0)
    seen = np.isfinite(empty)
    assert np.abs(background[seen] - empty[seen]).max() < 0.02
    assert np.isposinf(background[~seen]).all()
    # A person crossing is foreground only where they are: nowhere in an empty scan.
    assert not foreground_mask(empty[None, :], background, BackgroundParameters()).any()


def test_a_person_who_stands_then_walks_is_one_track_moving_only_once_walking():
    person = walking_person(40, 15, (2.5, -1.5), (0.0, 1.0))
    truth, _ = static_robot_truth(scans_of([[legs_] for _, legs_ in person]))
    (only, rows), = rows_by_id(truth).items()
    assert len(rows) == 40 and all(beams > 0 for *_, beams in rows)
    for index, _, x, y, moving, _ in rows:
        assert np.hypot(x - person[index][0][0], y - person[index][0][1]) < 0.1
        walking_for = (index - 15) * PERIOD
        if walking_for <= -0.4:
            assert moving == 0, index
        elif walking_for >= 0.3:
            assert moving == 1, index


def test_a_person_walking_from_the_first_to_the_last_scan_moves_in_both():
    person = walking_person(20, 0, (2.0, -1.0), (0.8, 0.8))
    truth, _ = static_robot_truth(scans_of([[legs_] for _, legs_ in person]))
    (_, rows), = rows_by_id(truth).items()
    assert rows[0][0] == 0 and rows[-1][0] == 19
    assert all(moving == 1 for *_, moving, _ in rows)


@pytest.mark.parametrize('separation', [0.8, 0.9, 1.0])
@pytest.mark.parametrize('legs_offset', [(0.3, 0.0), (0.0, 0.3)], ids=['legs in a line', 'legs abreast'])
def test_two_people_walking_side_by_side_stay_two(separation, legs_offset):
    # Legs in a line: a leg of one is 0.3 m nearer the other person; legs abreast (strides along
    # the way walked): the legs of the two are 0.85-1.04 m apart at most. They keep off the
    # bearing where one would hide the other from the scanner.
    first = walking_person(25, 0, (2.5, -3.4), (0.0, 1.0))
    second = walking_person(25, 0, (2.5 + separation, -3.4), (0.0, 1.0))
    people = [[legs(a, legs_offset), legs(b, legs_offset)] for (a, _), (b, _) in zip(first, second)]
    truth, _ = static_robot_truth(scans_of(people))
    assert all(len(frame.centres) == 2 for frame in truth.frames)
    assert len(truth.tracks) == 2


@pytest.mark.parametrize('stride', [0.1, 0.3, 0.6])
def test_the_two_legs_of_a_person_are_one_person(stride):
    ranges = scan_ranges(legs((2.0, 0.5), (0.6 * stride, 0.8 * stride)), noise=0.0)
    scans = series([ranges])
    background = scan_ranges([], noise=0.0)
    points = scans.points(0)[foreground_mask(scans.ranges, background, BackgroundParameters())[0]]
    clusters = person_clusters(points)
    assert len(clusters) == 1
    assert np.linalg.norm(clusters[0].centre - (2.0, 0.5)) < 0.1


def test_a_beam_at_a_depth_edge_that_sometimes_hits_the_near_side_is_not_foreground():
    # Beams 0-9 see a box at 2 m, beams 10-19 a wall at 4 m; beam 10 hits the box's edge in 30 %
    # of the scans (angular jitter), so its own background is the wall.
    ranges = np.tile(np.r_[np.full(10, 2.0), np.full(10, 4.0)], (50, 1))
    ranges[::3, 10] = 2.0
    background = beam_background(ranges, BackgroundParameters.window)
    assert background[10] == pytest.approx(4.0)
    assert not foreground_mask(ranges, background, BackgroundParameters()).any()
    assert foreground_mask(ranges, background, BackgroundParameters(neighbour_beams=0))[:, 10].sum() == 17


def test_nan_beams_are_never_foreground_and_do_not_break_a_track():
    person = walking_person(30, 0, (2.5, -1.5), (0.0, 1.0))
    scans = scans_of([[legs_] for _, legs_ in person])
    rng = np.random.default_rng(5)
    scans.ranges[rng.random(scans.ranges.shape) < 0.05] = np.nan
    scans.ranges[:, 100:110] = np.nan          # a dead sector
    truth, background = static_robot_truth(scans)
    assert np.isnan(background[100:110]).all()
    assert not truth.foreground[np.isnan(scans.ranges)].any()
    moving_ids = {row[1] for row in truth.rows if row[4] == 1 and row[5] > 0}
    assert len(moving_ids) == 1


def test_scans_from_a_moving_robot_are_refused():
    scans = scans_of([[]] * 30)
    moved = series([scan_ranges([], pose=(0.1 * i, 0.5 * np.sin(i), 0.05 * i)) for i in range(30)])
    static_robot_truth(scans)
    with pytest.raises(ValueError, match='the robot moves'):
        static_robot_truth(moved)


def test_the_moving_flag_has_hysteresis_and_fills_unknown_speeds():
    parameters = TrackParameters(moving_speed=0.3, still_speed=0.15)
    speeds = np.array([np.nan, 0.1, 0.35, 0.2, 0.16, 0.1, np.nan, 0.25, 0.31])
    assert hysteresis(speeds, parameters).tolist() == [0, 0, 1, 1, 1, 0, 0, 0, 1]
    assert hysteresis(np.full(3, np.nan), parameters).tolist() == [-1, -1, -1]


def test_gated_assignment_takes_one_gate_per_true_object():
    detected = np.array([[0.0, 0.0], [5.0, 0.0]])
    true = np.array([[0.3, 0.0], [5.6, 0.0]])
    assert gated_assignment(detected, true, np.array([0.5, 0.5])) == [(0, 0)]
    assert sorted(gated_assignment(detected, true, np.array([0.5, 0.7]))) == [(0, 0), (1, 1)]


@pytest.mark.skipif(not PEOPLE_BAG.exists(), reason='real recording not found: %s' % PEOPLE_BAG)
def test_the_people_of_the_real_static_recording():
    """Three people walk in a 2.5 x 6 m area 0.6-3.6 m in front of the scanner: they are found as
    moving in nearly every scan, never as more than three moving objects (their legs merged), and
    rarely with a fourth object (a flicker at the area's edge, or a blob left out of a person)."""
    scans = read_scans(PEOPLE_BAG, '/scan')
    truth, background = static_robot_truth(scans)
    counts = truth.summary()
    assert counts['scans'] == 1265
    assert counts['scans_with_moving_object'] > 0.85 * 1265
    seen = [row for row in truth.rows if row[5] > 0]
    in_area = collections.Counter(row[0] for row in seen if 0.4 < row[2] < 4.0 and abs(row[3]) < 3.4)
    assert sum(1 for n in in_area.values() if n > 3) <= 0.01 * 1265
    assert max(collections.Counter(row[0] for row in seen if row[4]).values()) <= 3
    assert sum(1 for n in in_area.values() if n >= 2) > 0.9 * 1265
    # Nothing moving on the walls: moving truth lies well in front of the background.
    angles = scans.angle_min + scans.angle_increment * np.arange(len(background))
    for index, _, x, y, moving, beams in seen:
        if moving:
            beam = int(np.argmin(np.abs(angles - np.arctan2(y, x))))
            assert np.hypot(x, y) < background[beam] - 0.2
