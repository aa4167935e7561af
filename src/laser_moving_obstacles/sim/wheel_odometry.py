"""Wheel odometry of a differential drive with systematic errors (wheel radii and track width
miscalibrated) and random wheel slip, integrated from the robot's true motion."""
import math

import numpy as np


class WheelOdometry:
    """Dead-reckoned pose of base_link in the odom frame (starts at the origin).

    From a true step (travelled distance ds, heading change dtheta) the wheels really travel
    s_r,l = ds +- dtheta * track / 2. The encoders, read with wheel radii off by
    (1 + wheel_radius_error), report s' = s (1 + error) + N(0, wheel_noise^2 |s|), and the
    odometry integrates ds' = (s'_r + s'_l) / 2, dtheta' = (s'_r - s'_l) / (track (1 + track_error)).
    """

    def __init__(self, errors, rng):
        self.errors = errors
        self.rng = rng
        self.pose = np.zeros(3)
        self.velocity = np.zeros(2)

    def update(self, distance_step, heading_step, dt):
        """Integrates one step of true motion (m, rad over dt seconds); returns the new pose."""
        e = self.errors
        half = 0.5 * heading_step * e.track
        right, left = distance_step + half, distance_step - half
        noise = self.rng.standard_normal(2)
        right = right * (1.0 + e.wheel_radius_error_right) + e.wheel_noise * math.sqrt(abs(right)) * noise[0]
        left = left * (1.0 + e.wheel_radius_error_left) + e.wheel_noise * math.sqrt(abs(left)) * noise[1]
        ds = 0.5 * (right + left)
        dtheta = (right - left) / (e.track * (1.0 + e.track_error))
        mid = self.pose[2] + 0.5 * dtheta
        self.pose = self.pose + np.array([ds * math.cos(mid), ds * math.sin(mid), dtheta])
        if dt > 0:
            self.velocity = np.array([ds / dt, dtheta / dt])
        return self.pose.copy()
