"""Simulator of planar laser scanners (Hokuyo UTM-30LX and others) in 2-D worlds with moving
obstacles, noisy wheel odometry and exact ground truth, for live use and for bags."""
