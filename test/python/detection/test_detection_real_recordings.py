"""The detector on real recordings (../shared/data/real, see DATA.md). Issue 4: on the leg_tracker
demo (standing robot, people walking past) the people are MOVING and the walls never; on the Malaga
figure-eight the laser odometry ends closer to the reference than the wheel odometry does and the
robot's own body is no obstacle; on the two-scanner demo the standing robot's odometry stays put."""
import math

import numpy as np
import pytest

from detection_runs import detections_of, real_recording, run_detector

PEOPLE_BAG = 'people_walking_static_robot_leg_tracker_demo.bag'
WALL_MIN_OUTLINE = 1.5      # m, an object with a longer outline is a wall
WALL_POINT_DISTANCE = 0.2   # m, points this near to a structure seen in every scan are on a wall
PERSON_MAX_EXTENT = 0.8     # m, a person (or one leg) is smaller than this
PERSON_MIN_TRAVEL = 1.0     # m, a tracked small object that goes this far is a walking person
PERSON_MIN_PACE = 0.3       # m/s, ... when it goes that far at least this fast
MAX_ONSET_LATENCY = 0.5     # s, a walking track's age from which it is expected MOVING


def outline_length(obstacle):
    points = [(p.x, p.y) for p in obstacle.outline]
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


def extent(obstacle):
    points = np.array([(p.x, p.y) for p in obstacle.outline]).reshape(-1, 2)
    return float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) if len(points) else 0.0


def permanent_structure(arrays, cell=0.1):
    """Centres of the cells of size `cell` (m, fixed frame) that some long object's outline touches
    in at least half of the scans (people walking past hide parts of them): the walls."""
    counts = {}
    for array in arrays:
        cells = set()
        for obstacle in array.obstacles:
            if outline_length(obstacle) > WALL_MIN_OUTLINE:
                points = np.array([(p.x, p.y) for p in obstacle.outline])
                for a, b in zip(points, points[1:]):   # the polyline sampled every half cell
                    steps = max(1, int(np.linalg.norm(b - a) / (0.5 * cell)))
                    samples = a + np.outer(np.linspace(0.0, 1.0, steps + 1), b - a)
                    cells.update(map(tuple, np.floor(samples / cell).astype(int)))
        for key in cells:
            counts[key] = counts.get(key, 0) + 1
    return np.array([((i + 0.5) * cell, (j + 0.5) * cell) for (i, j), n in counts.items()
                     if n >= 0.5 * len(arrays)]).reshape(-1, 2)


@pytest.fixture(scope='module')
def people_run(tmp_path_factory):
    bag = real_recording(PEOPLE_BAG)
    out = tmp_path_factory.mktemp('people') / 'run.bag'
    summary = run_detector(bag, out)
    arrays, _ = detections_of(out)
    return summary, arrays


def test_every_scan_of_the_people_recording_is_processed(people_run):
    summary, arrays = people_run
    assert summary['scans'] == 1265 and len(arrays) == 1265


def test_walls_of_the_people_recording_are_never_moving(people_run):
    from laser_moving_obstacles.evaluation.matching import distance_matrix
    _, arrays = people_run
    structure = permanent_structure(arrays)
    assert len(structure) >= 10, 'no wall seen in half of the scans'
    moving_walls = []
    for array in arrays:
        for obstacle in array.obstacles:
            if obstacle.state != obstacle.MOVING:
                continue
            points = np.array([(p.x, p.y) for p in obstacle.outline]).reshape(-1, 2)
            near_wall = len(points) and distance_matrix(points, structure).min() < WALL_POINT_DISTANCE
            if outline_length(obstacle) > WALL_MIN_OUTLINE or near_wall:
                moving_walls.append((array.header.stamp.to_sec(), obstacle.id))
    assert moving_walls == [], '%d MOVING wall reports, first %s' % (len(moving_walls), moving_walls[:5])


def on_structure(obstacle, structure):
    """Whether every outline point of the obstacle lies within WALL_POINT_DISTANCE of the walls."""
    from laser_moving_obstacles.evaluation.matching import distance_matrix
    points = np.array([(p.x, p.y) for p in obstacle.outline]).reshape(-1, 2)
    return bool(len(points)) and distance_matrix(points, structure).min(axis=1).max() < WALL_POINT_DISTANCE


def walking_tracks(arrays, structure):
    """{id: [(stamp, age, MOVING)]} of the small objects whose track spans more than
    PERSON_MIN_TRAVEL at no less than PERSON_MIN_PACE: people walking. A piece of a wall whose
    visible part slides as people pass in front of it spans a metre too, but lies on the wall in
    most of its scans."""
    tracks = {}   # id: (positions, scans on the wall, [(stamp, age, MOVING)])
    for array in arrays:
        stamp = array.header.stamp.to_sec()
        for obstacle in array.obstacles:
            if not obstacle.outline or extent(obstacle) >= PERSON_MAX_EXTENT:
                continue   # hidden (no beam saw it this scan), or too large for a person
            positions, on_wall, scans = tracks.setdefault(obstacle.id, ([], [0], []))
            positions.append((obstacle.position.x, obstacle.position.y))
            on_wall[0] += on_structure(obstacle, structure)
            scans.append((stamp, stamp - obstacle.first_seen.to_sec(), obstacle.state == obstacle.MOVING))
    walkers = {}
    for key, (positions, on_wall, scans) in tracks.items():
        span = np.linalg.norm(np.ptp(np.array(positions), axis=0))
        duration = scans[-1][0] - scans[0][0]
        if span > PERSON_MIN_TRAVEL and span >= PERSON_MIN_PACE * duration and on_wall[0] < 0.5 * len(scans):
            walkers[key] = scans
    return walkers


