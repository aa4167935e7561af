"""The package installed into a temporary folder (DESTDIR, as a Debian package is staged) runs
from there, with nothing of the checkout or the devel space in its environment: the Python tools
find the package's files (config/default.yaml, the worlds) in share/, and no test node is
installed. Skipped when the catkin build folder is not found."""
import os
import pathlib
import re
import subprocess

import pytest

from laser_moving_obstacles.experiments.pipeline_runs import ProcessBagError, find_process_bag


def build_folder():
    try:
        workspace = pathlib.Path(find_process_bag()).resolve().parents[3]  # devel/lib/PKG/process_bag
    except ProcessBagError:
        return None
    build = workspace / 'build'
    return build if (build / 'CMakeCache.txt').is_file() else None


@pytest.fixture(scope='module')
def installed(tmp_path_factory):
    build = build_folder()
    if build is None:
        pytest.skip('no catkin build folder beside the devel space of process_bag')
    cache = (build / 'CMakeCache.txt').read_text()
    prefix = re.search(r'^CMAKE_INSTALL_PREFIX:PATH=(.*)$', cache, re.MULTILINE).group(1)
    destdir = tmp_path_factory.mktemp('destdir')
    subprocess.run(['cmake', '--install', str(build)], env=dict(os.environ, DESTDIR=str(destdir)), check=True,
                   stdout=subprocess.DEVNULL, timeout=300)
    return pathlib.Path(str(destdir) + prefix)


def clean_environment(prefix, home):
    return {'HOME': str(home), 'PATH': '/usr/bin:/bin', 'ROS_HOME': str(home / 'ros'),
            'ROS_PACKAGE_PATH': '%s/share:/usr/share' % prefix, 'PYTHONPATH': '%s/lib/python3/dist-packages' % prefix,
            'CMAKE_PREFIX_PATH': '%s:/usr' % prefix, 'LD_LIBRARY_PATH': '%s/lib' % prefix}


def run_installed(prefix, tmp_path, tool, *arguments):
    return subprocess.run([str(prefix / 'lib' / 'laser_moving_obstacles' / tool)] + list(arguments),
                          env=clean_environment(prefix, tmp_path), cwd=str(tmp_path), capture_output=True, text=True,
                          timeout=300)


def test_no_test_node_is_installed(installed):
    programs = {path.name for path in (installed / 'lib' / 'laser_moving_obstacles').iterdir()}
    assert not [name for name in programs if name.endswith('.py')], programs
    assert {'process_bag', 'detector_node', 'hokuyo_sim', 'evaluate', 'demo_evaluation'} <= programs


def test_demo_evaluation_runs_with_the_installed_parameters(installed, tmp_path):
    completed = run_installed(installed, tmp_path, 'demo_evaluation', '--out', str(tmp_path / 'demo'), '--duration', '4')
    assert completed.returncode == 0, completed.stderr
    assert 'precision / recall / F1' in completed.stdout


def test_the_simulator_finds_the_installed_worlds(installed, tmp_path):
    completed = run_installed(installed, tmp_path, 'hokuyo_sim', '--world', 'corridor_two_people', '--duration', '1',
                              '--output', str(tmp_path / 'sim.bag'))
    assert completed.returncode == 0, completed.stderr
    assert (tmp_path / 'sim.bag').is_file()
