"""Paper experiments 1 and 2 (Dekan et al. 2018, Figs. 25-26) in the simulator: nothing moves, so
every MOVING report is false. Issue 4: at most 1 false MOVING object per 1000 scans, also with the
robot driving through the scene on a loosely mounted scanner."""
import pytest

from detection_runs import simulated_run_pairs

MAX_FALSE_MOVING_PER_1000_SCANS = 1.0
SEED = 11
# The driving robot is the harder case: also the seed of the paper reproduction (docs/results.md).
DRIVING_SEEDS = (SEED, 2)


def false_moving(tmp_path, world, duration, seed=SEED):
    from laser_moving_obstacles.evaluation.detection import false_moving_in_static_scenes
    return false_moving_in_static_scenes(simulated_run_pairs(world, tmp_path, duration, seed))


def test_static_robot_in_a_static_scene_reports_nothing_moving(tmp_path):
    result = false_moving(tmp_path, 'lab_static_robot_static_scene', 20.0)
    assert result['static_scans'] >= 790
    assert result['per_1000_scans'] <= MAX_FALSE_MOVING_PER_1000_SCANS, result


@pytest.mark.parametrize('seed', DRIVING_SEEDS)
def test_robot_driving_through_a_static_scene_reports_at_most_one_false_moving_per_1000_scans(tmp_path, seed):
    result = false_moving(tmp_path, 'lab_moving_robot_static_scene', 40.0, seed)
    assert result['static_scans'] >= 1590
    assert result['per_1000_scans'] <= MAX_FALSE_MOVING_PER_1000_SCANS, result