@pytest.fixture(scope='module')
def walkers(people_run):
    arrays = people_run[1]
    return walking_tracks(arrays, permanent_structure(arrays))


def test_most_walking_people_are_reported_moving(walkers):
    assert len(walkers) >= 10, 'fewer than ten small objects walked %.1f m' % PERSON_MIN_TRAVEL
    ever_moving = {key: any(moving for _, _, moving in scans) for key, scans in walkers.items()}
    # 57 of the 58 walking tracks (98 %) are MOVING at some point today.
    assert sum(ever_moving.values()) >= 0.9 * len(walkers), ever_moving


def test_walking_people_stay_moving(walkers):
    """Once a walking track is MAX_ONSET_LATENCY old, it is MOVING in most of its scans. Where
    the room is beyond the scanner's 5.6 m, the beams behind a person return nothing: the place
    a leg steps into was seen free then, not unknown."""
    scans = [moving for track in walkers.values() for _, age, moving in track if age >= MAX_ONSET_LATENCY]
    assert len(scans) >= 500
    # Measured 0.86 (0.57 while a beam without return told nothing of the places it crossed).
    assert np.mean(scans) >= 0.75, np.mean(scans)


def test_laser_odometry_of_the_figure_eight_beats_the_wheel_odometry(tmp_path):
    from laser_moving_obstacles.evaluation.evaluate_run import EvaluationOptions, evaluate
    bag = real_recording('sick_figure8_malaga_with_reference.bag')
    reference = real_recording('sick_figure8_malaga_reference_tum.txt')
    run_detector(bag, tmp_path / 'run.bag')
    laser = evaluate(tmp_path / 'run.bag', reference, tmp_path / 'laser', EvaluationOptions(plots=False))
    wheel = evaluate(bag, reference, tmp_path / 'wheel', EvaluationOptions(plots=False))
    laser_ate = laser['odometry']['laser_odom']['absolute']['rmse_m']
    wheel_ate = wheel['odometry']['odom']['absolute']['rmse_m']
    assert laser['odometry']['laser_odom']['absolute']['poses'] >= 340
    assert laser_ate < 0.6 * wheel_ate, (laser_ate, wheel_ate)   # measured 0.15 m against 0.39 m


def test_the_figure_eight_robots_own_body_is_no_obstacle_with_min_range(tmp_path):
    """The Malaga robot's scanner sees parts of the robot at 0.11-0.2 m; they drive along with it
    and, as objects, are MOVING in a third of the scans. With min_range above them they form no
    object, and what is left MOVING in this scene is rare."""
    bag = real_recording('sick_figure8_malaga_with_reference.bag')
    params = tmp_path / 'body.yaml'
    params.write_text('min_range: 0.25\n')
    run_detector(bag, tmp_path / 'run.bag', params)
    arrays, _ = detections_of(tmp_path / 'run.bag')
    assert len(arrays) == 343
    near_sensor = scans_with_moving = 0
    for array in arrays:
        sensor = np.array([array.sensor_pose.position.x, array.sensor_pose.position.y])
        moving = [o for o in array.obstacles if o.state == o.MOVING]
        scans_with_moving += bool(moving)
        near_sensor += any(np.hypot(o.position.x - sensor[0], o.position.y - sensor[1]) < 0.3 for o in moving)
    assert near_sensor == 0
    # Measured 5 scans (125 with min_range 0).
    assert scans_with_moving <= 0.02 * len(arrays), scans_with_moving


@pytest.mark.parametrize('topic', ['/front_scan', '/rear_scan'])
def test_the_laser_odometry_of_a_standing_robot_stays_put(tmp_path, topic):
    """The two-scanner recording's robot stands still while people walk by. Without wheel
    odometry, ICP once slid 0.24 m along the rear scanner's corridor-like view, and the
    constant-velocity guess then carried the pose on for 1.4 m; an ICP motion no robot's
    acceleration explains now falls back to the guess."""
    from laser_moving_obstacles.evaluation.loaders import read_bag_topics
    bag = real_recording('two_lasers_obstacle_detector_demo.bag')
    run_detector(bag, tmp_path / 'run.bag', scan_topic=topic)
    odometry = read_bag_topics(tmp_path / 'run.bag', ['/laser_odom'])['/laser_odom']
    assert len(odometry) >= 320
    positions = np.array([(m.pose.pose.position.x, m.pose.pose.position.y) for m in odometry])
    # Measured 0.002 m (front) and 0.009 m (rear); 1.45 m (rear) before.
    assert np.linalg.norm(positions - positions[0], axis=1).max() < 0.05
