"""Ground truth made from a moving robot's scans and reference poses: foreground in the free space
of the map, on scans cast here (a corridor, a person crossing it, a part of the robot in view)
and on the real figure-eight recording (nobody meant to be in it)."""
import os
import pathlib

import numpy as np
import pytest

from laser_moving_obstacles.evaluation.free_space_truth import moving_robot_truth
from laser_moving_obstacles.evaluation.laser_scans import read_scans
from laser_moving_obstacles.evaluation.reference_poses import scan_poses
from laser_moving_obstacles.evaluation.sensor_frame import sensor_to_world
from synthetic_scans import LEG_RADIUS, scan_ranges, series, walking_person

REPO = pathlib.Path(__file__).resolve().parents[3]
DATA = pathlib.Path(os.environ.get('LMO_SHARED', REPO.parent / 'shared')) / 'data' / 'real'
FIGURE8_BAG = DATA / 'sick_figure8_malaga_with_reference.bag'
CORRIDOR = np.array([[-1.0, 2.0, 8.5, 2.0], [-1.0, -2.0, 8.5, -2.0], [8.5, -2.0, 8.5, 2.0],
                     [4.0, 2.0, 4.0, 1.6], [4.0, 1.6, 4.6, 1.6]])    # and a pillar by the left wall
SCANS = 60


def corridor_scans(person, robot_part=True):
    """The robot drives along the corridor (7.5 m deep from its start) at 0.5 m/s, 5 deg off its axis; ``person`` as
    of walking_person; a post of the robot 0.25 m to the sensor's right when robot_part."""
    poses = [(0.05 * i, 0.02 * i - 0.5, np.radians(5.0)) for i in range(SCANS)]
    rng = np.random.default_rng(2)
    rows = []
    for index, pose in enumerate(poses):
        circles = list(person[index][1]) if person else []
        if robot_part:
            circles.append((*sensor_to_world([[0.05, -0.25]], pose)[0], 0.03))
        rows.append(scan_ranges(circles, pose=pose, segments=CORRIDOR, rng=rng))
    return series(rows), poses


def test_a_person_crossing_the_corridor_is_the_only_moving_truth():
    person = walking_person(SCANS, 20, (6.0, -1.4), (0.0, 0.7))
    scans, poses = corridor_scans(person)
    truth, grid = moving_robot_truth(scans, poses)
    moving = [row for row in truth.rows if row[4] == 1 and row[5] > 0]
    assert len(moving) > 25
    assert len({row[1] for row in moving}) == 1
    for index, _, x, y, _, _ in moving:
        in_map = sensor_to_world([[x, y]], poses[index])[0]
        assert np.linalg.norm(in_map - person[index][0]) < 0.15
    # Nothing on the walls, the pillar or the robot's own post.
    assert {row[1] for row in truth.rows} == {row[1] for row in moving}


def test_a_corridor_without_people_gives_no_truth_object():
    scans, poses = corridor_scans(None)
    truth, _ = moving_robot_truth(scans, poses)
    assert truth.rows == []
    assert len(truth.stamps) == SCANS


@pytest.mark.skipif(not FIGURE8_BAG.exists(), reason='real recording not found: %s' % FIGURE8_BAG)
def test_the_figure_eight_recording_has_few_truth_objects():
    """No people are meant to be in it: the truth is nearly empty. (It finds one walker, seen in
    7 keyframes, and clutter on see-through furniture.)"""
    scans = read_scans(FIGURE8_BAG, '/scan')
    indices, poses, notes = scan_poses(FIGURE8_BAG, scans, '/reference_pose')
    assert len(indices) == 342 and 'mounted at (0.095 m' in notes[0]
    truth, _ = moving_robot_truth(scans.subset(indices), poses)
    counts = truth.summary()
    assert counts['moving_object_scans'] <= 0.05 * counts['scans']
    assert counts['object_scans'] <= 0.5 * counts['scans']
