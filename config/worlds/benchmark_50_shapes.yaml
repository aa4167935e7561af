# Speed benchmark world: 50 objects (a room, 18 boxes, 12 circles, 6 tables, 10 chairs, two
# walking people and a moving box) around a robot driving a loop; used by hokuyo_sim --benchmark.
name: benchmark_50_shapes
description: Fifty objects around a driving robot, for the speed benchmark
duration: 60.0
scanner:
  preset: utm30lx
  mount: {x: 0.15, y: 0.0, yaw: 0.0}
robot:
  start: {x: 3.0, y: 3.0, yaw: 0.0}
  turn_rate: 0.8
  waypoints:
    - {x: 13.0, y: 3.0, speed: 0.8}
    - {x: 13.0, y: 9.0, speed: 0.8}
    - {x: 3.0, y: 9.0, speed: 0.8}
    - {x: 3.0, y: 3.0, speed: 0.8}
static:
  - {type: wall, points: [[0.0, 0.0], [16.0, 0.0], [16.0, 12.0], [0.0, 12.0]], closed: true}
  - {type: box, center: [5.05, 4.90], size: [0.55, 0.55], yaw: 0.42, material: normal}
  - {type: box, center: [7.75, 1.00], size: [0.67, 0.33], yaw: 0.12, material: normal}
  - {type: box, center: [14.50, 1.00], size: [0.55, 0.56], yaw: -0.42, material: dark}
  - {type: box, center: [2.35, 10.10], size: [0.60, 0.32], yaw: -0.34, material: bright}
  - {type: box, center: [9.10, 6.20], size: [0.46, 0.35], yaw: 0.95, material: shiny}
  - {type: box, center: [13.15, 11.40], size: [0.49, 0.59], yaw: 0.27, material: normal}
  - {type: box, center: [11.80, 10.10], size: [0.60, 0.49], yaw: 0.53, material: normal}
  - {type: box, center: [3.70, 1.00], size: [0.38, 0.43], yaw: -0.78, material: dark}
  - {type: box, center: [1.00, 1.00], size: [0.50, 0.33], yaw: 1.40, material: bright}
  - {type: box, center: [14.50, 4.90], size: [0.41, 0.50], yaw: -0.60, material: shiny}
  - {type: box, center: [1.00, 8.80], size: [0.74, 0.50], yaw: -1.11, material: normal}
  - {type: box, center: [1.00, 6.20], size: [0.72, 0.58], yaw: 1.21, material: normal}
  - {type: box, center: [11.80, 1.00], size: [0.58, 0.34], yaw: -0.92, material: dark}
  - {type: box, center: [14.50, 8.80], size: [0.76, 0.47], yaw: -0.96, material: bright}
  - {type: box, center: [7.75, 11.40], size: [0.74, 0.49], yaw: 0.21, material: shiny}
  - {type: box, center: [6.40, 4.90], size: [0.49, 0.42], yaw: -0.78, material: normal}
  - {type: box, center: [5.05, 10.10], size: [0.32, 0.56], yaw: -0.10, material: normal}
  - {type: box, center: [6.40, 7.50], size: [0.57, 0.40], yaw: 0.75, material: dark}
  - {type: circle, center: [3.70, 11.40], radius: 0.11, material: normal}
  - {type: circle, center: [10.45, 7.50], radius: 0.17, material: dark}
  - {type: circle, center: [10.45, 1.00], radius: 0.11, material: bright}
  - {type: circle, center: [11.80, 11.40], radius: 0.12, material: shiny}
  - {type: circle, center: [6.40, 11.40], radius: 0.29, material: normal}
  - {type: circle, center: [5.05, 11.40], radius: 0.23, material: normal}
  - {type: circle, center: [7.75, 4.90], radius: 0.19, material: dark}
  - {type: circle, center: [14.50, 11.40], radius: 0.20, material: bright}
  - {type: circle, center: [13.15, 1.00], radius: 0.27, material: shiny}
  - {type: circle, center: [9.10, 7.50], radius: 0.17, material: normal}
  - {type: circle, center: [14.50, 3.60], radius: 0.22, material: normal}
  - {type: circle, center: [1.00, 2.30], radius: 0.24, material: dark}
  - {type: table, center: [9.10, 10.10], size: [1.0, 0.7], yaw: -0.43}
  - {type: table, center: [2.35, 1.00], size: [1.0, 0.7], yaw: 0.06}
  - {type: table, center: [1.00, 4.90], size: [1.0, 0.7], yaw: 0.80}
  - {type: table, center: [10.45, 4.90], size: [1.0, 0.7], yaw: 1.23}
  - {type: table, center: [10.45, 11.40], size: [1.0, 0.7], yaw: -1.05}
  - {type: table, center: [11.80, 4.90], size: [1.0, 0.7], yaw: 1.30}
  - {type: chair, center: [3.70, 10.10], yaw: -1.48}
  - {type: chair, center: [14.50, 10.10], yaw: 0.76}
  - {type: chair, center: [11.80, 6.20], yaw: 0.93}
  - {type: chair, center: [5.05, 6.20], yaw: -1.09}
  - {type: chair, center: [5.05, 7.50], yaw: -0.24}
  - {type: chair, center: [14.50, 6.20], yaw: 0.95}
  - {type: chair, center: [14.50, 7.50], yaw: -1.46}
  - {type: chair, center: [14.50, 2.30], yaw: 0.39}
  - {type: chair, center: [1.00, 11.40], yaw: 0.88}
  - {type: chair, center: [1.00, 10.10], yaw: 0.04}
moving:
  # in the aisles between the rows and columns of shapes: at least 0.15 m from every static
  # surface (test_sim_world_clearance.py), and the two people never meet within the duration
  - type: person
    loop: true
    waypoints:
      - {x: 1.6, y: 6.82}
      - {x: 14.6, y: 6.82, speed: 1.2}
  - type: person
    loop: true
    start: 6.0
    waypoints:
      - {x: 7.07, y: 11.0}
      - {x: 7.07, y: 1.0, speed: 1.0}
  - type: box
    size: [0.6, 0.5]
    loop: true
    waypoints:
      - {x: 15.45, y: 1.0}
      - {x: 15.45, y: 11.0, speed: 0.7}
