"""Offline generation: bag contents, consistent stamps, determinism per seed. Needs the package's
generated messages (source the workspace's devel/setup.bash)."""
import hashlib
from io import BytesIO
import math

import numpy as np
import pytest

rosbag = pytest.importorskip('rosbag', reason='rosbag not importable: source devel/setup.bash')
pytest.importorskip('laser_moving_obstacles.msg', reason='messages not generated: source devel/setup.bash')

from laser_moving_obstacles.sim.bag_output import write_bag  # noqa: E402
from laser_moving_obstacles.sim.ros_messages import MessageFactory  # noqa: E402
from laser_moving_obstacles.sim.simulation import Simulator  # noqa: E402
from laser_moving_obstacles.sim.world_file import load_world  # noqa: E402

TOPICS = {'/scan', '/scan_ideal', '/odom', '/tf', '/tf_static', '/ground_truth/pose', '/ground_truth/obstacles'}


def digest(path):
    with open(path, 'rb') as handle:
        return hashlib.sha256(handle.read()).hexdigest()


@pytest.fixture(scope='module')
def world():
    return load_world('lab_moving_robot_moving_obstacle')


def test_same_seed_same_bag_other_seed_other_bag(world, tmp_path):
    paths = [tmp_path / name for name in ('a.bag', 'b.bag', 'c.bag')]
    for path, seed in zip(paths, (5, 5, 6)):
        write_bag(world, str(path), 1.0, seed=seed)
    assert digest(paths[0]) == digest(paths[1])
    assert digest(paths[0]) != digest(paths[2])


def test_bag_does_not_depend_on_the_batch_size(world, tmp_path):
    single, batched = str(tmp_path / 'single.bag'), str(tmp_path / 'batched.bag')
    write_bag(world, single, 1.0, seed=7, batch_size=1)
    write_bag(world, batched, 1.0, seed=7, batch_size=16)
    assert digest(single) == digest(batched)


def test_bag_topics_counts_and_stamps(world, tmp_path):
    path = str(tmp_path / 'run.bag')
    count, _ = write_bag(world, path, 2.0, seed=1, time_origin=1.0)
    assert count == 80                       # 2 s at 40 Hz
    with rosbag.Bag(path) as bag:
        info = bag.get_type_and_topic_info().topics
        assert set(info) == TOPICS
        for topic in TOPICS - {'/tf_static'}:
            assert info[topic].message_count == count
        assert info['/tf_static'].message_count == 1
        scan_stamps = []
        for topic, message, t in bag.read_messages():
            if topic == '/tf':
                stamp = message.transforms[0].header.stamp
                assert (message.transforms[0].header.frame_id, message.transforms[0].child_frame_id) == ('odom', 'base_link')
            elif topic == '/tf_static':
                transform = message.transforms[0]
                stamp = transform.header.stamp
                assert transform.transform.translation.x == pytest.approx(0.15)
            else:
                stamp = message.header.stamp
            assert stamp == t                # message time = header stamp
            if topic == '/scan':
                scan_stamps.append(stamp.to_sec())
                assert len(message.ranges) == 1081
                assert message.time_increment == pytest.approx(0.025 / 1440)
                assert message.header.frame_id == 'laser'
            if topic == '/ground_truth/obstacles':
                assert message.header.frame_id == 'world'
    np.testing.assert_allclose(np.diff(scan_stamps), 0.025, atol=1e-9)
    assert scan_stamps[0] == pytest.approx(1.0)


def test_scan_ideal_is_the_scan_without_noise(world, tmp_path):
    path = str(tmp_path / 'ideal.bag')
    write_bag(world, path, 0.5, seed=2)
    with rosbag.Bag(path) as bag:
        scans = [np.array(m.ranges) for _, m, _ in bag.read_messages(topics=['/scan'])]
        ideals = [np.array(m.ranges) for _, m, _ in bag.read_messages(topics=['/scan_ideal'])]
    noisy, ideal = np.concatenate(scans), np.concatenate(ideals)
    both = np.isfinite(noisy) & np.isfinite(ideal)
    difference = noisy[both] - ideal[both]
    assert np.median(np.abs(difference)) < 0.02
    assert np.std(difference[np.abs(difference) < 0.1]) > 0.005    # there is noise


def test_ground_truth_built_once_for_static_objects_equals_the_one_built_afresh(world):
    simulator = Simulator(world, seed=3)
    reusing = MessageFactory(world.scanner, time_origin=1.0, static_count=len(world.static_objects))
    afresh = MessageFactory(world.scanner, time_origin=1.0)
    for t in simulator.scan_times(6.0)[::20]:
        frame = simulator.step(t)
        serialized = []
        for factory in (reusing, afresh):
            buffer = BytesIO()
            factory.ground_truth_obstacles(factory.stamp(frame), frame).serialize(buffer)
            serialized.append(buffer.getvalue())
        assert serialized[0] == serialized[1]


def test_ground_truth_obstacles_in_the_bag(world, tmp_path):
    path = str(tmp_path / 'truth.bag')
    write_bag(world, path, 6.0, seed=4)
    with rosbag.Bag(path) as bag:
        arrays = [m for _, m, _ in bag.read_messages(topics=['/ground_truth/obstacles'])]
        poses = [m for _, m, _ in bag.read_messages(topics=['/ground_truth/pose'])]
    person_id = world.moving_objects[0].id
    static_ids = {o.id for o in world.static_objects}
    states = []
    for array, pose in zip(arrays, poses):
        by_id = {o.id: o for o in array.objects}
        assert static_ids <= set(by_id)
        assert not any(by_id[i].moving for i in static_ids)
        assert by_id[person_id].kind == world.moving_objects[0].kind
        states.append(by_id[person_id].moving)
        # sensor_pose: the true base pose composed with the mounting (0.15 m ahead), jitter aside
        yaw = 2 * math.atan2(pose.pose.pose.orientation.z, pose.pose.pose.orientation.w)
        expected = (pose.pose.pose.position.x + 0.15 * math.cos(yaw), pose.pose.pose.position.y + 0.15 * math.sin(yaw))
        assert math.hypot(array.sensor_pose.position.x - expected[0],
                          array.sensor_pose.position.y - expected[1]) < 0.02
    # the person stands until 3 s, then walks
    assert not states[0] and states[-1]
    assert sum(o.beams for o in arrays[-1].objects) > 500


def test_command_line_writes_every_shipped_world(tmp_path, capsys):
    from laser_moving_obstacles.sim.cli import main
    from laser_moving_obstacles.sim.world_file import load_world, shipped_worlds
    for name in shipped_worlds():
        path = str(tmp_path / (name + '.bag'))
        assert main(['hokuyo_sim', '--world', name, '--output', path, '--duration', '0.25', '--seed', '1']) == 0
        scans = int(0.25 / load_world(name).scanner.scan_time + 1e-9)  # 10 at 40 Hz, 1 at 7.5 Hz
        with rosbag.Bag(path) as bag:
            assert bag.get_message_count('/scan') == scans
    assert main(['hokuyo_sim', '--world', 'no_such_world', '--output', str(tmp_path / 'x.bag')]) == 2
    assert 'no such world file' in capsys.readouterr().err
