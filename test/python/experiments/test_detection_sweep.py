"""detection_sweep: its seed lists, its report of hand-made results, and one short run through the
real process_bag, judged as the detection tests judge a run. The run skips when process_bag is not
built."""
import json

import pytest

from laser_moving_obstacles.experiments.detection_sweep import (_seed_list, format_comparison, format_report, main,
                                                                sweep)
from laser_moving_obstacles.experiments.pipeline_runs import ProcessBagError, find_process_bag
from laser_moving_obstacles.package_files import default_params_file


def test_seed_lists():
    assert _seed_list('5-8') == [5, 6, 7, 8]
    assert _seed_list('5,7,13-15') == [5, 7, 13, 14, 15]
    assert _seed_list('9') == [9]


def test_report_of_hand_made_results():
    results = {'walks': [
        {'robot': 'driving', 'seed': 5, 'onsets': [0.375, 0.2], 'worst_latency_s': 0.375, 'coverage': 0.9,
         'furniture_scans': 2, 'standing_person_scans': 0, 'stops': [0.25, 0.4]},
        {'robot': 'driving', 'seed': 6, 'onsets': [0.5, None], 'worst_latency_s': None, 'coverage': 0.7,
         'furniture_scans': 1, 'standing_person_scans': 3}],
        'static': [{'robot': 'driving', 'seed': 2, 'per_1000_scans': 0.625, 'scans': 1600}]}
    lines = format_report(results).splitlines()
    assert lines[0].startswith('driving  seed   5  worst latency 0.375 s (onsets 0.375 0.200)')
    assert lines[0].endswith('MOVING after stops 0.250 0.400 s')
    assert 'onsets 0.500 missed' in lines[1] and 'standing person 3' in lines[1]
    assert 'false MOVING 0.62 per 1000 scans (1600 scans)' in lines[2]
    # The summary keeps the missed start apart from the latencies, and sums the furniture scans.
    assert lines[3] == ('driving robot, 2 walks: worst latency 0.375-0.375 s, 1 with a start missed, '
                        'mean coverage 0.800, furniture MOVING in 3 scans; MOVING after a stop: median 0.325 s, '
                        'at most 0.400 s, 1 of 2 stops longer than 0.3 s')
    assert len(lines) == 4  # no standing walk, no standing summary


def _walk(robot, seed, worst, coverage=0.9, furniture=0, standing=0):
    return {'robot': robot, 'seed': seed, 'onsets': [0.2, worst], 'worst_latency_s': worst, 'coverage': coverage,
            'furniture_scans': furniture, 'standing_person_scans': standing}


def test_a_comparison_lists_the_runs_that_changed_and_both_summaries():
    before = {'walks': [_walk('driving', 5, 0.4), _walk('driving', 6, 0.525, standing=18), _walk('standing', 5, 0.3)],
              'static': [{'robot': 'driving', 'seed': 2, 'per_1000_scans': 0.62, 'scans': 1600}]}
    after = {'walks': [_walk('driving', 5, 0.4), _walk('driving', 6, 0.55, coverage=0.8), _walk('standing', 5, 0.3),
                       _walk('standing', 7, None)],
             'static': [{'robot': 'driving', 'seed': 2, 'per_1000_scans': 0.0, 'scans': 1600}]}
    lines = format_comparison(before, after).splitlines()
    # Unchanged runs are left out; a changed one shows both sets of figures.
    assert not any('seed   5' in line for line in lines)
    assert lines[0] == ('driving  seed   6: worst latency 0.525 s (onsets 0.200 0.525)  coverage 0.900  furniture 0  '
                        'standing person 18 -> worst latency 0.550 s (onsets 0.200 0.550)  coverage 0.800  '
                        'furniture 0  standing person 0')
    assert lines[1].startswith('standing seed   7: only after: worst latency missed s')
    assert lines[2] == 'driving  static scene seed   2: 0.62 per 1000 scans -> 0.00 per 1000 scans'
    assert lines[3] == ('standing robot: worst latency 0.300 s, 0 above 0.5 s, mean coverage 0.900, furniture 0, '
                        'standing person 0; no stop seen -> worst latency 0.300 s, 1 missed, 0 above 0.5 s, mean '
                        'coverage 0.900, furniture 0, standing person 0; no stop seen')
    assert lines[4] == ('driving robot: worst latency 0.525 s, 1 above 0.5 s, mean coverage 0.900, furniture 0, '
                        'standing person 18; no stop seen -> worst latency 0.550 s, 1 above 0.5 s, mean coverage '
                        '0.850, furniture 0, standing person 0; no stop seen')
    assert lines[5:] == ['static scenes before: 0.62 false MOVING per 1000 scans in all',
                         'static scenes after: 0.00 false MOVING per 1000 scans in all']
    assert format_comparison(before, before).splitlines()[0] == 'no run changed'


def test_a_comparison_file_that_is_not_one_is_an_error(tmp_path, capsys):
    not_a_sweep = tmp_path / 'other.json'
    not_a_sweep.write_text(json.dumps([1, 2, 3]))
    assert main(['detection_sweep', '--compare', str(not_a_sweep)]) == 2
    assert 'not a detection_sweep --json file' in capsys.readouterr().err
    assert main(['detection_sweep', '--compare', str(tmp_path / 'missing.json')]) == 2


def test_a_short_sweep_judges_the_standing_robot_as_the_tests_do(tmp_path):
    try:
        find_process_bag()
    except ProcessBagError as error:
        pytest.skip(str(error))
    # 6 s of the standing robot's walk hold the person setting off from the door at 3.0 s.
    results = sweep([5], str(tmp_path), default_params_file(), static_scenes=False, duration=6.0)
    # What --json writes, --compare reads back: the same runs compare as unchanged.
    assert format_comparison(json.loads(json.dumps(results, default=lambda value: value.item())), results) \
        .startswith('no run changed')
    standing = [walk for walk in results['walks'] if walk['robot'] == 'standing']
    assert len(standing) == 1 and standing[0]['seed'] == 5
    assert standing[0]['worst_latency_s'] is not None and standing[0]['worst_latency_s'] <= 0.5, standing
    assert standing[0]['furniture_scans'] == 0
    assert results['static'] == []
    # Reusing the simulation gives the same figures without simulating again.
    simulated = sorted(tmp_path.glob('*_sim.bag'))
    assert len(simulated) == 2  # the standing and the driving robot's walk
    written = [bag.stat().st_mtime_ns for bag in simulated]
    again = sweep([5], str(tmp_path), default_params_file(), static_scenes=False, duration=6.0, reuse=True)
    assert [bag.stat().st_mtime_ns for bag in simulated] == written
    assert format_comparison(results, again).startswith('no run changed')


def test_a_bad_parameter_file_is_an_error_not_a_traceback(tmp_path, capsys):
    try:
        find_process_bag()
    except ProcessBagError as error:
        pytest.skip(str(error))
    broken = tmp_path / 'broken.yaml'
    broken.write_text('moving_speed: [not, a, number]\n')
    status = main(['detection_sweep', '--seeds', '5', '--no-static', '--duration', '1.0',
                   '--params', str(broken), '--work', str(tmp_path / 'work')])
    assert status == 2
    assert 'detection_sweep: error:' in capsys.readouterr().err
    assert main(['detection_sweep', '--reuse-simulations']) == 2
    assert '--reuse-simulations needs --work' in capsys.readouterr().err
