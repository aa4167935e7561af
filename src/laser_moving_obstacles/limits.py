"""Bounds of what the package reads as a plausible scan, shared by the readers and the simulator."""

MAX_BEAMS = 1000000  # beams per scan: more than any planar scanner has
MAX_RANGE = 1000.0  # m, farthest return of a planar scanner
MIN_SCAN_TIME = 1e-3  # s between scans: no planar scanner sweeps faster than 1 kHz
MAX_SCAN_TIME = 10.0  # s between scans: nor slower than 0.1 Hz
