"""Pieces of the reproduction with known answers: attributing outlines to the world's objects, the
chord error of a circle, the comparison with the paper's Table 2, process_bag's speed line, the
detection summary and the per-step displacements."""
import math

import numpy as np
import pytest

from laser_moving_obstacles.evaluation.detection import evaluate_detection
from laser_moving_obstacles.evaluation.objects import ScanObjects
from laser_moving_obstacles.evaluation.report import number
from laser_moving_obstacles.evaluation.sensor_frame import sensor_to_world, world_to_sensor
from laser_moving_obstacles.experiments.detection_summary import detection_summary
from laser_moving_obstacles.experiments.object_matching import distance_to_circles, distance_to_segments, true_object_of
from laser_moving_obstacles.experiments.pipeline_runs import ProcessBagError, find_process_bag, parse_speed_line
from laser_moving_obstacles.experiments.run_series import step_displacements
from laser_moving_obstacles.experiments.table2 import PAPER_TABLE2_MM, circle_chord_rmse, compare_with_paper
from laser_moving_obstacles.experiments.table2_explanation import explain_object, verdict
from laser_moving_obstacles.sim.world_file import load_world


def test_distances_to_segments_and_circles():
    segments = np.array([[0.0, 0.0, 2.0, 0.0]])
    points = np.array([[1.0, 0.5], [3.0, 0.0], [-1.0, -1.0]])
    assert distance_to_segments(points, segments) == pytest.approx([0.5, 1.0, math.sqrt(2.0)], abs=1e-12)
    circles = np.array([[5.0, 5.0, 1.0]])
    assert distance_to_circles(np.array([[5.0, 7.0], [5.0, 5.5]]), circles) == pytest.approx([1.0, 0.5], abs=1e-12)


def test_frames_round_trip():
    pose = (1.0, -2.0, 0.7)
    points = np.array([[0.3, 0.4], [-2.0, 5.0]])
    assert sensor_to_world(world_to_sensor(points, pose), pose) == pytest.approx(points, abs=1e-12)
    assert world_to_sensor(np.array([[1.0, -1.0]]), (1.0, -2.0, math.pi / 2)) == pytest.approx(np.array([[1.0, 0.0]]), abs=1e-12)


def test_outlines_are_attributed_to_the_table2_objects():
    world = load_world('table2_ten_objects')
    objects = {o.id: o for o in world.static_objects}
    wall = objects[1]
    on_wall = np.array([[3.0, -3.0], [3.005, -2.0], [2.995, -1.5]])
    assert true_object_of(on_wall, world.static_objects) == 1
    circle = objects[9]
    centre, radius = circle.circles[0][:2], circle.circles[0][2]
    angles = np.radians([180, 200, 220])
    on_circle = centre + radius * np.column_stack([np.cos(angles), np.sin(angles)])
    assert true_object_of(on_circle, world.static_objects) == 9
    assert true_object_of(on_wall + (0.0, 20.0), world.static_objects) is None
    assert wall.kind == 'wall' and circle.kind in ('circle', 'cylinder')


def test_circle_chord_error_matches_the_integral():
    radius, chord = 0.6, 0.2
    half = math.asin(chord / (2 * radius))
    angles = np.linspace(-half, half, 20001)
    # distance of the arc from its chord, sampled uniformly along the chord
    along = radius * np.sin(angles)
    offset = radius * np.cos(angles) - radius * math.cos(half)
    uniform = np.interp(np.linspace(along[0], along[-1], 20001), along, offset)
    assert circle_chord_rmse(chord, radius) == pytest.approx(np.sqrt(np.mean(uniform ** 2)), rel=0.01)


def table2_row(object_id, kind, noise, filtered, simplified):
    return {'id': object_id, 'kind': kind, 'rmse_noise_mm': noise, 'rmse_filtered_mm': filtered,
            'rmse_simplified_mm': simplified, 'compression': 20.0, 'mean_edge_m': 0.2}


def test_comparison_with_the_paper():
    rows = [table2_row(9, 'circle', 10.0, 6.0, 12.0), table2_row(11, 'box', 1.0, 1.0, 1.0)]
    comparison = compare_with_paper(rows)
    assert [row['id'] for row in comparison] == [9]          # the paper has no object 11
    paper = PAPER_TABLE2_MM[9]
    assert comparison[0]['difference_mm'] == pytest.approx((10.0 - paper[0], 6.0 - paper[1], 12.0 - paper[2]))
    assert comparison[0]['filtered_over_noise'] == pytest.approx(0.6)
    world = load_world('table2_ten_objects')
    text = explain_object(comparison[0], next(o for o in world.static_objects if o.id == 9))
    assert 'better than the paper' in text and 'radius 0.60 m' in text


def test_verdict():
    assert verdict(1.0, 2.0) == 'better'
    assert verdict(3.0, 2.0) == 'worse'
    assert verdict(2.1, 2.0) == 'same'


def test_process_bag_speed_line():
    text = 'skipping scan\n1600 scans, 313 scans/s, 2381.8 us/scan median\n'
    assert parse_speed_line(text) == {'scans': 1600, 'scans_per_s': 313.0, 'us_per_scan_median': 2381.8}
    assert parse_speed_line('nothing here') is None


def test_missing_process_bag_is_reported(monkeypatch, tmp_path):
    monkeypatch.setenv('LMO_PROCESS_BAG', str(tmp_path / 'absent'))
    with pytest.raises(ProcessBagError):
        find_process_bag()


def test_detection_summary_of_a_known_run():
    """A person moving in scans 2-5, reported MOVING from scan 3 on; one false report in scan 0."""
    pairs = []
    for index in range(6):
        moving = index >= 2
        truth = ScanObjects(float(index), [1], [(2.0, 0.0)], [moving])
        reported = index >= 3
        detected = ScanObjects(float(index), [5, 6], [(2.1, 0.0), (-3.0, 0.0)], [reported, index == 0],
                               score=[0.3, 0.0], decided=[True, True])
        pairs.append((detected, truth))
    summary = detection_summary({'detection': evaluate_detection(pairs)})
    assert summary['precision'] == pytest.approx(0.75)   # 3 hits, the false report of scan 0
    assert summary['recall'] == pytest.approx(0.75)
    assert summary['latency_mean_s'] == pytest.approx(1.0)
    assert summary['coverage'] == pytest.approx(1.0)     # scans 3-5: 0.5 s or more after the onset
    assert summary['false_moving_per_1000_static_scans'] == pytest.approx(500.0)
    assert detection_summary({}) is None
    assert number(None) == 'n/a' and number(3) == '3' and number(0.12345, 2) == '0.12'


def test_step_displacements():
    tracks = {4: (np.array([0.0, 0.1, 0.2]), np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.3]])),
              5: (np.array([0.0]), np.array([[1.0, 1.0]]))}
    steps = step_displacements(tracks)
    assert list(steps) == [4]
    times, moves = steps[4]
    assert times == pytest.approx([0.1, 0.2])
    assert moves == pytest.approx(np.array([[0.1, 0.0], [0.0, 0.3]]))
