"""Paper experiments 3 and 4 (Figs. 27-33) in the simulator: a person walks through the laboratory,
seen from a standing and from a driving robot. Issue 4: the person is MOVING within 0.5 s of
starting to move and stays so while moving; walls and furniture are never MOVING, and neither is
the person once they have stood still for as long."""
import pytest

from detection_runs import simulated_run_pairs

MAX_ONSET_LATENCY = 0.5   # s
MIN_COVERAGE = 0.9        # of the scans the person is visible and was seen moving MAX_ONSET_LATENCY ago
GATE = 0.5                # m, detection to true person (the evaluation's default gate)
STRUCTURE_CLEARANCE = 0.75  # m, a MOVING report farther than this from the person is structure
SEED = 5
OTHER_SEEDS = (6, 7, 8, 9)  # latency and structure on other walks of the same person


WORLDS = {'static_robot': ('lab_static_robot_moving_obstacle', 30.0),
          'moving_robot': ('lab_moving_robot_moving_obstacle', 40.0)}

# What the detector reaches today, as regression bounds that a broken detector fails (measured:
# latency 0.225 s standing / 0.35 s driving, coverage 0.963 / 1.0).
REGRESSION_MAX_LATENCY = {'static_robot': 0.5, 'moving_robot': 2.0}  # s
REGRESSION_MIN_COVERAGE = 0.75

# The standing robot's slowest start at the other seeds was 0.775 s at seed 6, where a leg comes out
# from behind a box 6 m away seen by 2-4 beams, its swing ending in a stance; at most 0.35 s since a
# centroid moving steadily makes the slowing down motion (MotionHistory::classify), 0.20-0.225 s
# at seeds 5-9 since a leg entering space seen empty is MOVING (MotionDetector::reportFreeSpaceEntries).
@pytest.fixture(scope='module')
def evaluations(tmp_path_factory):
    """(pairs, onset latencies, coverage) per scene, computed once for the module."""
    from laser_moving_obstacles.evaluation.detection import moving_coverage, onset_latencies
    results = {}
    for scene, (world, duration) in WORLDS.items():
        pairs = simulated_run_pairs(world, tmp_path_factory.mktemp(scene), duration, SEED)
        coverage = moving_coverage(pairs, GATE, MAX_ONSET_LATENCY)['coverage']
        results[scene] = (pairs, onset_latencies(pairs, GATE), coverage)
    return results


@pytest.mark.parametrize('scene', sorted(WORLDS))
def test_every_start_of_motion_is_reported_moving(evaluations, scene):
    _, latency, coverage = evaluations[scene]
    assert latency['onsets'] >= 2, latency
    assert latency['detected_onsets'] == latency['onsets'], latency['events']
    assert latency['max_s'] <= REGRESSION_MAX_LATENCY[scene], latency['events']
    assert coverage >= REGRESSION_MIN_COVERAGE


def test_person_moving_within_half_a_second_seen_from_a_standing_robot(evaluations):
    _, latency, _ = evaluations['static_robot']
    assert latency['max_s'] <= MAX_ONSET_LATENCY, latency['events']


@pytest.mark.parametrize('seed', OTHER_SEEDS)
def test_person_moving_within_half_a_second_seen_from_a_standing_robot_at_other_seeds(tmp_path, seed):
    from laser_moving_obstacles.evaluation.detection import onset_latencies
    world, duration = WORLDS['static_robot']
    latency = onset_latencies(simulated_run_pairs(world, tmp_path, duration, seed), GATE)
    assert latency['onsets'] >= 2 and latency['detected_onsets'] == latency['onsets'], latency['events']
    assert latency['max_s'] <= MAX_ONSET_LATENCY, latency['events']


# Measured 0.35 s at this seed; 0.325-0.45 s at seeds 6-12. At the far start the robot turns in place while the person, 6.5 m away, comes into view
# at the edge of its field of view and walks on behind table and chair legs about 3 m nearer, whose
# 2-beam returns lie beside the legs' 2-4 beams. Each leg mostly has one end hidden by the other
# leg, which moves, or by a table or chair leg, so few of the legs' displacements are real; the
# person's group of legs, whose midpoint corroborates its displacements, shows the motion (0.225 s
# at this seed).
def test_person_moving_within_half_a_second_seen_from_a_driving_robot(evaluations):
    _, latency, _ = evaluations['moving_robot']
    assert latency['max_s'] <= MAX_ONSET_LATENCY, latency['events']


@pytest.fixture(scope='module')
def driving_runs(tmp_path_factory):
    """The driving robot's walk at a seed, as (detection, truth) pairs: each seed run once."""
    runs = {}

    def run(seed):
        if seed not in runs:
            world, duration = WORLDS['moving_robot']
            runs[seed] = simulated_run_pairs(world, tmp_path_factory.mktemp('moving_robot_%d' % seed),
                                             duration, seed)
        return runs[seed]
    return run


