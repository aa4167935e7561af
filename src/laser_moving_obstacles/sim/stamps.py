"""ROS time from seconds, rounded to the nearest nanosecond (genpy's from_sec truncates, which
turns 1.175 s into 1.174999999 s)."""
import math

import rospy


def split_time(seconds):
    """(secs, nsecs) of a time in seconds."""
    secs = int(math.floor(seconds))
    nsecs = int(round((seconds - secs) * 1e9))
    if nsecs >= 1000000000:
        secs, nsecs = secs + 1, nsecs - 1000000000
    return secs, nsecs


def ros_time(seconds):
    """rospy.Time of seconds, rounded to the nanosecond."""
    return rospy.Time(*split_time(seconds))
