"""Lets the experiment tests import the package from the source tree when no workspace is sourced."""
import os
import sys

_SOURCE = os.path.normpath(os.path.join(os.path.dirname(__file__), '..', '..', '..', 'src'))
try:
    import laser_moving_obstacles.experiments  # noqa: F401
except ImportError:
    sys.path.insert(0, _SOURCE)
