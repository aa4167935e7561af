# Paper experiment 1 (Dekan et al. 2018, Fig. 25): static robot, static scene.
# A 10 m x 7 m laboratory with tables, chairs, paper boxes and other clutter, seen by a
# Hokuyo UTM-30LX. The other three laboratory experiments extend this world.
name: lab_static_robot_static_scene
description: Static robot in a cluttered laboratory (paper experiment 1)
duration: 30.0
scanner:
  preset: utm30lx
  mount: {x: 0.15, y: 0.0, yaw: 0.0}
robot:
  start: {x: 1.0, y: 3.5, yaw: 0.0}
odometry:
  track: 0.4
  wheel_radius_error_left: 0.004
  wheel_radius_error_right: -0.003
  track_error: 0.02
  wheel_noise: 0.002
static:
  # outer walls with a door gap on the north side
  - {type: wall, points: [[4.0, 7.0], [0.0, 7.0], [0.0, 0.0], [10.0, 0.0], [10.0, 7.0], [5.0, 7.0]]}
  - {type: box, center: [9.7, 3.5], size: [0.6, 1.8], material: shiny}      # metal cabinet
  - {type: box, center: [5.0, 0.3], size: [2.0, 0.6], material: dark}       # dark sofa
  - {type: table, center: [3.5, 5.5], size: [1.6, 0.8]}
  - {type: table, center: [7.0, 5.5], size: [1.6, 0.8]}
  - {type: table, center: [7.5, 1.5], size: [1.2, 0.8], yaw: 1.5708}
  - {type: chair, center: [3.0, 4.6]}
  - {type: chair, center: [4.1, 4.7], yaw: 0.3}
  - {type: chair, center: [6.6, 4.6], yaw: -0.2}
  - {type: chair, center: [8.5, 1.6], yaw: 1.2}
  - {type: box, center: [2.0, 1.0], size: [0.5, 0.4], yaw: 0.2}             # paper boxes
  - {type: box, center: [2.6, 0.9], size: [0.4, 0.4], yaw: -0.1}
  - {type: box, center: [6.0, 3.0], size: [0.45, 0.35], yaw: 0.7}
  - {type: box, center: [0.4, 6.2], size: [0.5, 0.5], material: bright}
  - {type: circle, center: [4.5, 2.5], radius: 0.15}                        # waste bin
  - {type: cylinder, center: [8.0, 3.8], radius: 0.2, material: bright}     # pillar
