"""Errors and skip reports of the dataset readers."""
from dataclasses import dataclass


class DatasetError(Exception):
    """A dataset that cannot be read; the message names the file and the line or record."""

    def __init__(self, path, location, reason):
        self.path = str(path)
        self.location = location
        self.reason = reason
        where = '%s: %s' % (self.path, location) if location else self.path
        super().__init__('%s: %s' % (where, reason))


@dataclass(frozen=True)
class SkippedRecord:
    """A record left out of a partly corrupt dataset."""

    location: str   # e.g. "line 12" or "entry 40"
    reason: str

    def __str__(self):
        return '%s: %s' % (self.location, self.reason)


def summarize_skipped(skipped, limit=5):
    """One line saying how many records were skipped and the first `limit` of them."""
    if not skipped:
        return 'no record skipped'
    shown = '; '.join(str(record) for record in skipped[:limit])
    more = '' if len(skipped) <= limit else '; and %d more' % (len(skipped) - limit)
    return 'skipped %d record(s): %s%s' % (len(skipped), shown, more)
