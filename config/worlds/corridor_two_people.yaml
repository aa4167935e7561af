# A 20 m x 2.4 m corridor; two people walk towards each other, pass, and one crosses the
# corridor behind the other. The robot stands at the west end, looking along the corridor.
name: corridor_two_people
description: Two people walking towards and across each other in a corridor
duration: 16.0
scanner:
  preset: utm30lx
  mount: {x: 0.15, y: 0.0, yaw: 0.0}
robot:
  start: {x: 0.5, y: 0.0, yaw: 0.0}
static:
  - {type: wall, points: [[0.0, 1.2], [20.0, 1.2]]}
  - {type: wall, points: [[0.0, -1.2], [20.0, -1.2]]}
  - {type: wall, points: [[20.0, -1.2], [20.0, 1.2]]}
  - {type: wall, points: [[0.0, -1.2], [0.0, 1.2]]}
  - {type: box, center: [9.0, 1.0], size: [0.8, 0.4], material: shiny}
moving:
  - type: person
    waypoints:
      - {x: 2.0, y: 0.45}
      - {x: 17.0, y: 0.45, speed: 1.2}
  - type: person
    material: normal
    waypoints:
      - {x: 17.0, y: -0.45}
      - {x: 9.5, y: -0.45, speed: 1.3}
      - {x: 5.5, y: 0.7, speed: 1.3}
      - {x: 2.5, y: 0.7, speed: 1.0}
