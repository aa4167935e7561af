"""The three steps of one simulated run: simulate a world into a bag (the simulator's Python API),
run the detector over it with process_bag, evaluate the output against the bag's ground truth."""
import os
import re
import subprocess
import time

from laser_moving_obstacles.evaluation.evaluate_run import EvaluationOptions, evaluate
from laser_moving_obstacles.sim.bag_output import write_bag
from laser_moving_obstacles.sim.world_file import load_world

PROCESS_BAG_ENV = 'LMO_PROCESS_BAG'
_SPEED_LINE = re.compile(r'(\d+) scans, ([\d.]+) scans/s, ([\d.]+) us/scan median')


class ProcessBagError(RuntimeError):
    """process_bag is missing or failed."""


def find_process_bag():
    """Path of the process_bag executable: $LMO_PROCESS_BAG, else lib/laser_moving_obstacles/ of the
    sourced catkin workspaces (CMAKE_PREFIX_PATH)."""
    explicit = os.environ.get(PROCESS_BAG_ENV)
    if explicit:
        if not os.access(explicit, os.X_OK):
            raise ProcessBagError('%s=%s is not an executable' % (PROCESS_BAG_ENV, explicit))
        return explicit
    for prefix in filter(None, os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep)):
        candidate = os.path.join(prefix, 'lib', 'laser_moving_obstacles', 'process_bag')
        if os.access(candidate, os.X_OK):
            return candidate
    raise ProcessBagError('process_bag not found: build the package and source devel/setup.bash, '
                          'or set %s' % PROCESS_BAG_ENV)


def simulate(world_name, bag_path, duration, seed):
    """Writes duration s of the shipped world (or world file) to bag_path; returns
    {'scans', 'seconds'} and the loaded World."""
    world = load_world(world_name)
    scans, seconds = write_bag(world, str(bag_path), duration, seed)
    return {'scans': scans, 'seconds': seconds}, world


def parse_speed_line(text):
    """{'scans', 'scans_per_s', 'us_per_scan_median'} of process_bag's closing line, or None."""
    matches = _SPEED_LINE.findall(text)
    if not matches:
        return None
    scans, rate, median = matches[-1]
    return {'scans': int(scans), 'scans_per_s': float(rate), 'us_per_scan_median': float(median)}


def process(input_bag, output_bag, flags=(), params=None, executable=None):
    """Runs process_bag; returns its speed figures and the wall time (s)."""
    command = [executable or find_process_bag(), '--input', str(input_bag), '--output', str(output_bag)]
    if params:
        command += ['--params', str(params)]
    command += list(flags)
    begin = time.perf_counter()
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if result.returncode != 0:
        raise ProcessBagError('%s failed (%d): %s' % (' '.join(command), result.returncode,
                                                       result.stderr.strip()[-2000:]))
    speed = parse_speed_line(result.stdout) or {}
    speed['wall_s'] = time.perf_counter() - begin
    speed['command'] = ' '.join(os.path.basename(part) if index == 0 else part
                                for index, part in enumerate(command))
    return speed


def evaluate_run(run_bag, ground_truth_bag, out_dir, odometry_topics=('/laser_odom',), plots=False):
    """The evaluation metrics dict of a run (evaluation.evaluate_run.evaluate)."""
    options = EvaluationOptions(odometry_topics=tuple(odometry_topics), plots=plots)
    return evaluate(str(run_bag), str(ground_truth_bag), str(out_dir), options,
                    command='evaluate --run %s --ground-truth %s --out %s' % (run_bag, ground_truth_bag, out_dir))
