"""The one-line progress of long jobs: rate-limited, always the last step, silent when quiet."""
import io

from laser_moving_obstacles.progress import Progress


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


def test_lines_at_most_every_few_seconds_and_for_the_last_step():
    clock, stream = Clock(), io.StringIO()
    progress = Progress('tool', total=4, every=5.0, stream=stream, monotonic=clock)
    for seconds, what in ((1.0, 'a'), (2.0, 'b'), (7.0, 'c'), (8.0, 'd')):
        clock.now = seconds
        progress.step(what)
    assert stream.getvalue().splitlines() == ['tool: 1/4 a (0:01 elapsed)', 'tool: 3/4 c (0:07 elapsed)',
                                              'tool: 4/4 d (0:08 elapsed)']


def test_quiet_writes_nothing():
    stream = io.StringIO()
    progress = Progress('tool', total=2, quiet=True, stream=stream)
    progress.step('a')
    progress.step('b')
    progress.report('c', force=True)
    assert stream.getvalue() == ''


def test_a_delayed_first_line_keeps_a_short_job_silent():
    clock, stream = Clock(), io.StringIO()
    progress = Progress('evaluate', every=5.0, stream=stream, monotonic=clock, delay_first=True)
    for seconds, stage in ((0.0, 'reading'), (3.0, 'matching'), (6.0, 'plots')):
        clock.now = seconds
        progress.report(stage)
    assert stream.getvalue().splitlines() == ['evaluate: plots (0:06 elapsed)']
