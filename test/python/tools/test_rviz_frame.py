"""detector_rviz's choice of RViz's fixed frame."""
from laser_moving_obstacles.rviz_cli import choose_fixed_frame, parse_arguments


def test_odom_when_tf_connects_it_to_the_scan():
    frame, why = choose_fixed_frame('laser', 'odom', lambda target, source: (target, source) == ('odom', 'laser'))
    assert frame == 'odom'
    assert 'laser' in why


def test_the_scan_frame_without_tf():
    frame, why = choose_fixed_frame('front_laser', 'odom', lambda target, source: False)
    assert frame == 'front_laser'
    assert why.startswith('no TF')


def test_roslaunch_arguments_are_left_for_rviz():
    options, rest = parse_arguments(['--fixed-frame', 'map', '__name:=rviz', '__log:=/tmp/x.log'])
    assert options.fixed_frame == 'map'
    assert rest == ['__name:=rviz', '__log:=/tmp/x.log']
