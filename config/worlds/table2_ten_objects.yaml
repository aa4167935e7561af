# The scene of Table 2 (Dekan et al. 2018): the scanner at the origin, ten static objects numbered
# 1 to 10 (the ids), object 9 circular, each in its own sector of the 270 deg field of view so
# that none hides another. For the simplification RMSE of eq. 17 against scan_ideal.
name: table2_ten_objects
description: Scanner at the origin, ten objects, one circular (paper Table 2)
duration: 10.0
scanner:
  preset: utm30lx
  mount: {x: 0.0, y: 0.0, yaw: 0.0}
robot:
  start: {x: 0.0, y: 0.0, yaw: 0.0}
static:
  - {id: 1, type: wall, points: [[3.0, -3.5], [3.0, -1.2]]}
  - {id: 2, type: box, center: [3.5, 0.0], size: [0.8, 0.8], yaw: 0.785}
  - {id: 3, type: box, center: [2.0, 2.2], size: [1.0, 0.5], yaw: 0.3}
  - {id: 4, type: wall, points: [[-0.5, 4.0], [-2.0, 4.0], [-2.0, 2.5]]}
  - {id: 5, type: box, center: [0.0, 3.0], size: [0.6, 0.4]}
  - {id: 6, type: wall, points: [[0.6, -3.0], [-0.2, -3.6]]}
  - {id: 7, type: box, center: [-1.0, -3.0], size: [1.2, 0.6], yaw: -0.4}
  - {id: 8, type: box, center: [1.2, -2.2], size: [0.4, 0.4], yaw: 0.5}
  - {id: 9, type: circle, center: [5.0, 2.0], radius: 0.6}
  - {id: 10, type: wall, points: [[2.2, 4.6], [0.8, 5.0]]}
