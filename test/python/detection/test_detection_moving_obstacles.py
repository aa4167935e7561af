"""Paper experiments 3 and 4 (Figs. 27-33) in the simulator: a person walks through the laboratory,
seen from a standing and from a driving robot. Issue 4: the person is MOVING within 0.5 s of
starting to move and stays so while moving; walls and furniture are never MOVING."""
import pytest

from detection_runs import (MAX_TIME_DIFFERENCE, detections_of, moving_coverage, moving_far_from_movers,
                            run_detector, simulate, truth_of)

MAX_ONSET_LATENCY = 0.5   # s
MIN_COVERAGE = 0.9        # of the scans the person is visible and has moved for MAX_ONSET_LATENCY
GATE = 0.5                # m, detection to true person (the evaluation's default gate)
STRUCTURE_CLEARANCE = 0.75  # m, a MOVING report farther than this from the person is structure
SEED = 5


def evaluated(tmp_path, world, duration):
    from laser_moving_obstacles.evaluation.detection import onset_latencies
    from laser_moving_obstacles.evaluation.objects import pair_scans
    simulated = simulate(world, tmp_path / 'sim.bag', duration, SEED)
    run_detector(simulated, tmp_path / 'run.bag')
    _, detections = detections_of(tmp_path / 'run.bag')
    pairs = pair_scans(detections, truth_of(simulated), MAX_TIME_DIFFERENCE)
    assert len(pairs) == pytest.approx(duration * 40, abs=2)
    return pairs, onset_latencies(pairs, GATE)


@pytest.mark.parametrize('world, duration', [('lab_static_robot_moving_obstacle', 30.0),
                                             ('lab_moving_robot_moving_obstacle', 40.0)])
def test_walking_person_is_moving_within_half_a_second_and_structure_never(tmp_path, world, duration):
    pairs, latency = evaluated(tmp_path, world, duration)
    assert latency['onsets'] >= 2, latency
    assert latency['detected_onsets'] == latency['onsets'], latency['events']
    assert latency['max_s'] <= MAX_ONSET_LATENCY, latency['events']
    assert moving_coverage(pairs, GATE, MAX_ONSET_LATENCY) >= MIN_COVERAGE
    structure = moving_far_from_movers(pairs, STRUCTURE_CLEARANCE)
    assert structure.sum() == 0, 'static structure MOVING in %d scans' % (structure > 0).sum()
