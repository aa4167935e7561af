"""The probabilistic range model: from exact ray-cast hits to the ranges a scanner reports.

Per beam, in this order: no return when the surface returns too little light (range beyond the
detection range of its reflectivity and incidence angle, or a specular surface seen off its
normal) or by random dropout; range noise of distance-, material- and incidence-dependent sigma
plus bias and scale error; mixed pixels at depth discontinuities; rounding to the range
resolution; REP-117 codes: +inf for no return or beyond range_max, -inf below range_min.
"""
import numpy as np

from .materials import MATERIALS, MATERIAL_NAMES

_REFLECTIVITY = np.array([MATERIALS[n].reflectivity for n in MATERIAL_NAMES] + [0.0])
_SIGMA_FACTOR = np.array([MATERIALS[n].sigma_factor for n in MATERIAL_NAMES] + [1.0])
_DROPOUT = np.array([MATERIALS[n].dropout_probability for n in MATERIAL_NAMES] + [0.0])
_SPECULAR_COS = np.array([np.cos(MATERIALS[n].specular_half_angle) if MATERIALS[n].specular_half_angle > 0
                          else 2.0 for n in MATERIAL_NAMES] + [2.0])
_SPECULAR_REFLECTIVITY = np.array([MATERIALS[n].specular_reflectivity for n in MATERIAL_NAMES] + [0.0])


def ideal_ranges(scanner, hits):
    """Noise-free ranges with REP-117 codes (what an exact scanner would report)."""
    ranges = hits.ranges.copy()
    ranges[ranges > scanner.range_max] = np.inf
    ranges[ranges < scanner.range_min] = -np.inf
    return ranges


def detection_range(scanner, materials, incidence_cos):
    """m, farthest range at which a surface still returns: range_max scaled by the square root of
    the returned power relative to the reference target (power ~ reflectivity cos(incidence) / r^2)."""
    reflectivity = _REFLECTIVITY[materials]
    specular = incidence_cos >= _SPECULAR_COS[materials]
    reflectivity = np.where(specular, _SPECULAR_REFLECTIVITY[materials], reflectivity)
    power = reflectivity * incidence_cos / scanner.reference_reflectivity
    detect = scanner.range_max * np.sqrt(np.minimum(np.maximum(power, 0.0), 1.0))
    return np.where(incidence_cos >= scanner.incidence_cos_min, detect, 0.0)


def range_sigma(scanner, ranges, materials, incidence_cos):
    """m, sigma of each beam: the scanner's sigma(r) times the material's factor, divided by
    sqrt(cos(incidence)) (sigma grows as the returned power falls)."""
    cos = np.maximum(incidence_cos, scanner.incidence_cos_min)
    return scanner.sigma(ranges) * _SIGMA_FACTOR[materials] / np.sqrt(cos)


def depth_edges(ranges, min_jump):
    """Indices i where beams i and i + 1 are both finite and differ by more than min_jump."""
    finite = np.isfinite(ranges)
    jump = np.abs(np.diff(np.where(finite, ranges, 0.0)))
    return np.flatnonzero(finite[:-1] & finite[1:] & (jump > min_jump))


def measured_ranges(scanner, hits, rng):
    """Noisy ranges of one scan. Draws a fixed number of random values per beam, so one seed
    gives the same stream whatever the scene."""
    count = len(hits.ranges)
    uniform_drop, uniform_mix, weight_mix, uniform_side = rng.random((4, count))
    side_mix = uniform_side < 0.5
    gaussian = rng.standard_normal(count)

    exact = hits.ranges
    materials = np.where(hits.materials >= 0, hits.materials, len(MATERIAL_NAMES))
    finite = np.isfinite(exact)
    safe_exact = np.where(finite, exact, 0.0)
    dropout = 1.0 - (1.0 - _DROPOUT[materials]) * (1.0 - scanner.dropout_probability)
    returned = (finite & (safe_exact <= detection_range(scanner, materials, hits.incidence_cos))
                & (uniform_drop >= dropout))
    sigma = range_sigma(scanner, safe_exact, materials, hits.incidence_cos)
    noisy = (safe_exact * (1.0 + scanner.range_scale_error) + scanner.range_bias + sigma * gaussian)
    noisy = np.where(returned, noisy, np.inf)

    # mixed pixel: a beam at a depth edge returns a range between foreground and background
    edges = depth_edges(noisy, scanner.mixed_pixel_min_jump)
    if len(edges):
        edges = edges[uniform_mix[edges] < scanner.mixed_pixel_probability]
        beam = edges + side_mix[edges]
        near = np.minimum(noisy[edges], noisy[edges + 1])
        far = np.maximum(noisy[edges], noisy[edges + 1])
        noisy[beam] = near + weight_mix[edges] * (far - near)

    if scanner.range_resolution > 0:
        noisy = np.round(noisy / scanner.range_resolution) * scanner.range_resolution
    noisy[noisy > scanner.range_max] = np.inf
    noisy[noisy < scanner.range_min] = -np.inf
    return noisy
