"""The package passes catkin_lint at its strictest warning level (-W2), when catkin_lint (Debian
package catkin-lint) is installed.

Two findings are about the checkout, not the package, and are allowed: the folder's name (a
clone may be called anything; in the workspace it is linked as laser_moving_obstacles), and the
developer commands scripts/demo, scripts/test, scripts/benchmark... that run from the checkout
and are not installed (scripts/tools, which are, must be), and the memory soak that
scripts/benchmark --soak runs, built with the tests like the other benchmarks."""
import json
import os
import shutil
import subprocess

import pytest

PACKAGE_DIR = os.path.realpath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))


def allowed(finding):
    if finding['id'] == 'PACKAGE_PATH_NAME':
        return True
    if finding['id'] == 'UNINSTALLED_SCRIPT':
        path = finding['text'].split("'")[1]
        return os.path.dirname(path) == 'scripts'
    if finding['id'] == 'UNINSTALLED_TARGET':
        return "'memory_soak'" in finding['text']
    return False


@pytest.mark.skipif(shutil.which('catkin_lint') is None, reason='catkin_lint is not installed (apt-get install catkin-lint)')
def test_catkin_lint_finds_nothing():
    run = subprocess.run(['catkin_lint', '-W2', '--json', PACKAGE_DIR], capture_output=True, text=True, timeout=120)
    report = json.loads(run.stdout)
    findings = [finding for level in ('errors', 'warnings', 'notices') for finding in report[level]]
    problems = ['%s: %s' % (finding['id'], finding['text']) for finding in findings if not allowed(finding)]
    assert problems == []
