"""process_bag --params on mutated parameter files: every mutant either fails the standard way (one
line ``process_bag: FILE[:LINE]: what is wrong``, exit status 2, no MRPT backtrace, no crash
signal) or runs the detector over the first scans of a real recording into a bag with no NaN
or infinity, within SECONDS_PER_RUN.

MUTANTS mutants (file_mutations.mutants, seed SEED) of config/default.yaml, each a run of
process_bag (0.3 s, most of it loading its libraries): about 35 s. A longer run, 10 times as
many and other ones: ``LMO_MUTANT_FACTOR=10 LMO_MUTANT_SEED=1 python3 -m pytest -q -p
no:cacheprovider test/python/tools/test_parameter_file_mutants.py`` (1 000 mutants, about 7 minutes)."""
import subprocess

import pytest

from file_mutations import mutants, run_size
from tool_runs import REAL, REPOSITORY, assert_standard_failure, non_finite_in_bag, tool_command

DEFAULTS = REPOSITORY / 'config' / 'default.yaml'
RECORDING = REAL / 'sick_figure8_malaga_with_reference.bag'  # small, with wheel odometry in TF
SCANS = '10'
MUTANTS = 100
SEED = 5
SECONDS_PER_RUN = 30.0  # a clean run takes 0.4 s

# (file, what the line says after its name): mutants that crashed process_bag, printed libfyaml's
# diagnostics over several lines, or were read up to a syntax error as if whole.
REGRESSIONS = [
    ('min_range: ' + '[' * 40000 + ']' * 40000 + '\n', ': nested more than 64 levels deep'),
    ('- ' * 40000 + '1\n', ': nested more than 64 levels deep'),
    ('min_range: 0.1\nmax_gap_beams: [3\nmin_object_beams: 2\n', ':4: not valid YAML: flow sequence without a closing'),
    ('min_range: 0.1\n  bad: indent: here\n', ':1: not valid YAML: invalid multiline plain key'),
    ('odometry_max_acceleration: 5.0  \x05# without wheel odometry: ICP\n', ':1: not valid YAML: invalid nested block'),
]


def run_process_bag(params, bag):
    """The completed run of process_bag over the first scans of the recording with params."""
    command = tool_command('process_bag') + ['--input', str(RECORDING), '--params', str(params),
                                             '--output', str(bag), '--limit', SCANS]
    return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=SECONDS_PER_RUN)


def test_mutated_parameter_files_fail_with_one_line_or_give_finite_output(tmp_path):
    count, seed = run_size(MUTANTS, SEED)
    params, bag = tmp_path / 'params.yaml', tmp_path / 'out.bag'
    for description, data in mutants(DEFAULTS.read_bytes(), count, seed):
        params.write_bytes(data)
        bag.unlink(missing_ok=True)
        try:
            completed = run_process_bag(params, bag)
        except subprocess.TimeoutExpired:
            pytest.fail('process_bag took over %g s on %s' % (SECONDS_PER_RUN, description))
        stderr = completed.stderr.decode('utf-8', 'replace')
        if completed.returncode == 0:
            assert non_finite_in_bag(bag) is None, (description, non_finite_in_bag(bag))
        else:
            assert_standard_failure('process_bag', completed.returncode, stderr, params, description)
            assert not bag.exists(), description


@pytest.mark.parametrize('text, expected', REGRESSIONS, ids=lambda value: repr(value)[:30])
def test_a_mutant_that_broke_the_reader_gets_its_line(text, expected, tmp_path):
    params = tmp_path / 'params.yaml'
    params.write_text(text)
    completed = run_process_bag(params, tmp_path / 'out.bag')
    stderr = completed.stderr.decode('utf-8', 'replace')
    assert_standard_failure('process_bag', completed.returncode, stderr, params)
    assert str(params) + expected in stderr, stderr
