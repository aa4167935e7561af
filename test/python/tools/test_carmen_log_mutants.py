"""replay_dataset on mutated CARMEN logs: every mutant either fails the standard way (one line
``replay_dataset: FILE: what is wrong``, exit status 2, no traceback, no warning) or is converted
into a bag whose poses, transforms and scan geometry are finite (ranges may hold the no-return
and error codes), within SECONDS_PER_RUN; the records it could not read are summed up on one line.

MUTANTS mutants (file_mutations.mutants with the line-record mutations, seed SEED) of a small log
of every record kind the reader knows, run in this process: the script is ``sys.exit(main())``,
so an exception escaping main() is the traceback it would print. About 6 s; a longer run, 20
times as many and other ones: ``LMO_MUTANT_FACTOR=20 LMO_MUTANT_SEED=1 python3 -m pytest -q -p
no:cacheprovider test/python/tools/test_carmen_log_mutants.py`` (4 000 mutants, about 40 s)."""
import io
import sys

import pytest

from laser_moving_obstacles.datasets.replay_cli import build_parser, run

from file_mutations import LINE_RECORD_MUTATIONS, mutants, run_size
from tool_runs import assert_standard_failure, non_finite_in_bag, run_in_process

MUTANTS = 200
SEED = 3
SECONDS_PER_RUN = 20.0

# PARAM, ODOM, FLASER, RLASER, ROBOTLASER1 (5 beams, no remissions), TRUEPOS and an ignored SYNC.
CARMEN_LOG = b'''# CARMEN Laser Message File
PARAM robot_frontlaser_offset 0.25
PARAM robot_front_laser_max 5.0
PARAM laser_front_laser_fov 180
ODOM 0.0 0.0 0.0 0.2 0.0 0.0 10.00 robot 10.00
FLASER 5 1.0 1.1 1.2 1.3 7.0 0.0 0.0 0.0 0.0 0.0 0.0 10.05 robot 10.05
ODOM 0.02 0.0 0.01 0.2 0.1 0.0 10.10 robot 10.10
FLASER 5 1.0 1.1 -1.0 1.3 1.4 0.02 0.0 0.01 0.02 0.0 0.01 10.15 robot 10.15
RLASER 5 2.0 2.1 2.2 2.3 2.4 0.02 0.0 0.01 0.02 0.0 0.01 10.16 robot 10.16
ROBOTLASER1 0 -1.5708 3.1416 0.7854 30.0 0.01 0 5 1.0 1.1 1.2 1.3 1.4 0 0.3 0.0 0.02 0.04 0.0 0.02 0.3 0.1 0.5 0.2 0.0 10.20 robot 10.20
TRUEPOS 0.04 0.0 0.02 0.04 0.0 0.02 10.20 robot 10.20
SYNC 10.3 robot 10.3
'''

# (line added to CARMEN_LOG after its PARAMs, why the summary says it was skipped): mutants that named no file
# ("could not convert string to float"), printed a traceback packing a LaserScan's float32 or a
# RuntimeWarning before the reader skipped their line.
REGRESSIONS = [
    (b'PARAM laser_front_laser_fov -.inf', 'PARAM laser_front_laser_fov: could not convert'),
    (b'PARAM robot_front_laser_max -1.0e+308', "PARAM robot_front_laser_max: '-1.0e+308' is not in (0, 1000]"),
    (b'ROBOTLASER1 0 -1.5708 3.1416 0.7854 1e300 0.01 0 2 1.0 1.1 0 0.3 0.0 0.02 0.04 0.0 0.02 0.3 0.1 0.5 0.2 0.0 '
     b'10.3 robot 10.3', 'ROBOTLASER1: maximum range 1e+300 m is not in (0, 1000]'),
    (b'ROBOTLASER1 0 1e300 3.1416 0.7854 30.0 0.01 0 2 1.0 1.1 0 0.3 0.0 0.02 0.04 0.0 0.02 0.3 0.1 0.5 0.2 0.0 '
     b'10.3 robot 10.3', 'ROBOTLASER1: start angle, field of view and resolution must be within a turn'),
]


def run_replay_dataset(log, bag):
    """(exit status, stderr) of replay_dataset converting log into bag."""
    arguments = build_parser().parse_args([str(log), '--output', str(bag)])
    return run_in_process(lambda: run(arguments, stdout=io.StringIO(), stderr=sys.stderr), SECONDS_PER_RUN)


def assert_mutant_handled(log, bag, description):
    bag.unlink(missing_ok=True)
    status, stderr = run_replay_dataset(log, bag)
    if status == 0:
        lines = [line for line in stderr.splitlines() if line.strip()]
        assert len(lines) <= 1 and all(line.startswith('replay_dataset: %s: ' % log) for line in lines), \
            (description, stderr)
        assert non_finite_in_bag(bag, nan_ranges=True) is None, (description, non_finite_in_bag(bag, True))
    else:
        assert_standard_failure('replay_dataset', status, stderr, log, description)


def test_the_log_is_read_whole(tmp_path):
    log, bag = tmp_path / 'run.clf', tmp_path / 'run.bag'
    log.write_bytes(CARMEN_LOG)
    assert run_replay_dataset(log, bag) == (0, '')
    assert non_finite_in_bag(bag, nan_ranges=True) is None


@pytest.mark.parametrize('line, reason', REGRESSIONS, ids=lambda value: str(value)[:30])
def test_a_line_that_broke_the_reader_is_skipped_and_named(line, reason, tmp_path):
    log, bag = tmp_path / 'run.clf', tmp_path / 'run.bag'
    log.write_bytes(CARMEN_LOG.replace(b'ODOM', line + b'\nODOM', 1))
    status, stderr = run_replay_dataset(log, bag)
    assert status == 0 and len(stderr.splitlines()) == 1, stderr
    assert stderr.startswith('replay_dataset: %s: skipped 1 record(s): line 5: %s' % (log, reason)), stderr
    assert non_finite_in_bag(bag, nan_ranges=True) is None


def test_mutated_logs_fail_with_one_line_or_convert_to_finite_messages(tmp_path):
    count, seed = run_size(MUTANTS, SEED)
    log, bag = tmp_path / 'run.clf', tmp_path / 'run.bag'
    for description, data in mutants(CARMEN_LOG, count, seed, LINE_RECORD_MUTATIONS):
        log.write_bytes(data)
        assert_mutant_handled(log, bag, description)
