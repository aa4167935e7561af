"""Scanner presets: geometry and timing from their datasheets, and a scan of each in one world."""
import math

import numpy as np
import pytest

from laser_moving_obstacles.sim.scanner_presets import PRESETS
from laser_moving_obstacles.sim.simulation import Simulator
from laser_moving_obstacles.sim.world_file import parse_world

ROOM = '''\
robot: {start: {x: 0.5, y: 0.2, yaw: 0.3}}
static:
  - {type: wall, points: [[-3, -2], [3, -2], [3, 2], [-3, 2]], closed: true}
  - {type: circle, center: [1.5, 0.5], radius: 0.2}
'''

# (beams, field of view in deg, scan time in s, range_max in m)
DATASHEET = {'utm30lx': (1081, 270.0, 0.025, 30.0), 'urg04lx': (683, 682 * 360 / 1024, 0.1, 5.6),
             'lms111': (541, 270.0, 0.02, 20.0), 'rplidar_a1': (360, 359.0, 1 / 5.5, 12.0),
             'wheelchair_768': (768, 767 * 360 / 1024, 1 / 7.5, 11.0)}


@pytest.mark.parametrize('name', sorted(PRESETS))
def test_preset_geometry_and_timing(name):
    beams, field_of_view, scan_time, range_max = DATASHEET[name]
    scanner = PRESETS[name]
    assert scanner.beams == beams
    assert math.degrees(scanner.angle_max - scanner.angle_min) == pytest.approx(field_of_view, abs=0.2)
    assert scanner.scan_time == pytest.approx(scan_time)
    assert scanner.range_max == range_max
    # the sweep fits in one scan period
    assert (scanner.beams - 1) * scanner.time_increment < scanner.scan_time


@pytest.mark.parametrize('name', sorted(PRESETS))
def test_every_preset_scans_the_same_room(name):
    world = parse_world(ROOM, 'room.yaml', preset=name)
    frame = Simulator(world, seed=1).step(0.0)
    assert len(frame.ranges) == PRESETS[name].beams
    finite = np.isfinite(frame.ideal_ranges)
    # the room closes all around: every beam hits it, no farther than its farthest corner
    corners = np.array([[-3, -2], [3, -2], [3, 2], [-3, 2]]) - frame.sensor_pose[:2]
    assert finite.all() and frame.ideal_ranges.max() <= np.hypot(*corners.T).max() + 1e-9
    noisy = np.isfinite(frame.ranges)
    assert noisy.mean() > 0.95
    error = np.abs(frame.ranges[noisy] - frame.ideal_ranges[noisy])
    assert np.median(error) < 3 * PRESETS[name].sigma(frame.ideal_ranges[noisy]).max()
