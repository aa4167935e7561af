"""hokuyo_sim --world on mutated world files: every mutant either fails the standard way (one line
``hokuyo_sim: FILE[:LINE]: what is wrong``, exit status 2, no traceback, no warning) or is
simulated without a warning into a bag with no NaN or infinity (infinite ranges aside), its
robot and obstacles finite over the world's whole duration, within SECONDS_PER_RUN.

MUTANTS_PER_WORLD mutants (file_mutations.mutants, seed SEED) of each shipped world run in this
process: the script is ``sys.exit(main())``, so an exception escaping main() is the traceback it
would print. 240 mutants in about 6 s; a longer run, 30 times as many and other ones:
``LMO_MUTANT_FACTOR=30 LMO_MUTANT_SEED=1 python3 -m pytest -q -p no:cacheprovider
test/python/tools/test_world_file_mutants.py`` (7 200 mutants, about 2 minutes)."""
import numpy as np
import pytest

from laser_moving_obstacles.sim import cli
from laser_moving_obstacles.sim.world_file import load_world

from file_mutations import mutants, run_size
from tool_runs import REPOSITORY, assert_standard_failure, non_finite_in_bag, run_in_process

WORLDS = sorted((REPOSITORY / 'config' / 'worlds').glob('*.yaml'))
MUTANTS_PER_WORLD = 30
SEED = 11
SIMULATED_SECONDS = '0.1'
SECONDS_PER_RUN = 20.0  # the slowest clean world, benchmark_50_shapes, takes about 1 s

# A small world whose every feature a regression case below breaks.
SMALL_WORLD = '''name: small
duration: 2.0
scanner:
  preset: utm30lx
odometry: {track_error: 0.01}
robot:
  start: {x: 0.0, y: 0.0, yaw: 0.0}
  turn_rate: 0.5
  waypoints:
    - {x: 1.0, y: 0.5, speed: 0.5}
static:
  - {type: wall, points: [[-1.0, 2.0], [3.0, 2.0]]}
moving:
  - type: person
    start: 0.5
    waypoints:
      - {x: 0.5, y: 1.0}
      - {x: 2.0, y: 1.0, speed: 1.0}
'''

# (text replaced in SMALL_WORLD, replacement, what the line says after the file's name): mutants
# that gave a traceback, a message of several lines, warnings, MemoryError or NaN output before
# the reader refused them.
PARAMETERS = 'utm30lx\n  parameters: '
REGRESSIONS = [
    ('name: small', 'name: ' + '[' * 3000 + ']' * 3000, ':1: not valid YAML: nested more than 100 levels deep'),
    ('name: small', 'name: ' + '{a: ' * 3000 + '1' + '}' * 3000, ':1: not valid YAML: nested more than 100'),
    ('name: small', '? [a, b]\n: 1', ':1: not valid YAML: a key must be a single value'),
    ('duration: 2.0', 'duration: ' + '9' * 5000, ':2: not valid YAML: cannot read'),
    ('start: 0.5', 'start: 2001-13-45', ':15: not valid YAML: cannot read'),
    ('name: small', 'name: sm\x13all', ':1: not valid YAML: character #x0013'),
    ('name: small', 'extends: |\n  text', ':1: extends: text; : no such world file'),
    ('duration: 2.0', 'duration: 4294967297', ':2: duration: must be at most 3600'),
    ('duration: 2.0', 'duration: 0x7fffffff', ':2: duration: must be at most 3600'),
    ('{x: 0.0, y: 0.0', '{x: ' + '9' * 400 + ', y: 0.0', ':7: robot.start.x: must be a number'),
    ('start: 0.5', 'start: .inf', ':15: moving[0].start: must be a number'),
    ('{track_error: 0.01}', '{track_error: -1}', ':5: odometry.track_error: must be above -1'),
    ('speed: 0.5}', 'speed: 1.0e-320}', ':10: robot.waypoints[0].speed: must be positive (at least 1e-06)'),
    ('turn_rate: 0.5', 'turn_rate: 1.0e-320', ':8: robot.turn_rate: must be positive (at least 1e-06)'),
    ('speed: 1.0}', 'speed: 1.0e-320}', ':18: moving[0].waypoints[1].speed: must be positive (at least'),
    ('speed: 1.0}', 'speed: 1.0}\n    stride_length: 1.0e-320', ':19: moving[0].stride_length: must be positive'),
    ('[-1.0, 2.0]', '[-1.0e+308, 2.0]', ':12: static[0].points: must be a list of at least 2 points'),
    ('start: 0.5', 'start: 0.5\n    leg_radius: 1.0e+308', ':16: moving[0].leg_radius: must be at most 1000000'),
    ('utm30lx', PARAMETERS + '{scan_time: 1.0e-300}', ': scanner: scan_time: must be 0.001 to 10 s'),
    ('utm30lx', PARAMETERS + '{range_max: 1.0e+300}', ':5: scanner.parameters.range_max: must be at most 1000000'),
    ('utm30lx', PARAMETERS + '{angle_min: 1.0e+300}', ':5: scanner.parameters.angle_min: must be at most 1000000'),
    ('utm30lx', PARAMETERS + '{time_increment: 1.0e+300}', ':5: scanner.parameters.time_increment: must be at most'),
    ('{type: wall, points', '{type: wall, id: 4294967296, points', ':12: static[0].id: must be at most 4294967295'),
]


