"""What evaluate prints and plots for a person: figures rounded to what they mean, and the
detector's operating point on the precision-recall curve."""
import matplotlib.pyplot as plt

from laser_moving_obstacles.evaluation import plots
from laser_moving_obstacles.evaluation.evaluate_cli import summary_lines


def detection_metrics():
    first = {'gate_m': 0.5, 'precision': 0.9559968847352025, 'recall': 0.7963023029516705,
             'f1': 0.8688727658821447, 'report_precision': 0.9785825545171339}
    return {'detection': {'precision_recall': [first], 'clear_mot': {'mota': 0.7337009406422316},
                          'static_scenes': {'per_1000_scans': 64.36781609195403, 'false_moving': 28,
                                            'static_scans': 435}}}


def test_the_console_shows_three_decimals():
    lines = summary_lines(detection_metrics())
    assert lines[0] == ('moving objects (gate 0.50 m): precision 0.956, recall 0.796, F1 0.869; MOTA 0.734; '
                        'MOVING reports on a moving object 0.979')
    assert lines[1] == 'false MOVING per 1000 scans without motion: 64.4 (28 MOVING reports in 435 scans)'


def test_the_curve_has_a_legend_and_the_operating_point(tmp_path, monkeypatch):
    figures = []
    monkeypatch.setattr(plots, 'save_figure', lambda figure, path, dpi=None: figures.append(figure) or str(path))
    curve = [{'recall': 0.95 - 0.1 * k, 'precision': 0.4 + 0.1 * k, 'threshold_m': 0.02 * (k + 1)} for k in range(6)]
    plots.plot_precision_recall(tmp_path / 'pr.png', curve, {'precision': 0.956, 'recall': 0.796})
    axes = figures[0].axes[0]
    labels = [text.get_text() for text in axes.get_legend().get_texts()]
    assert labels[1] == 'the detector (P 0.956, R 0.796)'
    star = axes.get_lines()[1]
    assert list(star.get_xdata()) == [0.796] and list(star.get_ydata()) == [0.956]
    plt.close(figures[0])


def test_the_console_names_the_most_frequent_errors():
    metrics = detection_metrics()
    metrics['detection']['errors'] = {
        'gate_m': 0.5,
        'missed': [{'what': 'STATIC displacement', 'count': 408}, {'what': 'UNKNOWN too young', 'count': 194},
                   {'what': 'STATIC parts', 'count': 36}, {'what': 'STATIC static surface', 'count': 9}],
        'false_moving': [{'reason': 'MOVING parts', 'count': 84}]}
    lines = summary_lines(metrics)
    assert lines[-2] == 'missed, nearest report: 408 STATIC displacement, 194 UNKNOWN too young, 36 STATIC parts, ...'
    assert lines[-1] == 'false MOVING, by reason: 84 MOVING parts'
