"""Wheel odometry of a differential drive with systematic errors (wheel radii and track width
miscalibrated), random wheel noise and slip episodes, integrated from the robot's true motion."""
import math

import numpy as np


class WheelOdometry:
    """Dead-reckoned pose of base_link in the odom frame (starts at the origin).

    From a true step (travelled distance ds, heading change dtheta) the wheels really travel
    s_r,l = ds +- dtheta * track / 2. The encoders, read with wheel radii off by
    (1 + wheel_radius_error), report s' = s (1 + error) + N(0, wheel_noise^2 |s|), and the
    odometry integrates ds' = (s'_r + s'_l) / 2, dtheta' = (s'_r - s'_l) / (track (1 + track_error)).
    A slip episode (errors.slip_per_metre) adds a travel of its own to both wheels, in the
    direction of motion, over errors.slip_duration: the wheels spin while the robot does not move.
    """

    def __init__(self, errors, rng):
        self.errors = errors
        self.rng = rng
        self.pose = np.zeros(3)
        self.velocity = np.zeros(2)
        self.slip_remaining = 0.0   # m still to be reported by the current slip episode
        self.slip_direction = 1.0
        self.slip_speed = 0.0       # m/s at which the current episode reports it
        self.slips = 0              # episodes so far

    def _slip(self, distance_step, dt):
        """Travel this step adds to each wheel by slipping (m)."""
        e = self.errors
        if e.slip_per_metre <= 0.0:
            return 0.0
        if self.slip_remaining <= 0.0 and self.rng.random() < -math.expm1(-e.slip_per_metre * abs(distance_step)):
            self.slip_remaining = self.rng.uniform(e.slip_distance_min, e.slip_distance_max)
            self.slip_speed = self.slip_remaining / e.slip_duration if e.slip_duration > 0.0 else math.inf
            self.slip_direction = 1.0 if distance_step >= 0.0 else -1.0
            self.slips += 1
        if self.slip_remaining <= 0.0:
            return 0.0
        step = min(self.slip_remaining, self.slip_speed * dt)
        self.slip_remaining -= step
        return self.slip_direction * step

    def update(self, distance_step, heading_step, dt):
        """Integrates one step of true motion (m, rad over dt seconds); returns the new pose."""
        e = self.errors
        half = 0.5 * heading_step * e.track
        right, left = distance_step + half, distance_step - half
        noise = self.rng.standard_normal(2)
        right = right * (1.0 + e.wheel_radius_error_right) + e.wheel_noise * math.sqrt(abs(right)) * noise[0]
        left = left * (1.0 + e.wheel_radius_error_left) + e.wheel_noise * math.sqrt(abs(left)) * noise[1]
        slip = self._slip(distance_step, dt)
        right, left = right + slip, left + slip
        ds = 0.5 * (right + left)
        dtheta = (right - left) / (e.track * (1.0 + e.track_error))
        mid = self.pose[2] + 0.5 * dtheta
        self.pose = self.pose + np.array([ds * math.cos(mid), ds * math.sin(mid), dtheta])
        if dt > 0:
            self.velocity = np.array([ds / dt, dtheta / dt])
        return self.pose.copy()
