"""Helpers of the detection behaviour tests: find process_bag, simulate a shipped world into a bag,
run the detector over a bag, and read the result as per-scan objects for the evaluation package."""
import os
import pathlib
import re
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
REAL_DATA = pathlib.Path(os.environ.get('LMO_SHARED', REPO.parent / 'shared')) / 'data' / 'real'
MAX_TIME_DIFFERENCE = 0.02   # s, pairing of a run's scan with its ground truth
SUMMARY = re.compile(r'(\d+) scans, (\d+) scans/s, ([0-9.]+) us/scan median')


def process_bag_executable():
    """Path of the built process_bag, or skips the test with the reason."""
    try:
        from catkin.find_in_workspaces import find_in_workspaces
    except ImportError:
        pytest.skip('catkin is not importable: run with /usr/bin/python3 and a sourced workspace')
    found = find_in_workspaces(['libexec'], project='laser_moving_obstacles', path='process_bag',
                               first_matching_workspace_only=True)
    if not found or not os.access(found[0], os.X_OK):
        pytest.skip('process_bag not found: build the package and source devel/setup.bash')
    return found[0]


def real_recording(name):
    """Path of a real recording in the shared data folder, or skips the test."""
    path = REAL_DATA / name
    if not path.exists():
        pytest.skip('real recording %s not found in %s' % (name, REAL_DATA))
    return path


def simulate(world_name, path, duration, seed):
    """Writes `duration` s of a shipped world to the bag at `path`."""
    from laser_moving_obstacles.sim.bag_output import write_bag
    from laser_moving_obstacles.sim.world_file import load_world
    write_bag(load_world(world_name), str(path), duration, seed=seed)
    return path


def run_detector(input_bag, output_bag, params=None, scan_topic=None):
    """Runs process_bag; returns its summary (scans, scans per second, median us per scan)."""
    command = [process_bag_executable(), '--input', str(input_bag), '--output', str(output_bag)]
    if params:
        command += ['--params', str(params)]
    if scan_topic:
        command += ['--scan-topic', scan_topic]
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            universal_newlines=True, timeout=120)
    assert result.returncode == 0, result.stderr
    match = SUMMARY.search(result.stdout)
    assert match, 'no summary line in process_bag output: %r' % result.stdout
    return {'scans': int(match.group(1)), 'scans_per_s': float(match.group(2)),
            'us_per_scan_median': float(match.group(3))}


def detections_of(run_bag):
    """(MovingObstacleArray messages, their ScanObjects in the sensor frame) of a run."""
    from laser_moving_obstacles.evaluation.loaders import read_bag_topics, sensor_frame_objects
    arrays = read_bag_topics(run_bag, ['/moving_obstacles'])['/moving_obstacles']
    return arrays, [sensor_frame_objects(array) for array in arrays]


def simulated_run_pairs(world_name, folder, duration, seed, scan_rate=40.0):
    """Simulates `duration` s of a shipped world into `folder`, runs the detector over it and
    returns its scans paired with the ground truth; every scan must have been evaluated."""
    from laser_moving_obstacles.evaluation.loaders import run_and_truth_pairs
    simulated = simulate(world_name, pathlib.Path(folder) / 'sim.bag', duration, seed)
    run_detector(simulated, pathlib.Path(folder) / 'run.bag')
    pairs = run_and_truth_pairs(pathlib.Path(folder) / 'run.bag', simulated, MAX_TIME_DIFFERENCE)
    assert len(pairs) == pytest.approx(duration * scan_rate, abs=2), 'not every scan was evaluated'
    return pairs
