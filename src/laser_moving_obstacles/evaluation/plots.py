"""Headless PNG plots of an evaluation (matplotlib, Agg backend), and the pieces the other plots
(ground truth, the results page) build on: saving, time panels, trajectories in the plane."""
import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402


def save_figure(figure, path, dpi=110):
    """Writes the figure to the PNG at path and closes it; returns the path."""
    figure.tight_layout()
    figure.savefig(str(path), dpi=dpi)
    plt.close(figure)
    return str(path)


def label_time_panels(panels, ylabels):
    """Stacked panels over a shared time axis: a y label each, a light grid, 'time (s)' under the last."""
    for axes, ylabel in zip(panels, ylabels):
        axes.set_ylabel(ylabel)
        axes.grid(True, alpha=0.3)
    panels[-1].set_xlabel('time (s)')


def draw_trajectories(axes, reference, estimates, linewidth):
    """The reference (thick, black) and the estimates ({label: Trajectory}) in the plane, to scale."""
    axes.plot(reference.xy[:, 0], reference.xy[:, 1], 'k-', linewidth=2, label='ground truth')
    for label, trajectory in estimates.items():
        axes.plot(trajectory.xy[:, 0], trajectory.xy[:, 1], '-', linewidth=linewidth, label=label)
    axes.set_xlabel('x (m)')
    axes.set_ylabel('y (m)')
    axes.set_aspect('equal', adjustable='datalim')
    axes.grid(True, alpha=0.3)


def plot_trajectories(path, reference, estimates):
    """Reference and aligned estimates ({label: Trajectory}) in the plane."""
    figure, axes = plt.subplots(figsize=(6.5, 6))
    draw_trajectories(axes, reference, {label + ' (aligned)': trajectory for label, trajectory in estimates.items()},
                      linewidth=1.2)
    axes.legend()
    return save_figure(figure, path)


def plot_object_counts(path, detections):
    """Number of objects and of MOVING objects per scan (the paper's Figs. 25-27 and 32-33)."""
    start = detections[0].stamp if detections else 0.0
    times = [objects.stamp - start for objects in detections]
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    top.plot(times, [len(objects) for objects in detections], 'b-')
    bottom.plot(times, [int(objects.moving.sum()) for objects in detections], 'r-')
    label_time_panels((top, bottom), ('objects', 'moving objects'))
    return save_figure(figure, path)


def plot_displacements(path, tracks, max_objects=40):
    """Displacement of each tracked object from where it was first seen, in x and y of the fixed
    frame, over time (the paper's Figs. 30-31). ``tracks``: {id: (times, positions N x 2)}."""
    figure, (x_axes, y_axes) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    longest = sorted(tracks.items(), key=lambda item: -len(item[1][0]))[:max_objects]
    for object_id, (times, positions) in longest:
        offsets = positions - positions[0]
        x_axes.plot(times, offsets[:, 0], linewidth=0.9)
        y_axes.plot(times, offsets[:, 1], linewidth=0.9)
    label_time_panels((x_axes, y_axes), ('displacement x (m)', 'displacement y (m)'))
    return save_figure(figure, path)


def plot_precision_recall(path, curve, operating_point=None):
    """Precision against recall as the moving threshold varies, and the detector's own MOVING
    states (``operating_point``: a precision_recall() dict) marked on it."""
    points = [(p['recall'], p['precision'], p['threshold_m']) for p in curve
              if p['recall'] is not None and p['precision'] is not None]
    figure, axes = plt.subplots(figsize=(5.5, 5))
    if points:
        recall, precision, thresholds = np.array(points).T
        axes.plot(recall, precision, 'o-', markersize=4,
                  label='MOVING when the displacement over the window exceeds a threshold')
        # A label every so often, and none closer than 0.06 to the last one labelled.
        labelled = None
        for r, p, t in points:
            if labelled is None or np.hypot(r - labelled[0], p - labelled[1]) > 0.06:
                axes.annotate('%.2f m' % t, (r, p), textcoords='offset points', xytext=(4, -10), fontsize=7)
                labelled = (r, p)
    if operating_point and operating_point.get('recall') is not None and operating_point.get('precision') is not None:
        axes.plot([operating_point['recall']], [operating_point['precision']], 'r*', markersize=14,
                  label='the detector (P %.3f, R %.3f)' % (operating_point['precision'], operating_point['recall']))
    axes.set_xlabel('recall')
    axes.set_ylabel('precision')
    axes.set_xlim(0.0, 1.02)
    axes.set_ylim(0.0, 1.05)
    axes.grid(True, alpha=0.3)
    if axes.get_legend_handles_labels()[0]:
        axes.legend(loc='lower left', fontsize=8)
    return save_figure(figure, path)
