"""Every tool answers --help on stdout with exit status 0, and the compiled ones fail on a missing
file the standard way (one line naming it, exit status 2, no MRPT backtrace)."""
import subprocess

import pytest

from laser_moving_obstacles.datasets.rawlog import find_helper
from tool_runs import TOOLS, assert_standard_failure, tool_command

SCRIPTS = sorted(path.name for path in TOOLS.iterdir() if path.is_file())


def compiled(name):
    return [str(find_helper())] if name == 'rawlog_dump' else tool_command(name)


@pytest.mark.parametrize('name', SCRIPTS + ['process_bag', 'rawlog_dump'])
def test_help_exits_0_with_the_usage_on_stdout(name):
    command = compiled(name) if name in ('process_bag', 'rawlog_dump') else tool_command(name)
    completed = subprocess.run(command + ['--help'], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=120)
    assert completed.returncode == 0, (name, completed.stderr)
    assert 'usage' in completed.stdout.lower(), (name, completed.stdout)


def test_rawlog_dump_on_a_missing_file(tmp_path):
    missing = tmp_path / 'missing.rawlog'
    completed = subprocess.run(compiled('rawlog_dump') + [str(missing)], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
    assert_standard_failure('rawlog_dump', completed.returncode, completed.stderr, missing)
