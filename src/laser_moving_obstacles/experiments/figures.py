"""PNG figures of the results page: the paper's Figs. 25-33 equivalents, Table 2 against the
paper, and the trajectories (matplotlib, Agg backend)."""
import numpy as np

from laser_moving_obstacles.evaluation.plots import draw_trajectories, label_time_panels, plt, save_figure

from .run_series import step_displacements

MODE_STYLES = {'wheel_prior': 'b-', 'laser_only': 'r-'}
DPI = 100  # resolution of the results page's PNGs (the evaluation report's are 110 dpi)


def plot_counts_per_experiment(path, experiments, series, attribute, ylabel):
    """One panel per experiment, one line per localisation mode: objects (Figs. 25-27) or MOVING
    objects (Figs. 32-33) per scan. series: {(experiment key, mode key): RunSeries}."""
    figure, panels = plt.subplots(len(experiments), 1, figsize=(8, 2.2 * len(experiments)), sharex=True)
    panels = np.atleast_1d(panels)
    for panel, experiment in zip(panels, experiments):
        for (key, mode), run in sorted(series.items()):
            if key == experiment.key:
                panel.plot(run.times, getattr(run, attribute), MODE_STYLES.get(mode, 'k-'), linewidth=0.9,
                           label=mode.replace('_', ' '))
        panel.set_title('%s (paper %s)' % (experiment.title, experiment.paper_figures), fontsize=9)
    label_time_panels(panels, [ylabel] * len(panels))
    panels[0].legend(fontsize=8, loc='upper right')
    return save_figure(figure, path, DPI)


def plot_step_displacements(path, tracks, title):
    """Displacement of every object between consecutive measurements, x and y (Figs. 28-29)."""
    figure, (x_axes, y_axes) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for times, steps in step_displacements(tracks).values():
        x_axes.plot(times, steps[:, 0], '.', markersize=1.5)
        y_axes.plot(times, steps[:, 1], '.', markersize=1.5)
    x_axes.set_title(title, fontsize=9)
    label_time_panels((x_axes, y_axes), ('step x (m)', 'step y (m)'))
    return save_figure(figure, path, DPI)


def plot_table2(path, comparison):
    """Measured and published RMSE per object of Table 2 (noise, filtered, simplified)."""
    ids = [row['id'] for row in comparison]
    positions = np.arange(len(ids))
    figure, panels = plt.subplots(1, 3, figsize=(11, 3.4), sharey=False)
    for column, (panel, name) in enumerate(zip(panels, ('noise', 'filtered', 'simplified'))):
        panel.bar(positions - 0.2, [row['measured_mm'][column] for row in comparison], 0.4, label='this package')
        panel.bar(positions + 0.2, [row['paper_mm'][column] for row in comparison], 0.4, label='paper')
        panel.set_xticks(positions)
        panel.set_xticklabels([str(i) for i in ids])
        panel.set_xlabel('object')
        panel.set_title('RMSE %s (mm)' % name, fontsize=9)
        panel.grid(True, axis='y', alpha=0.3)
    panels[0].legend(fontsize=8)
    return save_figure(figure, path, DPI)


def plot_trajectories(path, reference, aligned, title):
    """Ground truth and aligned estimates ({label: Trajectory}) in the plane."""
    figure, axes = plt.subplots(figsize=(6, 5))
    draw_trajectories(axes, reference, aligned, linewidth=1.1)
    axes.set_title(title, fontsize=9)
    axes.legend(fontsize=8)
    return save_figure(figure, path, DPI)
