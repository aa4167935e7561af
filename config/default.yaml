# Defaults of the detector's parameters (private namespace). SI units: metres, radians, seconds.
# Generated from config/parameter_table.yaml by scripts/generate_parameter_files: do not edit.
# Ranges and meanings: README.md, Parameters; in depth: docs/parameters.md.

# Scanner and the robot's body
min_range: 0.0  # m: nearer returns are the robot itself, read as too close (below range_min)
learn_body_mask: true  # learn the beams that see the robot itself from its first 1 m or quarter turn of motion
body_max_range: 1.0  # m: only returns this near can be learned as the robot's body
noise_sigma_near: 0.01  # m: range sigma up to noise_near_range (UTM-30LX datasheet, < 10 mm to 10 m)
noise_near_range: 10.0  # m: range up to which the sigma is noise_sigma_near
noise_sigma_far: 0.03  # m: range sigma from noise_far_range on (datasheet, < 30 mm to 30 m); linear in between
noise_far_range: 30.0  # m: range from which the sigma is noise_sigma_far

# Segmentation (Figs. 1-5, eq. 1)
break_grazing_angle: 0.174532925  # rad: neighbours stay in one segment while closer than a surface seen at this grazing angle spaces them
break_noise_sigmas: 3.0  # noise allowance of the breakpoint threshold, in sigmas of the difference of two ranges
max_gap_beams: 3  # beams: segments at most this many beams apart are reconnected when eq. 1 holds (paper 3)
gap_ellipse_sigmas: 1.5  # semi-axes of eq. 1's ellipse, in sigmas (paper 1.5)
min_object_beams: 2  # beams: smaller objects (isolated returns) are dropped

# Simplification (eqs. 2-5)
simplify_angle_threshold: 0.436332313  # rad: p of eq. 4, a point is dropped while the outline turns less than this at it (Table 1)
simplify_max_skipped: 5  # points: M of eq. 4, at most this many consecutive points dropped (Table 1)
simplify_angle_beams: 1  # beams: m of eq. 5, beams a leg spans at least (Table 1)
simplify_min_leg_length: 0.08  # m: legs are extended to this length before their direction is measured (0, the paper's per-beam rule)

# Significant points (eqs. 6-10)
outline_neighbourhood: 5  # beams: beams beyond an outline point that decide real or apparent (eqs. 6-8)
corner_min_leg_length: 0.1  # m: mLen of eq. 9, both legs of an inner corner at least this long
corner_min_angle: 0.698131701  # rad: delta_m of eq. 9, smallest interior angle of an inner corner (Table 1)
corner_max_angle: 2.443460953  # rad: delta_M of eq. 9, largest interior angle of an inner corner (Table 1)
eccentricity_ratio: 0.2  # a corner-free object's farthest point from its chord is significant beyond this fraction of the chord (paper 1/5)

# Matching, and what earlier scans saw (Fig. 21)
match_distance: 0.15  # m: pairing gate of the significant points of a static object
max_object_speed: 2.5  # m/s: fastest object, the gate grows by this times the scan interval; a faster displacement is a change of shape
max_match_distance: 1.0  # m: largest gate
max_scan_interval: 5.0  # s: a longer gap between scans restarts tracking
static_surface_fraction: 0.5  # a MOVING object this much on a surface an earlier scan saw is STATIC (above 1, never)
static_surface_tolerance: 0.03  # m: how far from that earlier surface a point may be, plus 3 sigmas of a range difference
free_space_entry_fraction: 0.75  # an object this much where two earlier scans saw through is MOVING (above 1, never)
free_space_entry_age: 0.1  # s: how much earlier the scan compared for a free-space entry is; a reported entry holds this long
moving_confirmation_time: 0.025  # s: an object, or a person made of one object, is reported MOVING once its track has been MOVING this long (0, at once)

