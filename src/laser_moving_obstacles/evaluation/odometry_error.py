"""Odometry error: absolute trajectory RMSE after SE(2) alignment and relative error per distance."""
import numpy as np

from .trajectory import align_se2, associate, wrap_angle

DEFAULT_MAX_TIME_DIFFERENCE = 0.02   # s, stamps closer than this are the same instant
DEFAULT_SEGMENT_LENGTH = 1.0         # m, travelled distance of the relative error segments


def absolute_trajectory_error(estimate, truth, max_time_difference=DEFAULT_MAX_TIME_DIFFERENCE):
    """ATE: RMSE of the positions after the SE(2) alignment of the estimate onto the truth.
    Returns a dict with the RMSE (m), mean, max, heading RMSE (deg), the transform and pose count."""
    estimate_indices, truth_indices = associate(estimate, truth, max_time_difference)
    if len(estimate_indices) < 2:
        raise ValueError('only %d poses share a stamp (within %g s) with the ground truth'
                         % (len(estimate_indices), max_time_difference))
    matched, reference = estimate.subset(estimate_indices), truth.subset(truth_indices)
    rotation, translation = align_se2(matched.xy, reference.xy)
    aligned = matched.transformed(rotation, translation)
    errors = np.linalg.norm(aligned.xy - reference.xy, axis=1)
    heading = np.degrees(wrap_angle(aligned.yaw - reference.yaw))
    return {
        'rmse_m': float(np.sqrt(np.mean(errors ** 2))),
        'mean_m': float(errors.mean()),
        'max_m': float(errors.max()),
        'heading_rmse_deg': float(np.sqrt(np.mean(heading ** 2))),
        'poses': int(len(errors)),
        'alignment': {'rotation_rad': rotation, 'translation_m': [float(v) for v in translation]},
        'aligned': aligned,
        'reference': reference,
    }


def _relative_pose(xy, yaw, i, j):
    c, s = np.cos(yaw[i]), np.sin(yaw[i])
    delta = xy[j] - xy[i]
    return np.array([c * delta[0] + s * delta[1], -s * delta[0] + c * delta[1]]), wrap_angle(yaw[j] - yaw[i])


def relative_error(estimate, truth, segment_length=DEFAULT_SEGMENT_LENGTH,
                   max_time_difference=DEFAULT_MAX_TIME_DIFFERENCE):
    """Drift over segments of ``segment_length`` metres travelled (truth): for every start pose, the
    error of the estimated relative motion to the first pose at least that far along the path.
    Returns the mean translation error in % of the distance and the rotation error in deg/m."""
    estimate_indices, truth_indices = associate(estimate, truth, max_time_difference)
    matched, reference = estimate.subset(estimate_indices), truth.subset(truth_indices)
    travelled = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(reference.xy, axis=0), axis=1))])
    translation_errors, rotation_errors, distances = [], [], []
    for start in range(len(reference)):
        end = int(np.searchsorted(travelled, travelled[start] + segment_length))
        if end >= len(reference):
            break
        distance = travelled[end] - travelled[start]
        true_step, true_turn = _relative_pose(reference.xy, reference.yaw, start, end)
        step, turn = _relative_pose(matched.xy, matched.yaw, start, end)
        translation_errors.append(np.linalg.norm(step - true_step) / distance)
        rotation_errors.append(abs(float(wrap_angle(turn - true_turn))) / distance)
        distances.append(distance)
    if not translation_errors:
        raise ValueError('the ground truth travels less than the segment length %g m' % segment_length)
    return {
        'translation_percent': 100.0 * float(np.mean(translation_errors)),
        'rotation_deg_per_m': float(np.degrees(np.mean(rotation_errors))),
        'segment_length_m': segment_length,
        'segments': len(translation_errors),
        'distance_travelled_m': float(travelled[-1]),
    }
