"""scripts/lib/debian_packages.py: the Debian packages the scripts install come from package.xml,
every dependency has one, and each exists on this release."""
import os
import shutil
import subprocess
import sys

import pytest

REPOSITORY = os.path.realpath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))
SCRIPT = os.path.join(REPOSITORY, 'scripts', 'lib', 'debian_packages.py')
sys.path.insert(0, os.path.dirname(SCRIPT))
import debian_packages  # noqa: E402


def test_every_dependency_of_package_xml_has_debian_packages():
    package_xml = os.path.join(REPOSITORY, 'package.xml')
    keys = debian_packages.dependency_keys(package_xml)
    assert 'mrpt2' in keys and 'rospy' in keys
    packages = debian_packages.debian_packages(package_xml)
    for key in keys:
        assert set(debian_packages.debian_names(key)) <= set(packages), key
    assert len(packages) == len(set(packages))


@pytest.mark.skipif(shutil.which('apt-cache') is None, reason='no apt-cache on this machine')
def test_each_package_exists_on_this_release():
    packages = debian_packages.debian_packages(os.path.join(REPOSITORY, 'package.xml'))
    known = subprocess.run(['apt-cache', 'show', '--no-all-versions'] + packages, capture_output=True, text=True)
    names = {line.split(':', 1)[1].strip() for line in known.stdout.splitlines() if line.startswith('Package:')}
    assert sorted(set(packages) - names) == []


def test_a_dependency_without_a_rule_is_named(tmp_path):
    package_xml = tmp_path / 'package.xml'
    package_xml.write_text('<package format="3"><name>x</name><depend>roscpp</depend>'
                           '<depend>some_unknown_library</depend></package>')
    completed = subprocess.run([sys.executable, SCRIPT, str(package_xml)], capture_output=True, text=True)
    assert completed.returncode == 2
    assert 'some_unknown_library' in completed.stderr and completed.stderr.count('\n') == 1
