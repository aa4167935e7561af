# Installs the Python package under src/ through catkin (do not run directly).
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=['laser_moving_obstacles', 'laser_moving_obstacles.sim', 'laser_moving_obstacles.datasets',
              'laser_moving_obstacles.evaluation', 'laser_moving_obstacles.experiments'],
    package_dir={'': 'src'},
))