# Classification (eq. 16 and the default rule)
paper_mode: false  # eq. 16 as in the paper, in scan counts; false, the rate-independent rule
paper_min_observations: 5  # scans: dim(O) of eq. 16
paper_window_scans: 10  # scans: the window of eq. 16
paper_displacement_threshold: 0.2  # m: t of eq. 16
window_duration: 0.5  # s: velocity window of the default rule
gait_cycle_duration: 1.2  # s: a leg that moved over this long is still walking while it stands
min_observation_time: 0.2  # s: UNKNOWN before; becoming MOVING takes displacements covering this long
moving_speed: 0.3  # m/s: MOVING above this speed
static_speed_ratio: 0.6  # back to STATIC below this fraction of moving_speed
min_speed_significance: 3.0  # speed over its standard deviation needed to become MOVING
corroborated_speed_significance: 2.0  # the same where the object's centroid corroborates the motion
corroboration_max_extent: 0.45  # m: widest object whose centroid can corroborate its motion (a leg, not a surface seen in part)
min_real_fraction: 0.5  # share of the window's displacements that must come from real (not apparent) points
position_sigma: 0.02  # m: per-scan position noise of an object (floor of the velocity covariance)
lost_track_memory: 0.2  # s: a MOVING track (or a young fast one) seen no more is kept this long to be continued (0, not at all)
lost_track_distance: 0.2  # m: a new object this near to where a kept track is expected continues it

# MOVING objects the scan cannot see
hidden_obstacle_memory: 0.5  # s: a MOVING object seen no more is still reported this long at most (0, never)
hidden_obstacle_reach: 0.2  # m: it is moved on at its velocity this far at most
hidden_obstacle_covered_distance: 0.8  # m: it is not reported while a MOVING object is this near to where it is expected
hidden_obstacle_free_radius: 0.1  # m: it is reported until a scan sees this disc around where it is expected empty

# People: groups of legs (default rule only)
group_objects: true  # the legs of a person move as one, and are published as one obstacle
group_member_max_extent: 0.45  # m: larger objects (bounding-box diagonal of their beams) are never grouped
group_link_distance: 0.5  # m: small objects with nearer centroids form a group
group_max_span: 0.8  # m: a group whose members spread wider is not one person
group_association_distance: 0.6  # m: a group continues the previous one whose predicted position is this near
group_memory: 0.3  # s: a lost group waits this long to be continued; young members hold it MOVING as long

# Laser odometry (MRPT CICP against a key scan)
icp_max_iterations: 100  # MRPT CICP maxIterations
icp_initial_match_distance: 0.75  # m: CICP thresholdDist, the capture range
icp_initial_match_angle: 0.002617994  # rad: CICP thresholdAng
icp_threshold_decay: 0.5  # CICP ALFA
icp_final_match_distance: 0.03  # m: CICP smallestThresholdDist
icp_decimation: 1  # CICP corresponding_points_decimation, at least
icp_max_points: 250  # points: the decimation grows so that at most this many points look for a match (0, off)
icp_point_to_line_iterations: 0  # steps: Gauss-Newton steps of the point-to-line refinement after MRPT's alignment (0, off)
icp_point_to_line_match_distance: 0.3  # m: a point farther than this from the key scan has no match in the refinement
use_key_scan: true  # match against a key scan instead of the previous scan (no scan-to-scan bias at 40 Hz)
key_scan_distance: 0.1  # m: the key scan is renewed after this travel
key_scan_angle: 0.174532925  # rad: ... or this turn
odometry_min_points: 20  # points: with fewer points the prior is used
odometry_min_goodness: 0.3  # ICP's matched fraction below which the prior is used
odometry_max_prior_difference_distance: 0.2  # m: ICP farther from the wheels per scan needs a second alignment from the constant-velocity guess to confirm it
odometry_max_prior_difference_angle: 0.1  # rad: the same for the turn per scan
odometry_max_speed: 3.0  # m/s: a faster ICP motion falls back to the prior
odometry_max_yaw_rate: 3.0  # rad/s: a faster ICP turn falls back to the prior
odometry_max_acceleration: 5.0  # m/s^2: without wheels, an ICP motion needing more (plus 3 sigmas of the guess) falls back; two in a row are believed
odometry_max_angular_acceleration: 10.0  # rad/s^2: the same for the turn
odometry_min_constraint_ratio: 0.03  # below this, a corridor; the prior is used along its free direction

# The ROS node (frames, TF, markers)
odom_frame: odom  # fixed frame of moving_obstacles, laser_odom and the TF
base_frame: base_link  # the robot; base_frame to scan frame from TF is the scanner's mounting
use_wheel_odometry: true  # TF odom_frame to base_frame from another node is the ICP prior
publish_tf: false  # publish odom_frame to base_frame from the laser odometry, until another node does
tf_ownership_wait: 0.5  # s: how long to look for another publisher of that transform before publishing it
tf_wait: 0.1  # s: longest wait of a scan for the wheel odometry at its stamp (0, no wait)
marker_lifetime: 0.5  # s: how long RViz keeps a marker
