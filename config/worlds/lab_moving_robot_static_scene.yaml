# Paper experiment 2 (Fig. 26): the robot drives a loop through the static laboratory. The
# scanner is loosely mounted (small random jitter of its pose on the robot), as in the paper,
# whose false detections it blames on that.
extends: lab_static_robot_static_scene
name: lab_moving_robot_static_scene
description: Robot driving through the static laboratory with a loose scanner (paper experiment 2)
duration: 40.0
scanner:
  preset: utm30lx
  mount: {x: 0.15, y: 0.0, yaw: 0.0}
  loose_mount: {sigma_xy: 0.003, sigma_yaw: 0.004}
robot:
  start: {x: 1.0, y: 3.5, yaw: 0.0}
  turn_rate: 0.6
  waypoints:
    - {x: 5.0, y: 3.5, speed: 0.4}
    - {x: 5.0, y: 2.0, speed: 0.3, wait: 1.0}
    - {x: 1.5, y: 2.2, speed: 0.4}
    - {x: 1.0, y: 3.5, speed: 0.3, yaw: 0.0}
