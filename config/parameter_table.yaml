# The one table of the detector's parameters: name, type, unit, default, valid range, group and
# meaning. config/default.yaml, cfg/Detector.cfg, the README's parameter tables and
# include/laser_moving_obstacles/core/detector_parameter_table.h (the C++ visitor, ranges and
# validation) are generated from it by scripts/generate_parameter_files; a test fails when any of
# them differs from what this table gives, or when a default of the C++ structs differs from it.
#
# Per parameter:
#   type: double, int, bool or string. unit: SI, or beams/points/scans/steps; '-' for none.
#   default: a number, true/false, a string, or 'N deg' for an angle in radians.
#   range: the valid values, an interval such as '[0, inf)', '(0, pi/2]' or '[match_distance, inf)'
#     (a bound may be another parameter of the same kind); doubles must also be finite.
#   reconfigure: [min, max] of the dynamic_reconfigure slider; absent: set at start only.
#   field: the member of DetectorParams it sets; absent: a setting of the ROS node itself.
#   meaning: one line. In depth: docs/parameters.md.
groups:
  - name: scanner
    title: Scanner and the robot's body
    parameters:
      - name: min_range
        type: double
        unit: m
        default: 0.0
        range: '[0, inf)'
        reconfigure: [0.0, 5.0]
        field: perception.min_range
        meaning: nearer returns are the robot itself, read as too close (below range_min)
      - name: learn_body_mask
        type: bool
        unit: '-'
        default: true
        reconfigure: []
        field: perception.body_mask.learn
        meaning: learn the beams that see the robot itself from its first 1 m or quarter turn of motion
      - name: body_max_range
        type: double
        unit: m
        default: 1.0
        range: '[0, 1000]'
        reconfigure: [0.0, 5.0]
        field: perception.body_mask.max_range
        meaning: only returns this near can be learned as the robot's body
      - name: noise_sigma_near
        type: double
        unit: m
        default: 0.010
        range: '(0, inf)'
        field: perception.noise.sigma_near
        meaning: range sigma up to noise_near_range (UTM-30LX datasheet, < 10 mm to 10 m)
      - name: noise_near_range
        type: double
        unit: m
        default: 10.0
        range: '[0, inf)'
        field: perception.noise.near_range
        meaning: range up to which the sigma is noise_sigma_near
      - name: noise_sigma_far
        type: double
        unit: m
        default: 0.030
        range: '(0, inf)'
        field: perception.noise.sigma_far
        meaning: range sigma from noise_far_range on (datasheet, < 30 mm to 30 m); linear in between
      - name: noise_far_range
        type: double
        unit: m
        default: 30.0
        range: '[noise_near_range, inf)'
        field: perception.noise.far_range
        meaning: range from which the sigma is noise_sigma_far

  - name: segmentation
    title: Segmentation (Figs. 1-5, eq. 1)
    parameters:
      - name: break_grazing_angle
        type: double
        unit: rad
        default: 10 deg
        range: '(0, pi/2)'
        reconfigure: [0.01, 1.5]
        field: perception.segmentation.break_grazing_angle
        meaning: neighbours stay in one segment while closer than a surface seen at this grazing angle spaces them
      - name: break_noise_sigmas
        type: double
        unit: '-'
        default: 3.0
        range: '[0, inf)'
        reconfigure: [0.0, 10.0]
        field: perception.segmentation.break_noise_sigmas
        meaning: noise allowance of the breakpoint threshold, in sigmas of the difference of two ranges
      - name: max_gap_beams
        type: int
        unit: beams
        default: 3
        range: '[0, 1000]'
        reconfigure: [0, 20]
        field: perception.segmentation.max_gap_beams
        meaning: segments at most this many beams apart are reconnected when eq. 1 holds (paper 3)
      - name: gap_ellipse_sigmas
        type: double
        unit: '-'
        default: 1.5
        range: '(0, inf)'
        field: perception.segmentation.gap_ellipse_sigmas
        meaning: semi-axes of eq. 1's ellipse, in sigmas (paper 1.5)
      - name: min_object_beams
        type: int
        unit: beams
        default: 2
        range: '[1, inf)'
        reconfigure: [1, 50]
        field: perception.segmentation.min_object_beams
        meaning: smaller objects (isolated returns) are dropped

  - name: simplification
    title: Simplification (eqs. 2-5)
    parameters:
      - name: simplify_angle_threshold
        type: double
        unit: rad
        default: 25 deg
        range: '(0, pi/2]'
        reconfigure: [0.01, pi/2]
        field: perception.simplification.angle_threshold
        meaning: p of eq. 4, a point is dropped while the outline turns less than this at it (Table 1)
      - name: simplify_max_skipped
        type: int
        unit: points
        default: 5
        range: '[0, inf)'
        reconfigure: [0, 100]
        field: perception.simplification.max_skipped
        meaning: M of eq. 4, at most this many consecutive points dropped (Table 1)
      - name: simplify_angle_beams
        type: int
        unit: beams
        default: 1
        range: '[1, inf)'
        field: perception.simplification.angle_beams
        meaning: m of eq. 5, beams a leg spans at least (Table 1)
      - name: simplify_min_leg_length
        type: double
        unit: m
        default: 0.08
        range: '[0, inf)'
        reconfigure: [0.0, 1.0]
        field: perception.simplification.min_leg_length
        meaning: legs are extended to this length before their direction is measured (0, the paper's per-beam rule)

  - name: significant_points
    title: Significant points (eqs. 6-10)
    parameters:
      - name: outline_neighbourhood
        type: int
        unit: beams
        default: 5
        range: '[1, inf)'
        field: perception.significant_points.outline_neighbourhood
        meaning: beams beyond an outline point that decide real or apparent (eqs. 6-8)
      - name: corner_min_leg_length
        type: double
        unit: m
        default: 0.10
        range: '[0, inf)'
        reconfigure: [0.0, 2.0]
        field: perception.significant_points.min_leg_length
        meaning: mLen of eq. 9, both legs of an inner corner at least this long
      - name: corner_min_angle
        type: double
        unit: rad
        default: 40 deg
        range: '[0, pi]'
        reconfigure: [0.0, pi]
        field: perception.significant_points.min_corner_angle
        meaning: delta_m of eq. 9, smallest interior angle of an inner corner (Table 1)
      - name: corner_max_angle
        type: double
        unit: rad
        default: 140 deg
        range: '[corner_min_angle, pi]'
        reconfigure: [0.0, pi]
        field: perception.significant_points.max_corner_angle
        meaning: delta_M of eq. 9, largest interior angle of an inner corner (Table 1)
      - name: eccentricity_ratio
        type: double
        unit: '-'
        default: 0.2
        range: '(0, inf)'
        reconfigure: [0.01, 1.0]
        field: perception.significant_points.eccentricity_ratio
        meaning: a corner-free object's farthest point from its chord is significant beyond this fraction of the chord (paper 1/5)

  - name: matching
    title: Matching, and what earlier scans saw (Fig. 21)
    parameters:
      - name: match_distance
        type: double
        unit: m
        default: 0.15
        range: '(0, inf)'
        reconfigure: [0.01, 2.0]
        field: detection.match_distance
        meaning: pairing gate of the significant points of a static object
      - name: max_object_speed
        type: double
        unit: m/s
        default: 2.5
        range: '[0, inf)'
        reconfigure: [0.0, 10.0]
        field: detection.tracker.max_object_speed
        meaning: fastest object, the gate grows by this times the scan interval; a faster displacement is a change of shape
      - name: max_match_distance
        type: double
        unit: m
        default: 1.0
        range: '[match_distance, inf)'
        field: detection.max_match_distance
        meaning: largest gate
      - name: max_scan_interval
        type: double
        unit: s
        default: 5.0
        range: '(0, inf)'
        field: detection.max_scan_interval
        meaning: a longer gap between scans restarts tracking
      - name: static_surface_fraction
        type: double
        unit: '-'
        default: 0.5
        range: '(0, inf)'
        field: detection.static_surface_fraction
        meaning: a MOVING object this much on a surface an earlier scan saw is STATIC (above 1, never)
      - name: static_surface_tolerance
        type: double
        unit: m
        default: 0.03
        range: '[0, inf)'
        field: detection.static_surface_tolerance
        meaning: how far from that earlier surface a point may be, plus 3 sigmas of a range difference
      - name: free_space_entry_fraction
        type: double
        unit: '-'
        default: 0.75
        range: '(0, inf)'
        field: detection.free_space_entry_fraction
        meaning: an object this much where two earlier scans saw through is MOVING (above 1, never)
      - name: free_space_entry_age
        type: double
        unit: s
        default: 0.1
        range: '(0, inf)'
        field: detection.free_space_entry_age
        meaning: how much earlier the scan compared for a free-space entry is; a reported entry holds this long
      - name: moving_confirmation_time
        type: double
        unit: s
        default: 0.025
        range: '[0, inf)'
        field: detection.moving_confirmation_time
        meaning: an object, or a person made of one object, is reported MOVING once its track has been MOVING this long (0, at once)

  - name: classification
    title: Classification (eq. 16 and the default rule)
    parameters:
      - name: paper_mode
        type: bool
        unit: '-'
        default: false
        reconfigure: []
        field: detection.tracker.mode
        field_values: [ClassificationMode::RateIndependent, ClassificationMode::PaperFaithful]
        meaning: eq. 16 as in the paper, in scan counts; false, the rate-independent rule
      - name: paper_min_observations
        type: int
        unit: scans
        default: 5
        range: '[1, inf)'
        reconfigure: [1, 100]
        field: detection.tracker.paper_min_observations
        meaning: dim(O) of eq. 16
      - name: paper_window_scans
        type: int
        unit: scans
        default: 10
        range: '[1, inf)'
        reconfigure: [1, 200]
        field: detection.tracker.paper_window_scans
        meaning: the window of eq. 16
      - name: paper_displacement_threshold
        type: double
        unit: m
        default: 0.2
        range: '(0, inf)'
        reconfigure: [0.01, 5.0]
        field: detection.tracker.paper_displacement_threshold
        meaning: t of eq. 16
      - name: window_duration
        type: double
        unit: s
        default: 0.5
        range: '(0, inf)'
        reconfigure: [0.05, 10.0]
        field: detection.tracker.window_duration
        meaning: velocity window of the default rule
      - name: gait_cycle_duration
        type: double
        unit: s
        default: 1.2
        range: '(0, inf)'
        reconfigure: [0.1, 10.0]
        field: detection.tracker.gait_cycle_duration
        meaning: a leg that moved over this long is still walking while it stands
      - name: min_observation_time
        type: double
        unit: s
        default: 0.2
        range: '[0, inf)'
        reconfigure: [0.0, 10.0]
        field: detection.tracker.min_observation_time
        meaning: UNKNOWN before; becoming MOVING takes displacements covering this long
      - name: moving_speed
        type: double
        unit: m/s
        default: 0.3
        range: '(0, inf)'
        reconfigure: [0.01, 5.0]
        field: detection.tracker.moving_speed
        meaning: MOVING above this speed
      - name: static_speed_ratio
        type: double
        unit: '-'
        default: 0.6
        range: '[0, 1]'
        reconfigure: [0.0, 1.0]
        field: detection.tracker.static_speed_ratio
        meaning: back to STATIC below this fraction of moving_speed
      - name: min_speed_significance
        type: double
        unit: '-'
        default: 3.0
        range: '[0, inf)'
        reconfigure: [0.0, 20.0]
        field: detection.tracker.min_speed_significance
        meaning: speed over its standard deviation needed to become MOVING
      - name: corroborated_speed_significance
        type: double
        unit: '-'
        default: 2.0
        range: '[0, inf)'
        reconfigure: [0.0, 20.0]
        field: detection.tracker.corroborated_speed_significance
        meaning: the same where the object's centroid corroborates the motion
      - name: corroboration_max_extent
        type: double
        unit: m
        default: 0.45
        range: '[0, inf)'
        reconfigure: [0.0, 5.0]
        field: detection.tracker.corroboration_max_extent
        meaning: widest object whose centroid can corroborate its motion (a leg, not a surface seen in part)
      - name: min_real_fraction
        type: double
        unit: '-'
        default: 0.5
        range: '[0, 1]'
        reconfigure: [0.0, 1.0]
        field: detection.tracker.min_real_fraction
        meaning: share of the window's displacements that must come from real (not apparent) points
      - name: position_sigma
        type: double
        unit: m
        default: 0.02
        range: '(0, inf)'
        field: detection.tracker.position_sigma
        meaning: per-scan position noise of an object (floor of the velocity covariance)
      - name: lost_track_memory
        type: double
        unit: s
        default: 0.2
        range: '[0, inf)'
        reconfigure: [0.0, 5.0]
        field: detection.tracker.lost_track_memory
        meaning: a MOVING track (or a young fast one) seen no more is kept this long to be continued (0, not at all)
      - name: lost_track_distance
        type: double
        unit: m
        default: 0.2
        range: '[0, inf)'
        reconfigure: [0.0, 2.0]
        field: detection.tracker.lost_track_distance
        meaning: a new object this near to where a kept track is expected continues it

  - name: hidden_obstacles
    title: MOVING objects the scan cannot see
    parameters:
      - name: hidden_obstacle_memory
        type: double
        unit: s
        default: 0.5
        range: '[0, inf)'
        reconfigure: [0.0, 5.0]
        field: detection.hidden.memory
        meaning: a MOVING object seen no more is still reported this long at most (0, never)
      - name: hidden_obstacle_reach
        type: double
        unit: m
        default: 0.2
        range: '[0, inf)'
        reconfigure: [0.0, 2.0]
        field: detection.hidden.reach
        meaning: it is moved on at its velocity this far at most
      - name: hidden_obstacle_covered_distance
        type: double
        unit: m
        default: 0.8
        range: '[0, inf)'
        reconfigure: [0.0, 2.0]
        field: detection.hidden.covered_distance
        meaning: it is not reported while a MOVING object is this near to where it is expected
      - name: hidden_obstacle_free_radius
        type: double
        unit: m
        default: 0.1
        range: '(0, inf)'
        reconfigure: [0.01, 1.0]
        field: detection.hidden.free_radius
        meaning: it is reported until a scan sees this disc around where it is expected empty

  - name: groups
    title: 'People: groups of legs (default rule only)'
    parameters:
      - name: group_objects
        type: bool
        unit: '-'
        default: true
        reconfigure: []
        field: detection.groups.enabled
        meaning: the legs of a person move as one, and are published as one obstacle
      - name: group_member_max_extent
        type: double
        unit: m
        default: 0.45
        range: '(0, inf)'
        reconfigure: [0.05, 2.0]
        field: detection.groups.member_max_extent
        meaning: larger objects (bounding-box diagonal of their beams) are never grouped
      - name: group_link_distance
        type: double
        unit: m
        default: 0.5
        range: '(0, inf)'
        reconfigure: [0.05, 2.0]
        field: detection.groups.link_distance
        meaning: small objects with nearer centroids form a group
      - name: group_max_span
        type: double
        unit: m
        default: 0.8
        range: '[group_link_distance, inf)'
        reconfigure: [0.05, 5.0]
        field: detection.groups.max_span
        meaning: a group whose members spread wider is not one person
      - name: group_association_distance
        type: double
        unit: m
        default: 0.6
        range: '(0, inf)'
        reconfigure: [0.05, 2.0]
        field: detection.groups.association_distance
        meaning: a group continues the previous one whose predicted position is this near
      - name: group_memory
        type: double
        unit: s
        default: 0.3
        range: '[0, inf)'
        reconfigure: [0.0, 5.0]
        field: detection.groups.memory
        meaning: a lost group waits this long to be continued; young members hold it MOVING as long

  - name: odometry
    title: Laser odometry (MRPT CICP against a key scan)
    parameters:
      - name: icp_max_iterations
        type: int
        unit: '-'
        default: 100
        range: '[1, 100000]'
        field: detection.odometry.max_iterations
        meaning: MRPT CICP maxIterations
      - name: icp_initial_match_distance
        type: double
        unit: m
        default: 0.75
        range: '(0, inf)'
        field: detection.odometry.initial_match_distance
        meaning: CICP thresholdDist, the capture range
      - name: icp_initial_match_angle
        type: double
        unit: rad
        default: 0.15 deg
        range: '[0, pi]'
        field: detection.odometry.initial_match_angle
        meaning: CICP thresholdAng
      - name: icp_threshold_decay
        type: double
        unit: '-'
        default: 0.5
        range: '(0, 1)'
        field: detection.odometry.threshold_decay
        meaning: CICP ALFA
      - name: icp_final_match_distance
        type: double
        unit: m
        default: 0.03
        range: '(0, icp_initial_match_distance]'
        field: detection.odometry.final_match_distance
        meaning: CICP smallestThresholdDist
      - name: icp_decimation
        type: int
        unit: '-'
        default: 1
        range: '[1, inf)'
        field: detection.odometry.decimation
        meaning: CICP corresponding_points_decimation, at least
      - name: icp_max_points
        type: int
        unit: points
        default: 250
        range: '[0, inf)'
        field: detection.odometry.max_icp_points
        meaning: the decimation grows so that at most this many points look for a match (0, off)
      - name: icp_point_to_line_iterations
        type: int
        unit: steps
        default: 0
        range: '[0, 1000]'
        field: detection.odometry.point_to_line_iterations
        meaning: Gauss-Newton steps of the point-to-line refinement after MRPT's alignment (0, off)
      - name: icp_point_to_line_match_distance
        type: double
        unit: m
        default: 0.3
        range: '(0, inf)'
        field: detection.odometry.point_to_line_match_distance
        meaning: a point farther than this from the key scan has no match in the refinement
      - name: use_key_scan
        type: bool
        unit: '-'
        default: true
        field: detection.odometry.use_key_scan
        meaning: match against a key scan instead of the previous scan (no scan-to-scan bias at 40 Hz)
      - name: key_scan_distance
        type: double
        unit: m
        default: 0.1
        range: '(0, inf)'
        field: detection.odometry.key_scan_distance
        meaning: the key scan is renewed after this travel
      - name: key_scan_angle
        type: double
        unit: rad
        default: 10 deg
        range: '(0, pi]'
        field: detection.odometry.key_scan_angle
        meaning: ... or this turn
      - name: odometry_min_points
        type: int
        unit: points
        default: 20
        range: '[0, inf)'
        field: detection.odometry.min_points
        meaning: with fewer points the prior is used
      - name: odometry_min_goodness
        type: double
        unit: '-'
        default: 0.3
        range: '[0, 1]'
        field: detection.odometry.min_goodness
        meaning: ICP's matched fraction below which the prior is used
      - name: odometry_max_prior_difference_distance
        type: double
        unit: m
        default: 0.2
        range: '(0, inf)'
        field: detection.odometry.max_prior_difference_distance
        meaning: ICP farther from the wheels per scan needs a second alignment from the constant-velocity guess to confirm it
      - name: odometry_max_prior_difference_angle
        type: double
        unit: rad
        default: 0.1
        range: '(0, pi]'
        field: detection.odometry.max_prior_difference_angle
        meaning: the same for the turn per scan
      - name: odometry_max_speed
        type: double
        unit: m/s
        default: 3.0
        range: '(0, inf)'
        field: detection.odometry.max_speed
        meaning: a faster ICP motion falls back to the prior
      - name: odometry_max_yaw_rate
        type: double
        unit: rad/s
        default: 3.0
        range: '(0, inf)'
        field: detection.odometry.max_yaw_rate
        meaning: a faster ICP turn falls back to the prior
      - name: odometry_max_acceleration
        type: double
        unit: m/s^2
        default: 5.0
        range: '(0, inf)'
        field: detection.odometry.max_acceleration
        meaning: without wheels, an ICP motion needing more (plus 3 sigmas of the guess) falls back; two in a row are believed
      - name: odometry_max_angular_acceleration
        type: double
        unit: rad/s^2
        default: 10.0
        range: '(0, inf)'
        field: detection.odometry.max_angular_acceleration
        meaning: the same for the turn
      - name: odometry_min_constraint_ratio
        type: double
        unit: '-'
        default: 0.03
        range: '[0, 1]'
        field: detection.odometry.min_constraint_ratio
        meaning: below this, a corridor; the prior is used along its free direction

  - name: node
    title: The ROS node (frames, TF, markers)
    parameters:
      - name: odom_frame
        type: string
        unit: '-'
        default: odom
        meaning: fixed frame of moving_obstacles, laser_odom and the TF
      - name: base_frame
        type: string
        unit: '-'
        default: base_link
        meaning: the robot; base_frame to scan frame from TF is the scanner's mounting
      - name: use_wheel_odometry
        type: bool
        unit: '-'
        default: true
        meaning: TF odom_frame to base_frame from another node is the ICP prior
      - name: publish_tf
        type: bool
        unit: '-'
        default: false
        meaning: publish odom_frame to base_frame from the laser odometry, until another node does
      - name: tf_ownership_wait
        type: double
        unit: s
        default: 0.5
        range: '[0, inf)'
        meaning: how long to look for another publisher of that transform before publishing it
      - name: tf_wait
        type: double
        unit: s
        default: 0.1
        range: '[0, inf)'
        meaning: longest wait of a scan for the wheel odometry at its stamp (0, no wait)
      - name: marker_lifetime
        type: double
        unit: s
        default: 0.5
        range: '[0, inf)'
        meaning: how long RViz keeps a marker
