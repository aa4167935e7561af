"""Readers for laser datasets (ROS bags, CARMEN logs, MRPT rawlogs), their conversion to ROS messages,
bag output and live replay with /clock.

``open_dataset(path)`` reads any supported file into a ``MessageSource``; ``write_bag`` and
``DatasetPlayer`` consume it.
"""
