"""Running the package's tools on bad input and judging the result: the standard failure (one line
``TOOL: FILE[:LINE]: what is wrong`` on stderr, exit status 2, no traceback or library backtrace)
and, for a run that succeeds, output without NaN or infinity."""
import contextlib
import io
import math
import os
import pathlib
import signal
import sys
import warnings

from laser_moving_obstacles.experiments.pipeline_runs import find_process_bag

REPOSITORY = pathlib.Path(__file__).resolve().parents[3]
TOOLS = REPOSITORY / 'scripts' / 'tools'
REAL = pathlib.Path(os.environ.get('LMO_SHARED', REPOSITORY.parent / 'shared')) / 'data' / 'real'
SCAN_FIELDS = ('ranges', 'intensities')  # REP-117 codes no return as +-inf, an error as NaN


def tool_command(name):
    """The command line that runs a tool of the package."""
    return [str(find_process_bag())] if name == 'process_bag' else [sys.executable, str(TOOLS / name)]


def assert_standard_failure(name, status, stderr, bad_path=None, context=''):
    """Exit status 2 and one line ``NAME: ...`` naming bad_path, without a traceback or an MRPT
    backtrace."""
    assert status == 2, (context, status, stderr)
    assert 'Traceback' not in stderr and 'MRPT exception' not in stderr, (context, stderr)
    lines = [line for line in stderr.splitlines() if line.strip()]
    assert len(lines) == 1, (context, stderr)
    assert lines[0].startswith(name + ': '), (context, stderr)
    if bad_path:
        assert str(bad_path) in lines[0], (context, stderr)


class OutOfTime(BaseException):
    """A run in this process took longer than its limit (no tool catches a BaseException)."""


def _out_of_time(signum, frame):
    raise OutOfTime()


def run_in_process(main, seconds):
    """(exit status, stderr) of main(), a tool's entry point, given at most `seconds`; stderr holds
    the warnings a script would print (NumPy's RuntimeWarning, not deprecations). An exception
    that escapes main() is raised here: run as a script, it would print a traceback."""
    stderr = io.StringIO()
    previous = signal.signal(signal.SIGALRM, _out_of_time)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        with contextlib.redirect_stderr(stderr), warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter('always')
            for quiet in (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning):
                warnings.simplefilter('ignore', quiet)
            status = main()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    return status, stderr.getvalue() + ''.join(
        warnings.formatwarning(w.message, w.category, w.filename, w.lineno) for w in caught)


def non_finite_values(message, path='', nan_ranges=False):
    """Paths of the NaN or infinite numbers in a ROS message, except the scan fields, where an
    infinity is a no-return and NaN (if nan_ranges) an error code."""
    found = []
    if isinstance(message, float):
        return [] if math.isfinite(message) else [path]
    if isinstance(message, (list, tuple)):
        for index, item in enumerate(message):
            found += non_finite_values(item, '%s[%d]' % (path, index), nan_ranges)
        return found
    for slot in getattr(message, '__slots__', ()):
        value = getattr(message, slot)
        if slot in SCAN_FIELDS:
            found += ['%s.%s' % (path, slot)] if not nan_ranges and any(v != v for v in value) else []
        else:
            found += non_finite_values(value, '%s.%s' % (path, slot), nan_ranges)
    return found


def non_finite_in_bag(bag_path, nan_ranges=False):
    """(topic, field path) of the first NaN or infinite number in a bag's messages, or None."""
    import rosbag
    with rosbag.Bag(str(bag_path)) as bag:
        for topic, message, _ in bag.read_messages():
            found = non_finite_values(message, '', nan_ranges)
            if found:
                return topic, found[0]
    return None
