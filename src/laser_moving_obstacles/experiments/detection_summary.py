"""The few detection figures the results page and the demo print, taken from an evaluation's
metrics dict (evaluation.detection.evaluate_detection)."""


def detection_summary(metrics):
    """{'precision', 'recall', 'f1', 'report_precision', 'gate_m', 'mota', 'id_switches', 'latency_mean_s',
    'onsets_detected', 'onsets', 'coverage', 'false_moving_per_1000_static_scans', 'static_scans',
    'velocity_rmse_m_per_s'}; values are None where the run does not define them."""
    detection = metrics.get('detection')
    if not detection:
        return None
    first = detection['precision_recall'][0]
    latency, static = detection['latency'], detection['static_scenes']
    return {'gate_m': first['gate_m'], 'precision': first['precision'], 'recall': first['recall'],
            'f1': first['f1'], 'report_precision': first.get('report_precision'),
            'mota': detection['clear_mot']['mota'],
            'id_switches': detection['clear_mot']['id_switches'],
            'latency_mean_s': latency['mean_s'], 'onsets_detected': latency['detected_onsets'],
            'onsets': latency['onsets'], 'coverage': detection['coverage']['coverage'],
            'false_moving_per_1000_static_scans': static['per_1000_scans'],
            'static_scans': static['static_scans'],
            'velocity_rmse_m_per_s': detection['velocity']['rmse_m_per_s']}
