"""Where the package's own files are: config/, worlds, rviz/. In a devel space that is the source
folder, in an install space share/laser_moving_obstacles/ (the Python modules are elsewhere then,
so a path relative to this file would not find them)."""
import os

PACKAGE = 'laser_moving_obstacles'


def package_share_dir():
    """The package's folder as ROS knows it (rospkg), else the source folder this module is in."""
    try:
        import rospkg
        return rospkg.RosPack().get_path(PACKAGE)
    except Exception:  # no ROS environment (rospkg missing, or ROS_PACKAGE_PATH without the package)
        return os.path.realpath(os.path.join(os.path.dirname(__file__), '..', '..'))


def default_params_file():
    """config/default.yaml: the nodelet's defaults."""
    return os.path.join(package_share_dir(), 'config', 'default.yaml')
