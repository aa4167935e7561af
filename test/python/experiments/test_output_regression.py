"""The output comparison of scripts/compare_outputs finds a message that differs, one that is
missing and a topic only one run has; identical runs compare identical."""
import rosbag
from std_msgs.msg import String

from laser_moving_obstacles.experiments.output_regression import differing_messages, serialized_messages


def _bag(path, messages):
    with rosbag.Bag(str(path), 'w') as bag:
        for topic, text in messages:
            bag.write(topic, String(data=text))
    return serialized_messages(str(path))


def test_identical_runs_compare_identical(tmp_path):
    run = [('/moving_obstacles', 'a'), ('/laser_odom', 'b')]
    rows = differing_messages(_bag(tmp_path / 'a.bag', run), _bag(tmp_path / 'b.bag', run))
    assert rows == [('/laser_odom', 1, 1, 0), ('/moving_obstacles', 1, 1, 0)]


def test_a_changed_a_missing_message_and_a_new_topic_are_counted(tmp_path):
    reference = _bag(tmp_path / 'a.bag', [('/moving_obstacles', 'a'), ('/moving_obstacles', 'b'),
                                          ('/moving_obstacles', 'c')])
    candidate = _bag(tmp_path / 'b.bag', [('/moving_obstacles', 'a'), ('/moving_obstacles', 'x'),
                                          ('/markers', 'm')])
    assert differing_messages(reference, candidate) == [('/markers', 0, 1, 1), ('/moving_obstacles', 3, 2, 2)]
