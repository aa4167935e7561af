"""laser_moving_obstacles: Python tools around the moving obstacle detector.

Subpackages: ``sim`` (Hokuyo UTM-30LX simulator), ``datasets`` (replay of bags, CARMEN logs and
MRPT rawlogs) and ``evaluation`` (RMSE, odometry error, detection statistics, plots). The
generated messages are in ``laser_moving_obstacles.msg``.
"""
