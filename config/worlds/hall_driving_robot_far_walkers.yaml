# The real wheelchair recordings' situation: a 768-beam 270-degree 7.5 Hz scanner on a robot
# driving down a hall at 1 m/s towards and past people 3-8 m away, most in dark clothing that
# returns 30-60 % of its beams. A walker comes towards the robot and passes it, a slow one crosses,
# a runner comes the other way, one stops for 2 s and sets off again, two walk side by side 0.6 m
# apart.
name: hall_driving_robot_far_walkers
description: Robot driving at 1 m/s among far walkers in dark clothing (768 beams, 270 deg, 7.5 Hz)
duration: 25.0
scanner:
  preset: wheelchair_768
  mount: {x: 0.3, y: 0.0, yaw: 0.0}
robot:
  start: {x: 1.0, y: 0.0, yaw: 0.0}
  waypoints:
    - {x: 25.0, y: 0.0, speed: 1.0}
static:
  - {type: wall, points: [[0.0, 6.0], [30.0, 6.0], [30.0, -6.0], [0.0, -6.0]], closed: true}
  - {type: box, center: [12.0, 5.4], size: [1.6, 0.8]}
  - {type: cylinder, center: [16.0, -4.0], radius: 0.25}
  - {type: table, center: [21.0, -5.0], size: [1.4, 0.8]}
moving:
  - type: person
    material: dark_clothing
    waypoints:
      - {x: 20.0, y: 2.0}
      - {x: 1.0, y: 2.0, speed: 1.2}
  - type: person
    material: dark_clothing
    start: 2.0
    waypoints:
      - {x: 11.0, y: -5.0}
      - {x: 11.0, y: 5.0, speed: 0.5}
  - type: person
    material: dark_clothing
    start: 6.0
    waypoints:
      - {x: 28.0, y: -3.0}
      - {x: 4.0, y: -3.0, speed: 2.0}
  - type: person
    waypoints:
      - {x: 8.0, y: 4.2}
      - {x: 14.0, y: 4.2, speed: 1.0, wait: 2.0}
      - {x: 24.0, y: 4.2, speed: 1.0}
  - type: person
    material: dark_clothing
    start: 4.0
    waypoints:
      - {x: 28.0, y: -1.2}
      - {x: 9.0, y: -1.2, speed: 1.0}
  - type: person
    material: dark_clothing
    start: 4.0
    waypoints:
      - {x: 28.0, y: -1.8}
      - {x: 9.0, y: -1.8, speed: 1.0}