# Measured 0.425, 0.375, 0.45 and 0.35 s. At seed 8 the person sets off 7.6 m away after waiting
# unseen by the window while the robot turns in place: the near leg stands for the first step,
# tracked alone, and the far leg's swing shows for 3 scans at a time past it. Its two short tracks
# are one track now (ObjectTracker::mayBeSwingingLegBesideStanceLeg): 0.45 s, where it was 0.625 s.
@pytest.mark.parametrize('seed', OTHER_SEEDS)
def test_person_moving_within_half_a_second_seen_from_a_driving_robot_at_other_seeds(driving_runs, seed):
    from laser_moving_obstacles.evaluation.detection import onset_latencies
    latency = onset_latencies(driving_runs(seed), GATE)
    assert latency['onsets'] >= 2 and latency['detected_onsets'] == latency['onsets'], latency['events']
    assert latency['max_s'] <= MAX_ONSET_LATENCY, latency['events']


@pytest.mark.parametrize('seed', OTHER_SEEDS)
def test_structure_is_never_moving_seen_from_a_driving_robot_at_other_seeds(driving_runs, seed):
    from laser_moving_obstacles.evaluation.detection import moving_reports_on_static_things
    structure, _ = moving_reports_on_static_things(driving_runs(seed), STRUCTURE_CLEARANCE, MAX_ONSET_LATENCY)
    assert structure.sum() == 0, 'static structure MOVING in %d scans' % (structure > 0).sum()


# Measured 0.963 (standing robot) and 1.0 (driving robot) at this seed; 0.956-0.970 and
# 0.983-1.0 at seeds 6-12. A leg seen alone is rightly STATIC while it stands between two steps;
# the other leg, hidden behind it, is reported where it is expected (HiddenObstacles).
@pytest.mark.parametrize('scene', sorted(WORLDS))
def test_person_stays_moving_while_walking(evaluations, scene):
    _, _, coverage = evaluations[scene]
    assert coverage >= MIN_COVERAGE


# The driving robot's run had 2 such scans while hidden objects were reported 0.5-0.8 m from the
# person's MOVING legs: a leg hidden just before the person turned back in the door, moved on along
# the old heading. A MOVING object up to a stride away (hidden_obstacle_covered_distance, 0.8 m)
# now reports the person instead.
@pytest.mark.parametrize('scene', sorted(WORLDS))
def test_structure_is_never_moving(evaluations, scene):
    from laser_moving_obstacles.evaluation.detection import moving_reports_on_static_things
    pairs, _, _ = evaluations[scene]
    structure, _ = moving_reports_on_static_things(pairs, STRUCTURE_CLEARANCE, MAX_ONSET_LATENCY)
    assert structure.sum() == 0, 'static structure MOVING in %d scans' % (structure > 0).sum()


@pytest.mark.parametrize('scene', sorted(WORLDS))
def test_a_person_who_stopped_is_not_moving_half_a_second_later(evaluations, scene):
    from laser_moving_obstacles.evaluation.detection import moving_reports_on_static_things
    pairs, _, _ = evaluations[scene]
    _, standing = moving_reports_on_static_things(pairs, STRUCTURE_CLEARANCE, MAX_ONSET_LATENCY)
    stamps = [detected.stamp for (detected, _), n in zip(pairs, standing) if n]
    assert standing.sum() == 0, 'standing person MOVING in %d scans, first at %s s' % (len(stamps), stamps[:5])


# At this seed the person stands 4.4 m from the driving robot for the first second, legs 0.2 m
# apart. The near leg's segment took in the other leg's nearest two beams in one scan (no point of
# them pairs across, so nothing saw the merge) and gave them back in the next (two partners: a
# split). Re-referencing the leg's centroid history at the split alone left its older positions
# 5 cm off, once every 0.2 s, and the drifting centroid made the noisy displacements MOVING in 18
# scans. Jumps within the noise of two positions now stay in the history.
def test_a_person_standing_near_a_driving_robot_is_not_moving(driving_runs):
    from laser_moving_obstacles.evaluation.detection import moving_reports_on_static_things
    pairs = driving_runs(6)
    _, standing = moving_reports_on_static_things(pairs, STRUCTURE_CLEARANCE, MAX_ONSET_LATENCY)
    stamps = [detected.stamp for (detected, _), n in zip(pairs, standing) if n]
    assert standing.sum() == 0, 'standing person MOVING in %d scans, first at %s s' % (len(stamps), stamps[:5])

