"""The real figure-eight recording (sick_figure8_malaga_with_reference.bag): laser odometry with and
without the wheel odometry prior, and the wheel odometry itself, against the reference poses."""
import os

from .pipeline_runs import evaluate_run, process
from .scenarios import LOCALISATION_MODES

FIGURE8_BAG = 'sick_figure8_malaga_with_reference.bag'
FIGURE8_REFERENCE = 'sick_figure8_malaga_reference_tum.txt'


def real_data_directory():
    """../shared/data/real beside the checkout, or $LMO_SHARED/data/real."""
    shared = os.environ.get('LMO_SHARED')
    if not shared:
        checkout = os.path.realpath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))
        shared = os.path.join(os.path.dirname(checkout), 'shared')
    return os.path.join(shared, 'data', 'real')


def figure8_odometry(work_dir, data_dir=None, params=None):
    """{'trajectories': {label: ATE dict}, 'speed': {mode: process_bag figures}} or None when the
    recording is missing."""
    data_dir = data_dir or real_data_directory()
    bag, reference = os.path.join(data_dir, FIGURE8_BAG), os.path.join(data_dir, FIGURE8_REFERENCE)
    if not (os.path.exists(bag) and os.path.exists(reference)):
        return None
    os.makedirs(work_dir, exist_ok=True)
    trajectories, speed = {}, {}
    wheel = evaluate_run(bag, reference, os.path.join(work_dir, 'wheel'), odometry_topics=('/odom',))
    trajectories['wheel odometry'] = wheel['odometry']['odom']
    for mode in LOCALISATION_MODES:
        run_bag = os.path.join(work_dir, 'figure8_%s.bag' % mode.key)
        speed[mode.key] = process(bag, run_bag, mode.process_bag_flags, params)
        metrics = evaluate_run(run_bag, reference, os.path.join(work_dir, mode.key))
        trajectories[mode.label] = metrics['odometry']['laser_odom']
    return {'bag': FIGURE8_BAG, 'reference': FIGURE8_REFERENCE, 'trajectories': trajectories, 'speed': speed}
