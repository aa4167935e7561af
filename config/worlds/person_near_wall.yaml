# The shadow case: a person walks 0.4 m in front of a long wall. The moving gap (shadow) the
# person casts on the wall has apparent end points that move; the wall itself is static.
name: person_near_wall
description: Person walking close to a wall, casting a moving shadow on it
duration: 12.0
scanner:
  preset: utm30lx
  mount: {x: 0.0, y: 0.0, yaw: 0.0}
robot:
  start: {x: 0.0, y: 0.0, yaw: 0.7}
static:
  - {type: wall, points: [[-1.0, 2.0], [10.0, 2.0]]}
  - {type: box, center: [4.0, -1.5], size: [1.0, 0.5]}
moving:
  - type: person
    start: 1.0
    waypoints:
      - {x: 0.5, y: 1.6}
      - {x: 8.0, y: 1.6, speed: 1.0}
