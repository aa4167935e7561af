# Defaults of the detector's parameters (private namespace). SI units: metres, radians, seconds.
# The values in comments are the paper's (Dekan et al. 2018, Table 1) where it gives one.

# Returns nearer than this are the robot itself: read as too close (below range_min), they form
# no object and give the odometry no point. 0 keeps every return the scanner reports.
min_range: 0.0                 # m
# The robot's own body, learned: returns that keep their range while the scanner travels 1 m or
# turns a quarter turn, no farther than body_max_range, are read as too close from then on.
learn_body_mask: true
body_max_range: 1.0            # m

# Range noise of the scanner: sigma rises linearly from noise_sigma_near at noise_near_range to
# noise_sigma_far at noise_far_range (Hokuyo UTM-30LX datasheet: < 10 mm to 10 m, < 30 mm to 30 m).
noise_sigma_near: 0.010        # m
noise_near_range: 10.0         # m
noise_sigma_far: 0.030         # m
noise_far_range: 30.0          # m

# Segmentation (Figs. 1-5, eq. 1)
break_grazing_angle: 0.174532925 # rad (10 deg): surfaces seen more obliquely break into segments
break_noise_sigmas: 3.0        # noise allowance of the breakpoint threshold, in sigmas
max_gap_beams: 3               # the paper's small gap: at most 3 beams
gap_ellipse_sigmas: 1.5        # semi-axes of eq. 1's ellipse, in sigmas (paper: 1.5)
min_object_beams: 2            # smaller objects (isolated returns) are dropped

# Simplification (eqs. 2-5)
simplify_angle_threshold: 0.436332313  # rad, p (paper: 25 deg)
simplify_max_skipped: 5           # M (paper: 5)
simplify_angle_beams: 1           # m (paper: 1)
simplify_min_leg_length: 0.08     # m; 0 measures each leg over exactly m beams, as the paper

# Significant points (eqs. 6-10, eccentricity test)
outline_neighbourhood: 5       # beams (paper: 5)
corner_min_leg_length: 0.10    # m, mLen
corner_min_angle: 0.698131701 # rad, delta_m (paper: 40 deg)
corner_max_angle: 2.443460953 # rad, delta_M (paper: 140 deg)
eccentricity_ratio: 0.2        # of the chord (paper: 1/5)

# Output
marker_lifetime: 0.5           # s

# Frames and TF
odom_frame: odom               # fixed frame of moving_obstacles and laser_odom
base_frame: base_link          # the robot; base_frame -> scan frame from TF is the sensor's mounting
use_wheel_odometry: true       # TF odom_frame -> base_frame from another node is the ICP prior
publish_tf: false              # publish odom_frame -> base_frame, until another node does
tf_ownership_wait: 0.5         # s of scans to look for another publisher before publishing TF
tf_wait: 0.1                   # s a scan may wait for the wheel odometry at its stamp

# Matching of significant points between scans (Fig. 21)
match_distance: 0.15           # m, pairing gate for a static point
max_object_speed: 2.5          # m/s, fastest object: the gate grows by this times the scan interval; faster displacements are changes of shape
max_match_distance: 1.0        # m, largest gate
max_scan_interval: 5.0         # s, a longer gap restarts tracking
static_surface_fraction: 0.5   # a MOVING object lying this much where the scan one window earlier saw a surface is STATIC
static_surface_tolerance: 0.03 # m, (+ 3 sigmas) how close to that earlier surface counts as on it
free_space_entry_fraction: 0.75 # an object lying this much where the scan free_space_entry_age earlier, and the one before, saw through is MOVING (above 1: never)
free_space_entry_age: 0.1      # s, how much earlier that scan is

# Classification (eq. 16). paper_mode: true reproduces the paper (scan counts, rate-dependent).
paper_mode: false
paper_min_observations: 5      # dim(O) >= 5
paper_window_scans: 10         # at most 10 scans
paper_displacement_threshold: 0.2  # m, t
window_duration: 0.5           # s, velocity window
gait_cycle_duration: 1.2       # s, a leg that moved over this long is still walking while it stands
min_observation_time: 0.2      # s, UNKNOWN before; MOVING takes displacements this long
moving_speed: 0.3              # m/s, MOVING above
static_speed_ratio: 0.6        # back to STATIC below this fraction of moving_speed
min_speed_significance: 3.0    # speed / its sigma to become MOVING
corroborated_speed_significance: 2.0  # the same where the object's centroid corroborates the motion
corroboration_max_extent: 0.45 # m, widest object whose centroid can corroborate (a leg, not a surface seen in part)
min_real_fraction: 0.5         # share of displacements from real (not apparent) points
position_sigma: 0.02           # m, per-scan position noise of an object
lost_track_memory: 0.2         # s, a MOVING track (or a young one moving fast) whose object is seen no more is kept this long (0: not at all)
lost_track_distance: 0.2       # m, a new object this near to where it is expected continues it
hidden_obstacle_memory: 0.5    # s, a MOVING object seen no more is still reported this long at most (0: never)
hidden_obstacle_reach: 0.2     # m, a hidden object is moved on at its velocity this far at most
hidden_obstacle_covered_distance: 0.8  # m, a hidden object is not reported while a MOVING object is this near to where it is expected
hidden_obstacle_free_radius: 0.1  # m, a hidden object is reported until a scan sees this disc around where it is expected empty

# Groups: the legs of a person move as one (default rule only)
group_objects: true
group_member_max_extent: 0.45  # m, larger objects are never grouped
group_link_distance: 0.5       # m, small objects with nearer centroids form a group
group_max_span: 0.8            # m, a wider group is not one person
group_association_distance: 0.6  # m, a group continues the previous one predicted this near
group_memory: 0.3              # s, a lost group waits this long to be continued; young members hold it MOVING as long

# Laser odometry (MRPT CICP against a key scan)
icp_max_iterations: 100
icp_initial_match_distance: 0.75  # m
icp_initial_match_angle: 0.002617994 # rad
icp_threshold_decay: 0.5
icp_final_match_distance: 0.03    # m
icp_decimation: 1
icp_max_points: 250            # decimation grows so that at most this many points search (0: off)
icp_point_to_line_iterations: 0       # Gauss-Newton steps of the point-to-line refinement (0: off)
icp_point_to_line_match_distance: 0.3  # m, a point farther from the key scan is not matched in it
use_key_scan: true
key_scan_distance: 0.1         # m
key_scan_angle: 0.174532925 # rad
odometry_min_points: 20
odometry_min_goodness: 0.3
odometry_max_prior_difference_distance: 0.2  # m per scan
odometry_max_prior_difference_angle: 0.1     # rad per scan
odometry_max_speed: 3.0        # m/s
odometry_max_yaw_rate: 3.0     # rad/s
odometry_max_acceleration: 5.0           # m/s^2, without wheel odometry: a more abrupt ICP motion falls back
odometry_max_angular_acceleration: 10.0  # rad/s^2
odometry_min_constraint_ratio: 0.03
