"""Moving obstacles against static shapes: shipped worlds keep them apart, and people or boxes
walking through furniture are found with the right ids, times and depth."""
import time

import pytest

from laser_moving_obstacles.sim.world_clearance import describe_collision, moving_obstacle_collisions
from laser_moving_obstacles.sim.world_file import load_world, parse_world, shipped_worlds

CLEARANCE = 0.1  # m, the least gap between a moving obstacle's surface and a static one

# a pillar of radius 0.2 at (2, 0); the person walks along y = PATH_Y at 1 m/s from x = 0 at
# t = 0, legs of radius 0.06 at y = PATH_Y +- 0.1 (no swing: the legs stay beside the path)
PILLAR_WORLD = '''\
duration: 4.0
static:
  - {{type: wall, points: [[-1, -3], [5, -3], [5, 3], [-1, 3]], closed: true}}
  - {{type: circle, id: 7, center: [2.0, 0.0], radius: 0.2}}
moving:
  - {{type: person, id: 3, swing_amplitude: 0.0, leg_radius: 0.06, leg_separation: 0.2,
     waypoints: [{{x: 0.0, y: {path_y}}}, {{x: 4.0, y: {path_y}, speed: 1.0}}]}}
'''

# a 0.6 m x 0.4 m box slides along y = 0 at 1 m/s from x = 0 at t = 0 through a 0.3 m square
# box at (2, 0), a wall across its path at x = 3.5 and a thin post at (4.5, 0)
BOXES_WORLD = '''\
duration: 5.0
static:
  - {type: box, id: 5, center: [2.0, 0.0], size: [0.3, 0.3]}
  - {type: wall, id: 6, points: [[3.5, -1.0], [3.5, 1.0]]}
  - {type: circle, id: 8, center: [4.5, 0.0], radius: 0.05}
moving:
  - {type: box, id: 9, size: [0.6, 0.4], waypoints: [{x: 0.0, y: 0.0}, {x: 5.0, y: 0.0, speed: 1.0}]}
'''


@pytest.mark.parametrize('name', shipped_worlds())
def test_shipped_worlds_keep_moving_obstacles_clear_of_static_ones(name):
    collisions = moving_obstacle_collisions(load_world(name), margin=CLEARANCE)
    assert [describe_collision(c) for c in collisions] == []


def test_person_walking_through_a_pillar_is_reported_with_ids_depth_and_times():
    world = parse_world(PILLAR_WORLD.format(path_y=0.0), 'pillar.yaml')
    collisions = moving_obstacle_collisions(world, step=0.01)
    assert len(collisions) == 1
    c = collisions[0]
    assert (c.moving_id, c.moving_kind, c.static_id, c.static_kind) == (3, 'person', 7, 'circle')
    # the legs' centres pass 0.1 m from the pillar's: 0.1 - 0.06 - 0.2 = -0.16 m at t = 2 s
    assert c.clearance == pytest.approx(-0.16, abs=1e-6)
    # they touch while (t - 2)^2 + 0.1^2 <= 0.26^2: |t - 2| <= 0.24 s
    assert c.first_time == pytest.approx(1.76, abs=0.011)
    assert c.last_time == pytest.approx(2.24, abs=0.011)


def test_person_walking_half_a_metre_past_the_pillar_is_not_reported():
    world = parse_world(PILLAR_WORLD.format(path_y=0.5), 'pillar.yaml')
    assert moving_obstacle_collisions(world, margin=CLEARANCE) == []
    # the nearer leg passes 0.4 m from the centre: 0.4 - 0.06 - 0.2 = 0.14 m of clearance
    near = moving_obstacle_collisions(world, step=0.01, margin=0.2)
    assert [(c.moving_id, c.static_id) for c in near] == [(3, 7)]
    assert near[0].clearance == pytest.approx(0.14, abs=1e-6)


def test_person_starting_inside_a_box_is_reported():
    text = PILLAR_WORLD.format(path_y=0.0).replace(
        'type: circle, id: 7, center: [2.0, 0.0], radius: 0.2',
        'type: box, id: 7, center: [0.0, 0.0], size: [1.0, 1.0]')
    c, = moving_obstacle_collisions(parse_world(text, 'inside.yaml'), step=0.01)
    assert (c.static_id, c.static_kind, c.first_time) == (7, 'box', 0.0)
    # at t = 0 both legs are 0.4 m from the nearest side, inside: -(0.4 + 0.06)
    assert c.clearance == pytest.approx(-0.46, abs=1e-6)
    # the rear leg's surface leaves the box when 0.5 + 0.06 = t
    assert c.last_time == pytest.approx(0.56, abs=0.011)


def test_box_sliding_through_a_box_and_across_a_wall_is_reported():
    world = parse_world(BOXES_WORLD, 'boxes.yaml')
    collisions = moving_obstacle_collisions(world, step=0.01)
    assert [(c.moving_id, c.moving_kind, c.static_id, c.static_kind) for c in collisions] == [
        (9, 'box', 5, 'box'), (9, 'box', 6, 'wall'), (9, 'box', 8, 'circle')]
    box, wall, post = collisions
    # front side at t + 0.3 reaches the box's side at 1.85; the rear at t - 0.3 leaves at 2.15
    assert box.first_time == pytest.approx(1.55, abs=0.011)
    assert box.last_time == pytest.approx(2.45, abs=0.011)
    # at t = 2 the square's corners (2 +- 0.15, +-0.15) are 0.05 m inside the moving box's sides
    assert box.clearance == pytest.approx(-0.05, abs=1e-6)
    # the wall crosses the box while |t - 3.5| <= 0.3; crossing sides count as touching
    assert wall.first_time == pytest.approx(3.2, abs=0.011)
    assert wall.last_time == pytest.approx(3.8, abs=0.011)
    assert wall.clearance == 0.0
    # the post is inside the box while |t - 4.5| <= 0.35, at most 0.2 m from its sides at t = 4.5
    assert (post.first_time, post.last_time) == pytest.approx((4.15, 4.85), abs=0.011)
    assert post.clearance == pytest.approx(-0.25, abs=1e-6)


def test_absent_obstacle_is_not_reported():
    text = BOXES_WORLD.replace('size: [0.6, 0.4],', 'size: [0.6, 0.4], appear: 3.0,')
    collisions = moving_obstacle_collisions(parse_world(text, 'boxes.yaml'), step=0.01)
    assert [c.static_id for c in collisions] == [6, 8]


def test_simulator_warns_about_collisions_and_still_runs(tmp_path, capsys):
    from laser_moving_obstacles.sim.cli import main
    world_path = tmp_path / 'pillar.yaml'
    world_path.write_text(PILLAR_WORLD.format(path_y=0.0))
    bag = str(tmp_path / 'pillar.bag')
    assert main(['hokuyo_sim', '--world', str(world_path), '--output', bag, '--duration', '0.1']) == 0
    warnings = [line for line in capsys.readouterr().err.splitlines() if 'warning' in line]
    assert warnings == ['hokuyo_sim: warning: person 3 overlaps circle 7 from 1.80 to 2.20 s '
                        '(0.16 m deep): the scan shows them merged']


def test_check_is_fast_on_the_largest_shipped_world():
    world = load_world('benchmark_50_shapes')
    begin = time.perf_counter()
    moving_obstacle_collisions(world, margin=CLEARANCE)
    assert time.perf_counter() - begin < 1.0
