"""How every tool of the package fails: one line ``TOOL: FILE[:LINE]: what is wrong`` on stderr,
exit status 2, no traceback and no usage text."""
import argparse
import sys


def one_line(error):
    """An input error on one line: an OSError as ``FILE: reason``, any other error as its message
    with line breaks turned into "; "."""
    if isinstance(error, OSError) and error.strerror:
        return '%s: %s' % (error.filename, error.strerror) if error.filename else error.strerror
    return '; '.join(part.strip() for part in str(error).splitlines() if part.strip())


def report_failure(tool, error, stream=None):
    """Writes ``TOOL: what is wrong`` for `error` to `stream` (stderr); returns the exit status 2."""
    (stream or sys.stderr).write('%s: %s\n' % (tool, one_line(error)))
    return 2


class ArgumentParser(argparse.ArgumentParser):
    """argparse's parser whose errors are one line, ``TOOL: argument --x: what is wrong (--help
    for usage)``, and exit status 2."""

    def error(self, message):
        self.exit(2, '%s: %s (--help for usage)\n' % (self.prog, message))
