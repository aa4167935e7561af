# Paper experiment 4: the robot drives with a loose scanner while one person walks through the
# laboratory.
extends: lab_static_robot_static_scene
name: lab_moving_robot_moving_obstacle
description: Robot driving, one person walking, loose scanner (paper experiment 4)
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
moving:
  - type: person
    start: 3.0
    loop: true
    waypoints:
      - {x: 4.5, y: 6.6}
      - {x: 6.0, y: 4.2, speed: 1.0}
      - {x: 8.8, y: 2.8, speed: 1.0, wait: 1.0}
      # back to the door around the pillar and the table, not through them
      - {x: 8.7, y: 4.5, speed: 1.0}
      - {x: 8.2, y: 6.4, speed: 1.0}
