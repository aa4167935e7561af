#!/usr/bin/env python3
"""The Debian packages that scripts/demo and scripts/test install: those that provide the
dependencies of package.xml (the one list of them), one per line. A ROS package `foo_msgs` is
Debian's libfoo-msgs-dev and python3-foo-msgs; the others are in DEBIAN_NAMES (rosdep's keys,
resolved as rosdep resolves them on Debian). Usage: debian_packages.py [package.xml]"""
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

DEPENDENCY_TAGS = ('buildtool_depend', 'build_depend', 'depend', 'exec_depend', 'test_depend')

# rosdep key -> Debian packages, where the name is not the generic one of a message package.
DEBIAN_NAMES = {
    'catkin': ['catkin'],
    'roscpp': ['libroscpp-dev'],
    'rospy': ['python3-rospy'],
    'nodelet': ['libnodelet-dev', 'libnodeletlib-dev', 'libnodeletlib-tools'],
    'pluginlib': ['pluginlib-dev'],
    'tf2': ['libtf2-dev'],
    'tf2_ros': ['libtf2-ros-dev', 'python3-tf2-ros', 'tf2-tools'],
    'tf2_geometry_msgs': ['libtf2-geometry-msgs-dev'],
    'rosbag': ['librosbag-dev', 'python3-rosbag'],
    'diagnostic_updater': ['libdiagnostic-updater-dev'],
    'dynamic_reconfigure': ['libdynamic-reconfigure-config-init-mutex-dev', 'python3-dynamic-reconfigure'],
    'message_generation': ['ros-message-generation'],
    'message_runtime': ['ros-message-runtime'],
    'rosgraph_msgs': ['python3-rosgraph-msgs'],
    'rviz': ['rviz'],
    'roslaunch': ['python3-roslaunch'],
    'rostest': ['python3-rostest'],
    'rosunit': ['python3-rosunit'],
    'rosnode': ['python3-rosnode'],
    'rosgraph': ['python3-rosgraph'],
    'eigen': ['libeigen3-dev'],
    'mrpt2': ['libmrpt-slam-dev', 'libmrpt-maps-dev', 'libmrpt-obs-dev'],
    'nanoflann': ['libnanoflann-dev'],
    'gtest': ['libgtest-dev'],
    'benchmark': ['libbenchmark-dev'],
    'python3-catkin-lint': ['catkin-lint'],
    'xvfb': ['xvfb'],
}

# What building and running the scripts takes besides the package's dependencies.
TOOLCHAIN = ['cmake', 'g++', 'make', 'ros-core-dev', 'rosbash']


def dependency_keys(package_xml):
    """The rosdep keys of every dependency tag, in order, once each."""
    keys = []
    for element in ElementTree.parse(package_xml).getroot():
        if element.tag in DEPENDENCY_TAGS and element.text and element.text.strip() not in keys:
            keys.append(element.text.strip())
    return keys


def debian_names(key):
    """The Debian packages for one rosdep key; raises KeyError for a key without a rule."""
    if key in DEBIAN_NAMES:
        return DEBIAN_NAMES[key]
    if key.endswith('_msgs'):
        dashed = key.replace('_', '-')
        return ['lib%s-dev' % dashed, 'python3-%s' % dashed]
    if re.match(r'^python3-[a-z0-9-]+$', key):
        return [key]  # rosdep's python3-* keys are Debian's names
    raise KeyError(key)


def debian_packages(package_xml):
    packages = list(TOOLCHAIN)
    for key in dependency_keys(package_xml):
        packages += [name for name in debian_names(key) if name not in packages]
    return packages


def main(argv):
    package_xml = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), '..', '..', 'package.xml')
    try:
        print('\n'.join(debian_packages(package_xml)))
    except KeyError as error:
        sys.stderr.write('debian_packages.py: %s: no Debian package known for the dependency %s\n' % (package_xml, error))
        return 2
    except (OSError, ElementTree.ParseError) as error:
        sys.stderr.write('debian_packages.py: %s: %s\n' % (package_xml, error))
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
