# Paper experiment 3 (Figs. 27-33): static robot, one person walking through the laboratory.
extends: lab_static_robot_static_scene
name: lab_static_robot_moving_obstacle
description: Static robot, one person walking across the laboratory (paper experiment 3)
moving:
  - type: person
    start: 2.0
    waypoints:
      - {x: 4.5, y: 6.6}
      - {x: 5.5, y: 3.8, speed: 1.0}
      - {x: 8.8, y: 2.8, speed: 1.0, wait: 2.0}
      # past the table, clear of its legs
      - {x: 7.6, y: 2.75, speed: 0.8}
      - {x: 5.2, y: 1.4, speed: 0.8}
