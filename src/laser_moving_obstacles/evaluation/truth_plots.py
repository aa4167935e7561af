"""Plots to check made ground truth by eye (matplotlib, Agg): the background against a few scans,
the foreground over beams and time, and the truth tracks in the plane and over time."""
import numpy as np

from .plots import plt, save_figure
from .sensor_frame import sensor_to_world

MOVING_COLOUR, STILL_COLOUR = 'tab:red', 'tab:blue'


def busiest_scans(foreground, wanted):
    """Up to ``wanted`` scans spread over the recording: in each of as many equal stretches of
    it, the scan with the most foreground returns."""
    stretches = np.array_split(np.arange(len(foreground)), min(wanted, len(foreground)))
    return [int(part[np.argmax(foreground[part].sum(axis=1))]) for part in stretches if len(part)]


def plot_background(path, series, background, truth, scans=4):
    """Per chosen scan (``busiest_scans``), in the sensor frame: the background (grey), the
    scan's returns (black), its foreground (orange) and the truth objects (circles: red moving,
    blue still; crosses where hidden or undecided), with their ids."""
    chosen = busiest_scans(truth.foreground, scans)
    figure, axes = plt.subplots(1, len(chosen), figsize=(4.5 * len(chosen), 4.5), squeeze=False)
    with np.errstate(invalid='ignore'):
        back = _background_points(series, background)
    for axis, index in zip(axes[0], chosen):
        points = series.points(index)
        axis.plot(back[:, 0], back[:, 1], '.', color='0.75', markersize=3, label='background')
        axis.plot(points[:, 0], points[:, 1], 'k.', markersize=2, label='scan')
        fore = points[truth.foreground[index]]
        axis.plot(fore[:, 0], fore[:, 1], '.', color='tab:orange', markersize=4, label='foreground')
        _annotate_truth(axis, truth, index)
        axis.plot(0, 0, 'k^')
        axis.set_title('scan %d (%.1f s)' % (index, series.stamps[index] - series.stamps[0]))
        axis.set_aspect('equal', adjustable='datalim')
        axis.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7, loc='lower left')
    return save_figure(figure, path)


def _background_points(series, background):
    angles = series.angle_min + series.angle_increment * np.arange(len(background))
    return np.column_stack([background * np.cos(angles), background * np.sin(angles)])


def _annotate_truth(axis, truth, index):
    for _, object_id, x, y, moving, beams in (row for row in truth.rows if row[0] == index):
        colour = MOVING_COLOUR if moving else STILL_COLOUR
        axis.plot(x, y, 'o' if beams else 'x', markerfacecolor='none', color=colour, markersize=10)
        axis.annotate(str(object_id), (x, y), xytext=(5, 5), textcoords='offset points', fontsize=8)


def plot_foreground(path, series, truth):
    """Ranges over beam and scan (colour), the foreground returns in red on top: moving people
    draw slanted strokes, and anything horizontal in red is a static thing taken as foreground."""
    figure, axis = plt.subplots(figsize=(12, 6))
    image = axis.imshow(np.where(np.isfinite(series.ranges), series.ranges, np.nan).T, aspect='auto',
                        origin='lower', cmap='Greys', interpolation='nearest')
    scans, beams = np.nonzero(truth.foreground)
    axis.plot(scans, beams, ',', color='red')
    figure.colorbar(image, ax=axis, label='range (m)')
    axis.set_xlabel('scan')
    axis.set_ylabel('beam')
    return save_figure(figure, path)


def plot_tracks_plane(path, truth):
    """Where every track was seen, in the fixed frame: red where moving, blue where still, grey
    crosses for tracks too short to tell (written still); ids at the start of longer tracks."""
    figure, axis = plt.subplots(figsize=(7, 7))
    for track in truth.tracks:
        positions, moving = np.array(track.positions), track.moving
        axis.plot(positions[:, 0], positions[:, 1], '-', color='0.8', linewidth=0.6)
        for flag, colour in ((1, MOVING_COLOUR), (0, STILL_COLOUR)):
            chosen = positions[moving == flag]
            axis.plot(chosen[:, 0], chosen[:, 1], '.', color=colour, markersize=3)
        undecided = positions[moving < 0]
        axis.plot(undecided[:, 0], undecided[:, 1], 'x', color='0.5', markersize=4)
        if len(positions) > 5:
            axis.annotate(str(track.id), positions[0], fontsize=7)
    axis.plot(0, 0, 'k^')
    axis.set_xlabel('x (m)')
    axis.set_ylabel('y (m)')
    axis.set_aspect('equal', adjustable='datalim')
    axis.grid(True, alpha=0.3)
    return save_figure(figure, path)


def plot_tracks_time(path, truth):
    """x, y and speed of every track over time, red where moving, blue where still."""
    figure, axes = plt.subplots(3, 1, figsize=(12, 8), sharex=True)
    start = truth.stamps[0] if len(truth.stamps) else 0.0
    for track in truth.tracks:
        times, positions = np.array(track.stamps) - start, np.array(track.positions)
        values = (positions[:, 0], positions[:, 1], track.speeds)
        for axis, value in zip(axes, values):
            axis.plot(times, value, '-', color='0.8', linewidth=0.6)
            for flag, colour in ((1, MOVING_COLOUR), (0, STILL_COLOUR)):
                axis.plot(times[track.moving == flag], value[track.moving == flag], '.', color=colour, markersize=2)
    for axis, label in zip(axes, ('x (m)', 'y (m)', 'speed (m/s)')):
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.3)
    axes[-1].set_xlabel('time (s)')
    return save_figure(figure, path)


def plot_free_space_map(path, grid, series, poses, truth):
    """The map of a moving robot's recording: share of hits per cell (dark: seen through, yellow:
    structure), the sensor path (blue), the foreground returns (red) and the truth tracks (lines)."""
    observed = grid.hits + grid.passes
    share = np.where(observed > 0, grid.hits / np.maximum(observed, 1), np.nan)
    extent = [grid.origin[0], grid.origin[0] + grid.hits.shape[1] * grid.resolution,
              grid.origin[1], grid.origin[1] + grid.hits.shape[0] * grid.resolution]
    figure, axis = plt.subplots(figsize=(9, 9))
    image = axis.imshow(share, origin='lower', extent=extent, cmap='viridis', vmin=0.0, vmax=1.0)
    fore = [sensor_to_world(series.points(i)[truth.foreground[i]], pose) for i, pose in enumerate(poses)]
    fore = np.vstack(fore + [np.zeros((0, 2))])
    axis.plot(fore[:, 0], fore[:, 1], '.', color='red', markersize=2)
    path_xy = np.array(poses).reshape(-1, 3)
    axis.plot(path_xy[:, 0], path_xy[:, 1], '-', color='tab:blue', linewidth=0.7)
    for track in truth.tracks:
        positions = np.array(track.positions)
        axis.plot(positions[:, 0], positions[:, 1], '-', color=MOVING_COLOUR if (track.moving == 1).any() else 'white',
                  linewidth=1.0)
    figure.colorbar(image, ax=axis, label='hits / (hits + passes)')
    axis.set_xlabel('x (m)')
    axis.set_ylabel('y (m)')
    axis.set_aspect('equal')
    return save_figure(figure, path)
