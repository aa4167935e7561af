# An office floor: a 2 m wide corridor round a 26 m x 12 m block, doors recessed in its walls,
# cabinets, bins and pillars along them. A robot with a 180-degree SICK at 5 Hz drives four laps
# (about 340 m) with badly calibrated wheels: 9 % too far, 1.4 deg/m of heading drift, and
# slip episodes of 0.2-1 m. Two people walk the corridor. For the laser odometry: `evaluate`
# reports its ATE and drift against the truth and against the wheels'.
name: office_loop_drifting_wheels
description: Four laps of an office corridor at 5 Hz on wheels that drift 9 % and slip
duration: 400.0
scanner:
  preset: lms111
  mount: {x: 0.2, y: 0.0, yaw: 0.0}
  parameters: {beams: 361, angle_min: -1.5707963, angle_increment: 0.0087266, range_max: 30.0,
               scan_time: 0.2, time_increment: 0.000037}
robot:
  start: {x: 1.0, y: 1.0, yaw: 0.0}
  turn_rate: 0.6
  waypoints:
    - {x: 29.0, y: 1.0, speed: 1.0}
    - {x: 29.0, y: 15.0, speed: 1.0}
    - {x: 1.0, y: 15.0, speed: 1.0}
    - {x: 1.0, y: 1.0, speed: 1.0}
    - {x: 29.0, y: 1.0, speed: 1.0}
    - {x: 29.0, y: 15.0, speed: 1.0}
    - {x: 1.0, y: 15.0, speed: 1.0}
    - {x: 1.0, y: 1.0, speed: 1.0}
    - {x: 29.0, y: 1.0, speed: 1.0}
    - {x: 29.0, y: 15.0, speed: 1.0}
    - {x: 1.0, y: 15.0, speed: 1.0}
    - {x: 1.0, y: 1.0, speed: 1.0}
    - {x: 29.0, y: 1.0, speed: 1.0}
    - {x: 29.0, y: 15.0, speed: 1.0}
    - {x: 1.0, y: 15.0, speed: 1.0}
    - {x: 1.0, y: 1.0, speed: 1.0}
odometry:
  track: 0.4
  wheel_radius_error_left: 0.085
  wheel_radius_error_right: 0.095
  wheel_noise: 0.005
  slip_per_metre: 0.02
  slip_distance_min: 0.2
  slip_distance_max: 1.0
  slip_duration: 1.0
static:
  - {type: wall, points: [[0.00, 0.00], [3.00, 0.00], [3.00, -0.30], [4.00, -0.30], [4.00, 0.00], [8.50, 0.00], [8.50, -0.30], [9.50, -0.30], [9.50, 0.00], [12.00, 0.00], [12.00, -0.30], [13.00, -0.30], [13.00, 0.00], [17.50, 0.00], [17.50, -0.30], [18.50, -0.30], [18.50, 0.00], [22.00, 0.00], [22.00, -0.30], [23.00, -0.30], [23.00, 0.00], [26.50, 0.00], [26.50, -0.30], [27.50, -0.30], [27.50, 0.00], [30.00, 0.00]]}
  - {type: wall, points: [[30.00, 0.00], [30.00, 4.00], [30.30, 4.00], [30.30, 5.00], [30.00, 5.00], [30.00, 10.50], [30.30, 10.50], [30.30, 11.50], [30.00, 11.50], [30.00, 16.00]]}
  - {type: wall, points: [[30.00, 16.00], [27.50, 16.00], [27.50, 16.30], [26.50, 16.30], [26.50, 16.00], [23.00, 16.00], [23.00, 16.30], [22.00, 16.30], [22.00, 16.00], [16.50, 16.00], [16.50, 16.30], [15.50, 16.30], [15.50, 16.00], [12.00, 16.00], [12.00, 16.30], [11.00, 16.30], [11.00, 16.00], [6.00, 16.00], [6.00, 16.30], [5.00, 16.30], [5.00, 16.00], [0.00, 16.00]]}
  - {type: wall, points: [[0.00, 16.00], [0.00, 11.00], [-0.30, 11.00], [-0.30, 10.00], [0.00, 10.00], [0.00, 5.00], [-0.30, 5.00], [-0.30, 4.00], [0.00, 4.00], [0.00, 0.00]]}
  - {type: wall, points: [[2.00, 2.00], [28.00, 2.00], [28.00, 14.00], [2.00, 14.00], [2.00, 2.00]]}
  - {type: box, center: [5.00, 2.2], size: [0.8, 0.4], material: shiny}
  - {type: box, center: [9.50, 2.2], size: [0.8, 0.4], material: shiny}
  - {type: box, center: [14.00, 2.2], size: [0.8, 0.4], material: shiny}
  - {type: box, center: [20.50, 2.2], size: [0.8, 0.4], material: shiny}
  - {type: box, center: [25.00, 2.2], size: [0.8, 0.4], material: shiny}
  - {type: box, center: [4.00, 13.8], size: [0.6, 0.4]}
  - {type: box, center: [11.00, 13.8], size: [0.6, 0.4]}
  - {type: box, center: [16.50, 13.8], size: [0.6, 0.4]}
  - {type: box, center: [23.00, 13.8], size: [0.6, 0.4]}
  - {type: box, center: [27.8, 5.00], size: [0.4, 0.7], material: bright}
  - {type: box, center: [27.8, 10.50], size: [0.4, 0.7], material: bright}
  - {type: box, center: [2.2, 4.00], size: [0.4, 0.6]}
  - {type: box, center: [2.2, 9.00], size: [0.4, 0.6]}
  - {type: box, center: [2.2, 12.00], size: [0.4, 0.6]}
  - {type: circle, center: [6.50, 0.25], radius: 0.15}
  - {type: circle, center: [19.50, 0.30], radius: 0.15}
  - {type: circle, center: [29.70, 7.50], radius: 0.15}
  - {type: circle, center: [15.50, 15.75], radius: 0.15}
  - {type: circle, center: [0.25, 8.00], radius: 0.15}
  - {type: cylinder, center: [10.00, 0.15], radius: 0.15}
  - {type: cylinder, center: [20.00, 15.85], radius: 0.15}
moving:
  - type: person
    loop: true
    waypoints:
      - {x: 10.0, y: 1.3, speed: 0.9}
      - {x: 29.0, y: 1.3, speed: 0.9}
      - {x: 29.0, y: 14.7, speed: 0.9}
      - {x: 1.3, y: 14.7, speed: 0.9}
      - {x: 1.3, y: 1.3, speed: 0.9}
  - type: person
    material: normal
    loop: true
    waypoints:
      - {x: 20.0, y: 14.6, speed: 1.2}
      - {x: 1.4, y: 14.6, speed: 1.2}
      - {x: 1.4, y: 1.4, speed: 1.2}
      - {x: 28.6, y: 1.4, speed: 1.2}
      - {x: 28.6, y: 14.6, speed: 1.2}
