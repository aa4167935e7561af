"""Speed of offline generation: scans per second of the simulation alone and with bag writing."""
import os
import tempfile
import time

from .bag_output import write_bag
from .simulation import Simulator

BENCHMARK_WORLD = 'benchmark_50_shapes'


def benchmark(world, scans=2000, seed=0, batch_size=16):
    """dict with the scan count, shapes, beams, simulated and bag-written scans per second (in
    batches of batch_size scans, as the offline generator runs), and the factor over real time
    of the latter."""
    duration = scans * world.scanner.scan_time
    simulator = Simulator(world, seed)
    times = simulator.scan_times(duration)
    begin = time.perf_counter()
    for first in range(0, len(times), batch_size):
        simulator.step_batch(times[first:first + batch_size])
    simulated = len(times) / (time.perf_counter() - begin)
    with tempfile.TemporaryDirectory() as folder:
        count, seconds = write_bag(world, os.path.join(folder, 'benchmark.bag'), duration, seed,
                                   batch_size=batch_size)
    written = count / seconds
    return {'scans': len(times), 'shapes': len(world.static_objects) + len(world.moving_objects),
            'beams': world.scanner.beams, 'simulated_scans_per_second': simulated,
            'bag_scans_per_second': written, 'real_time_factor': written * world.scanner.scan_time}


def format_benchmark(result):
    """One line for the terminal."""
    return ('%(scans)d scans, %(beams)d beams, %(shapes)d shapes: %(simulated_scans_per_second).0f scans/s '
            'simulated, %(bag_scans_per_second).0f scans/s written to a bag '
            '(%(real_time_factor).1f x real time)' % result)
