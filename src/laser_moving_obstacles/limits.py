"""Bounds of what the package reads as a plausible scan, shared by the readers and the simulator."""

MAX_BEAMS = 1000000  # beams per scan: more than any planar scanner has
