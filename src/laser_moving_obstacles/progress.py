"""A one-line progress report for long jobs: ``TOOL: 3/41 what (0:42 elapsed)`` on stderr, at most
every few seconds and once at the end; nothing when quiet."""
import sys
import time


class Progress:
    def __init__(self, tool, total=None, quiet=False, every=5.0, stream=None, monotonic=time.monotonic,
                 delay_first=False):
        self.tool = tool
        self.total = total
        self.quiet = quiet
        self.every = every  # s of wall time between two lines
        self.stream = stream or sys.stderr
        self.monotonic = monotonic
        self.begin = monotonic()
        self.last_line = self.begin if delay_first else None  # delay_first: silent for `every` s
        self.done = 0

    def _elapsed(self):
        seconds = int(self.monotonic() - self.begin)
        return '%d:%02d elapsed' % (seconds // 60, seconds % 60)

    def report(self, what, force=False):
        """Writes `what` with the count and the elapsed time, unless a line was written less than
        `every` s ago (or quiet)."""
        if self.quiet:
            return
        now = self.monotonic()
        if not force and self.last_line is not None and now - self.last_line < self.every:
            return
        self.last_line = now
        count = '%d/%d ' % (self.done, self.total) if self.total else ''
        self.stream.write('%s: %s%s (%s)\n' % (self.tool, count, what, self._elapsed()))
        self.stream.flush()

    def step(self, what):
        """One more item done; reported now if due, and always for the last."""
        self.done += 1
        self.report(what, force=self.total is not None and self.done >= self.total)
