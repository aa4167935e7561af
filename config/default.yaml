# Defaults of the detector's parameters (private namespace). SI units: metres, radians, seconds.
# The values in comments are the paper's (Dekan et al. 2018, Table 1) where it gives one.

# Range noise of the scanner: sigma rises linearly from noise_sigma_near at noise_near_range to
# noise_sigma_far at noise_far_range (Hokuyo UTM-30LX datasheet: < 10 mm to 10 m, < 30 mm to 30 m).
noise_sigma_near: 0.010        # m
noise_near_range: 10.0         # m
noise_sigma_far: 0.030         # m
noise_far_range: 30.0          # m

# Segmentation (Figs. 1-5, eq. 1)
break_grazing_angle: 0.1745    # rad (10 deg): surfaces seen more obliquely break into segments
break_noise_sigmas: 3.0        # noise allowance of the breakpoint threshold, in sigmas
max_gap_beams: 3               # the paper's small gap: at most 3 beams
gap_ellipse_sigmas: 1.5        # semi-axes of eq. 1's ellipse, in sigmas (paper: 1.5)
min_object_beams: 2            # smaller objects (isolated returns) are dropped

# Simplification (eqs. 2-5)
simplify_angle_threshold: 0.4363  # rad, p (paper: 25 deg)
simplify_max_skipped: 5           # M (paper: 5)
simplify_angle_beams: 1           # m (paper: 1)
simplify_min_leg_length: 0.08     # m; 0 measures each leg over exactly m beams, as the paper

# Significant points (eqs. 6-10, eccentricity test)
outline_neighbourhood: 5       # beams (paper: 5)
corner_min_leg_length: 0.10    # m, mLen
corner_min_angle: 0.6981       # rad, delta_m (paper: 40 deg)
corner_max_angle: 2.4435       # rad, delta_M (paper: 140 deg)
eccentricity_ratio: 0.2        # of the chord (paper: 1/5)

# Output
marker_lifetime: 0.5           # s