def run_hokuyo_sim(world, bag):
    """(exit status, stderr) of hokuyo_sim simulating world into bag."""
    arguments = ['hokuyo_sim', '--world', str(world), '--output', str(bag), '--duration', SIMULATED_SECONDS]
    return run_in_process(lambda: cli.main(arguments), SECONDS_PER_RUN)


def assert_sound_simulation(world, bag, stderr, context):
    """No line on stderr but the tool's own warnings; a bag without NaN or infinity; the robot and
    the obstacles finite from 0 to the world's duration."""
    assert all(line.startswith('hokuyo_sim: warning: ') or not line.strip()
               for line in stderr.splitlines()), (context, stderr)
    assert non_finite_in_bag(bag) is None, (context, non_finite_in_bag(bag))
    loaded = load_world(str(world))
    times = np.linspace(0.0, loaded.duration, 200)
    assert np.all(np.isfinite(loaded.robot.poses(times))), context
    for moving in loaded.moving_objects:
        state = moving.obstacle.path.state(times)
        assert np.all(np.isfinite(state.positions)) and np.all(np.isfinite(state.velocities)), context


def assert_mutant_handled(world, tmp_path, description):
    bag = tmp_path / 'out.bag'
    bag.unlink(missing_ok=True)
    context = '%s (%s)' % (world, description)
    status, stderr = run_hokuyo_sim(world, bag)
    if status == 0:
        assert_sound_simulation(world, bag, stderr, context)
    else:
        assert_standard_failure('hokuyo_sim', status, stderr, world, context)
        assert not bag.exists(), context


@pytest.mark.parametrize('world', WORLDS, ids=lambda path: path.stem)
def test_mutated_worlds_fail_with_one_line_or_simulate_finite_scans(world, tmp_path):
    count, seed = run_size(MUTANTS_PER_WORLD, SEED)
    # A world may extend another from its own folder: the mutant has its name there.
    mutant = tmp_path / world.name
    for description, data in mutants(world.read_bytes(), count, seed):
        mutant.write_bytes(data)
        assert_mutant_handled(mutant, tmp_path, description)


@pytest.mark.parametrize('old, new, expected', REGRESSIONS, ids=lambda value: str(value)[:30])
def test_a_mutant_that_broke_the_reader_gets_its_line(old, new, expected, tmp_path):
    assert old in SMALL_WORLD
    world = tmp_path / 'small.yaml'
    world.write_text(SMALL_WORLD.replace(old, new, 1))
    status, stderr = run_hokuyo_sim(world, tmp_path / 'out.bag')
    assert_standard_failure('hokuyo_sim', status, stderr, world)
    assert str(world) + expected in stderr, stderr


def test_the_small_world_itself_is_simulated(tmp_path):
    world = tmp_path / 'small.yaml'
    world.write_text(SMALL_WORLD)
    status, stderr = run_hokuyo_sim(world, tmp_path / 'out.bag')
    assert status == 0, stderr
    assert_sound_simulation(world, tmp_path / 'out.bag', stderr, 'small world')
