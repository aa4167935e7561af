"""World files: every shipped world loads; bad files give errors naming the line and the key."""
import math
import textwrap

import numpy as np
import pytest

from laser_moving_obstacles.sim.world_file import WorldFileError, load_world, parse_world, shipped_worlds

MINIMAL = '''\
name: minimal
static:
  - {type: wall, points: [[1, -1], [1, 1]]}
'''


def error_of(text):
    with pytest.raises(WorldFileError) as caught:
        parse_world(textwrap.dedent(text), 'bad.yaml')
    return str(caught.value)


def test_every_shipped_world_loads():
    names = shipped_worlds()
    for expected in ('lab_static_robot_static_scene', 'lab_moving_robot_static_scene',
                     'lab_static_robot_moving_obstacle', 'lab_moving_robot_moving_obstacle',
                     'table2_ten_objects', 'corridor_two_people', 'person_near_wall',
                     'benchmark_50_shapes', 'hall_driving_robot_far_walkers', 'office_loop_drifting_wheels'):
        assert expected in names
    for name in names:
        world = load_world(name)
        assert world.scanner.beams > 0 and world.duration > 0
        assert len(world.static_objects) > 0


def test_table2_world_has_ten_objects_numbered_one_to_ten_and_one_circle():
    world = load_world('table2_ten_objects')
    assert sorted(o.id for o in world.static_objects) == list(range(1, 11))
    assert [o.kind for o in world.static_objects if o.id == 9] == ['circle']
    assert world.robot.poses(np.array([0.0])).tolist() == [[0.0, 0.0, 0.0]]


def test_extending_world_keeps_the_base_shapes_and_adds_its_own():
    base = load_world('lab_static_robot_static_scene')
    extended = load_world('lab_static_robot_moving_obstacle')
    assert [o.id for o in extended.static_objects] == [o.id for o in base.static_objects]
    assert [o.kind for o in extended.moving_objects] == ['person']


def test_minimal_world_defaults():
    world = parse_world(MINIMAL, 'minimal.yaml')
    assert world.scanner.name == 'utm30lx' and world.scanner.beams == 1081
    assert world.static_objects[0].material == 'normal'
    assert world.motion_during_sweep is True


def test_unknown_key_is_named_with_its_line():
    message = error_of('''\
        static:
          - type: circle
            center: [1, 2]
            radiuss: 0.3
        ''')
    assert message.startswith('bad.yaml:4: static[0].radiuss: unknown key')
    assert 'radius' in message


def test_negative_radius_is_rejected_with_its_line():
    message = error_of('''\
        static:
          - {type: wall, points: [[0, 0], [1, 0]]}
          - {type: circle, center: [1, 2], radius: -0.3}
        ''')
    assert message.startswith('bad.yaml:3: static[1].radius: must be positive')


def test_unknown_material_lists_the_materials():
    message = error_of('''\
        static:
          - {type: box, center: [1, 2], size: [1, 1], material: velvet}
        ''')
    assert 'static[0].material' in message and 'dark, normal, bright, dark_clothing, shiny' in message


def test_moving_obstacle_needs_waypoints_and_speeds():
    assert 'moving[0].waypoints: missing' in error_of('''\
        moving:
          - {type: person}
        ''')
    message = error_of('''\
        moving:
          - type: circle
            radius: 0.2
            waypoints:
              - {x: 0, y: 0}
              - {x: 1, y: 0}
        ''')
    assert message.startswith('bad.yaml:6: moving[0].waypoints[1].speed: missing')


def test_point_that_is_not_a_pair_of_numbers():
    message = error_of('''\
        static:
          - {type: box, center: [1, two], size: [1, 1]}
        ''')
    assert message.startswith('bad.yaml:2: static[0].center: must be a point [x, y]')


def test_duplicate_ids_and_leave_before_appear():
    assert 'already used' in error_of('''\
        static:
          - {id: 3, type: circle, center: [1, 2], radius: 0.1}
          - {id: 3, type: circle, center: [2, 2], radius: 0.1}
        ''')
    assert 'must be later than appear' in error_of('''\
        moving:
          - {type: circle, radius: 0.1, appear: 5, leave: 2, waypoints: [{x: 0, y: 0}]}
        ''')


def test_invalid_yaml_and_unknown_scanner_parameter():
    assert error_of('static: [\n  {type: wall\n').startswith('bad.yaml:')
    assert 'scanner.parameters.range_maximum: unknown key' in error_of('''\
        scanner:
          parameters: {range_maximum: 3}
        ''')


def test_robot_cannot_have_both_waypoints_and_profile():
    assert 'robot.profile: give either waypoints or profile' in error_of('''\
        robot:
          waypoints: [{x: 1, y: 0, speed: 0.5}]
          profile: [{duration: 1, v: 0.5}]
        ''')


def test_scanner_overrides_and_preset():
    world = parse_world(MINIMAL + 'scanner:\n  preset: urg04lx\n  parameters: {range_max: 4.0}\n', 'x.yaml')
    assert world.scanner.name == 'urg04lx' and world.scanner.range_max == 4.0
    world = parse_world(MINIMAL, 'x.yaml', preset='lms111', scanner_parameters={'range_bias': 0.01})
    assert world.scanner.beams == 541 and world.scanner.range_bias == 0.01
    assert world.scanner.angle_max == pytest.approx(math.radians(135.0))


def test_missing_world_names_the_shipped_ones():
    with pytest.raises(WorldFileError) as caught:
        load_world('no_such_world')
    assert 'corridor_two_people' in str(caught.value)
