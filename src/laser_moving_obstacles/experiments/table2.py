"""Table 2 of the paper on its scene: per true object, the RMSE of the noisy, the median-filtered and
the simplified measurement against the noise-free one (eqs. 17-18), and the compression. Detected
outlines are attributed to the world's objects (object_matching), so the rows carry the paper's
object numbers 1-10."""
import numpy as np

from laser_moving_obstacles.evaluation.loaders import outlines_in_sensor_frame, read_bag_topics, yaw_of
from laser_moving_obstacles.evaluation.sensor_frame import sensor_to_world
from laser_moving_obstacles.evaluation.simplification import SimplificationTable

from .object_matching import DEFAULT_MATCH_DISTANCE, true_object_of

# The paper's Table 2 (Dekan et al. 2018): object -> RMSE noise, filtered, simplified (mm).
PAPER_TABLE2_MM = {
    1: (8.7854, 5.1281, 0.8164),
    2: (7.2041, 4.2920, 2.9088),
    3: (6.7285, 3.9081, 8.6145),
    4: (9.1140, 5.2429, 3.2143),
    5: (8.4811, 3.9524, 3.9433),
    6: (8.5842, 4.4363, 1.8828),
    7: (7.2627, 4.3350, 3.9111),
    8: (7.0128, 4.1360, 5.6573),
    9: (7.8536, 4.4771, 15.5939),
    10: (6.2734, 3.5564, 4.2818),
}
PAPER_CIRCLE_COMPRESSION = 1080.0 / 24.0   # the circular object: 1080 points to 24 (1:45)

STAMP_DECIMALS = 4   # stamps equal to 0.1 ms are the same scan


def pose_of(pose):
    """(x, y, yaw) of a geometry_msgs/Pose."""
    return np.array([pose.position.x, pose.position.y, yaw_of(pose.orientation)])


def measure_table2(run_bag, simulation_bag, world, median_window=3, max_distance=DEFAULT_MATCH_DISTANCE):
    """Table 2 rows (SimplificationTable.summary() with rows keyed by the world's object ids, each
    with its shape kind and the mean outline edge length) of a detector run over a simulated bag."""
    run = read_bag_topics(run_bag, ['/moving_obstacles'])['/moving_obstacles']
    truth = read_bag_topics(simulation_bag, ['/scan', '/scan_ideal', '/ground_truth/obstacles'])
    by_stamp = {}
    for topic in ('/scan', '/scan_ideal', '/ground_truth/obstacles'):
        for message in truth[topic]:
            by_stamp.setdefault(round(message.header.stamp.to_sec(), STAMP_DECIMALS), {})[topic] = message
    table = SimplificationTable(median_window)
    edges = {}
    for array in run:
        scan_truth = by_stamp.get(round(array.header.stamp.to_sec(), STAMP_DECIMALS), {})
        if len(scan_truth) < 3:
            continue
        sensor_pose = pose_of(scan_truth['/ground_truth/obstacles'].sensor_pose)
        attributed = []
        for _, outline in outlines_in_sensor_frame(array):
            object_id = true_object_of(sensor_to_world(outline, sensor_pose), world.static_objects, max_distance)
            if object_id is None or len(outline) < 2:
                continue
            attributed.append((object_id, outline))
            edges.setdefault(object_id, []).extend(np.linalg.norm(np.diff(outline, axis=0), axis=1))
        measured, ideal = scan_truth['/scan'], scan_truth['/scan_ideal']
        table.add_scan(attributed, np.asarray(measured.ranges, dtype=float), np.asarray(ideal.ranges, dtype=float),
                       measured.angle_min, measured.angle_increment)
    summary = table.summary()
    kinds = {o.id: o.kind for o in world.static_objects}
    for row in summary['objects']:
        row['kind'] = kinds.get(row['id'], '?')
        row['mean_edge_m'] = float(np.mean(edges[row['id']])) if edges.get(row['id']) else None
    summary['scans'] = len(run)
    return summary


def circle_chord_rmse(chord_length, radius):
    """m, RMS distance of a circular arc from its chord (sagitta s = c^2 / 8R; the arc is close to
    a parabola, whose RMS deviation over the chord is s sqrt(8/15))."""
    return chord_length ** 2 / (8.0 * radius) * np.sqrt(8.0 / 15.0)


def compare_with_paper(rows):
    """Per object present in both: the measured and the paper's figures and their differences
    (mm, measured - paper; negative is better for an RMSE)."""
    comparison = []
    for row in rows:
        paper = PAPER_TABLE2_MM.get(row['id'])
        if paper is None:
            continue
        measured = (row['rmse_noise_mm'], row['rmse_filtered_mm'], row['rmse_simplified_mm'])
        comparison.append({
            'id': row['id'], 'kind': row['kind'], 'measured_mm': measured, 'paper_mm': paper,
            'difference_mm': tuple(m - p for m, p in zip(measured, paper)),
            'filtered_over_noise': measured[1] / measured[0] if measured[0] > 0 else None,
            'paper_filtered_over_noise': paper[1] / paper[0],
            'compression': row['compression'], 'mean_edge_m': row['mean_edge_m']})
    return comparison
