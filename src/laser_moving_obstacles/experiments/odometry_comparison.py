"""Wheel odometry against laser odometry on one simulated run: the ATE of each against the
simulator's true base_link pose, with the aligned trajectories for the figure."""
from laser_moving_obstacles.evaluation.loaders import read_bag_topics, trajectory_from_messages
from laser_moving_obstacles.evaluation.odometry_error import absolute_trajectory_error, relative_error

WHEEL_ODOMETRY_LABEL = 'wheel odometry'


def read_truth_and_wheel_odometry(simulation_bag):
    """(true base_link Trajectory, wheel odometry Trajectory) of a simulator bag."""
    messages = read_bag_topics(simulation_bag, ['/ground_truth/pose', '/odom'])
    return trajectory_from_messages(messages['/ground_truth/pose']), trajectory_from_messages(messages['/odom'])


def trajectory_errors(truth, estimates):
    """{label: {'ate_m', 'heading_rmse_deg', 'poses', 'drift_percent', 'aligned'}} of each
    estimate ({label: Trajectory}) against the truth; drift is None when the robot barely moves."""
    results = {}
    for label, estimate in estimates.items():
        absolute = absolute_trajectory_error(estimate, truth)
        try:
            drift = relative_error(estimate, truth)['translation_percent']
        except ValueError:
            drift = None
        results[label] = {'ate_m': absolute['rmse_m'], 'heading_rmse_deg': absolute['heading_rmse_deg'],
                          'poses': absolute['poses'], 'drift_percent': drift, 'aligned': absolute['aligned'],
                          'reference': absolute['reference']}
    return results
