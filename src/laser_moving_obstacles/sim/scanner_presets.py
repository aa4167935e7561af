"""Parameter sets of common planar scanners, from their datasheets (figures quoted inline;
docs/simulator.md lists the sources)."""
import math

from .scanner import ScannerModel

PRESETS = {
    # Hokuyo UTM-30LX datasheet: 270 deg, 0.25 deg (1440 steps per turn, 1081 beams), 0.1-30 m
    # guaranteed on white Kent sheet, 25 ms per scan; repeatability sigma < 10 mm to 10 m,
    # < 30 mm to 30 m; accuracy +-30 mm to 10 m, +-50 mm beyond (the bound for range_bias).
    'utm30lx': ScannerModel(
        name='utm30lx', beams=1081, angle_min=math.radians(-135.0),
        angle_increment=math.radians(0.25), range_min=0.1, range_max=30.0,
        scan_time=0.025, time_increment=0.025 / 1440,
        sigma_near=0.010, near_range=10.0, sigma_far=0.030, far_range=30.0),
    # Hokuyo URG-04LX datasheet: 240 deg, 360/1024 deg (683 beams), 0.02-4 m guaranteed
    # (5.6 m reported), 100 ms per scan; accuracy +-10 mm to 1 m, +-1 % of range to 4 m.
    'urg04lx': ScannerModel(
        name='urg04lx', beams=683, angle_min=-(682 / 2) * 2 * math.pi / 1024,
        angle_increment=2 * math.pi / 1024, range_min=0.02, range_max=5.6,
        scan_time=0.1, time_increment=0.1 / 1024,
        sigma_near=0.010, near_range=1.0, sigma_far=0.040, far_range=4.0,
        range_resolution=0.001),
    # SICK LMS111 datasheet: 270 deg, 0.5 deg at 50 Hz (541 beams), 0.5-20 m; statistical error
    # 12 mm (1 sigma), systematic error +-30 mm.
    'lms111': ScannerModel(
        name='lms111', beams=541, angle_min=math.radians(-135.0),
        angle_increment=math.radians(0.5), range_min=0.5, range_max=20.0,
        scan_time=0.02, time_increment=0.02 / 720,
        sigma_near=0.012, near_range=0.5, sigma_far=0.012, far_range=20.0),
    # The scanner of the shared leg_tracker recordings (a wheelchair robot; no datasheet, measured
    # from its scans): 270 deg in 768 beams (1024 steps per turn), 7.5 Hz, 0.03-11 m; sigma
    # taken as a Hokuyo's of that class, 10 mm to 5 m, 30 mm at 11 m.
    'wheelchair_768': ScannerModel(
        name='wheelchair_768', beams=768, angle_min=math.radians(-135.0),
        angle_increment=2 * math.pi / 1024, range_min=0.03, range_max=11.0,
        scan_time=1.0 / 7.5, time_increment=1.0 / 7.5 / 1024,
        sigma_near=0.010, near_range=5.0, sigma_far=0.030, far_range=11.0),
    # Slamtec RPLIDAR A1 datasheet: 360 deg, <= 1 deg (360 beams at 5.5 Hz), 0.15-12 m; accuracy
    # < 1 % of range (taken as sigma 1 % of range from 3 m to 12 m, 30 mm below 3 m).
    'rplidar_a1': ScannerModel(
        name='rplidar_a1', beams=360, angle_min=-math.pi, angle_increment=math.radians(1.0),
        range_min=0.15, range_max=12.0,
        scan_time=1.0 / 5.5, time_increment=1.0 / 5.5 / 360,
        sigma_near=0.030, near_range=3.0, sigma_far=0.120, far_range=12.0),
}
PRESET_NAMES = tuple(PRESETS)
DEFAULT_PRESET = 'utm30lx'
