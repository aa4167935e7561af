"""Object-by-object reading of Table 2 against the paper: better or worse, and the reason the
measured figures point to (the scanner model, the filter, the shape of the object)."""
from .table2 import circle_chord_rmse

MEDIAN_OF_THREE_SIGMA_RATIO = 0.67   # sigma of the median of 3 Gaussian samples / sigma of one


def verdict(measured, paper, tolerance=0.1):
    """'better', 'worse' or 'same' for an error figure (lower is better), 'same' within
    tolerance x the paper's value."""
    if abs(measured - paper) <= tolerance * paper:
        return 'same'
    return 'better' if measured < paper else 'worse'


def explain_object(row, static_object):
    """One paragraph for an object of compare_with_paper(), with the world's StaticObject."""
    noise, filtered, simplified = row['measured_mm']
    paper_noise, paper_filtered, paper_simplified = row['paper_mm']
    parts = []
    noise_verdict = verdict(noise, paper_noise)
    if noise_verdict == 'same':
        parts.append('Range noise as in the paper (%.1f against %.1f mm).' % (noise, paper_noise))
    else:
        parts.append('Range noise %s than the paper (%.1f against %.1f mm): the simulator draws it from the '
                     'UTM-30LX datasheet (sigma 10 mm up to 10 m, growing with the incidence angle), not '
                     "from the paper's own probabilistic model (ref. 53)."
                     % ('higher' if noise > paper_noise else 'lower', noise, paper_noise))
    if row['filtered_over_noise'] is not None:
        parts.append('The 3-beam median keeps %.0f %% of the noise (%.0f %% expected for Gaussian noise); '
                     "the paper's filter kept %.0f %%."
                     % (100 * row['filtered_over_noise'], 100 * MEDIAN_OF_THREE_SIGMA_RATIO,
                        100 * row['paper_filtered_over_noise']))
        if row['filtered_over_noise'] > 1.0:
            parts.append('Filtered above the noise: where both neighbours of an edge beam return nothing, the '
                         'median takes the no-returns as 0 m (evaluation/simplification.py).')
    simplified_verdict = verdict(simplified, paper_simplified)
    lead = {'same': 'Simplified RMSE as in the paper', 'better': 'Simplified RMSE better than the paper',
            'worse': 'Simplified RMSE worse than the paper'}[simplified_verdict]
    parts.append('%s (%.2f against %.2f mm, compression 1:%.0f).' % (lead, simplified, paper_simplified,
                                                                     row['compression']))
    kind = row['kind']
    if kind == 'circle' and len(static_object.circles):
        radius = float(static_object.circles[0][2])
        predicted = 1000.0 * circle_chord_rmse(row['mean_edge_m'], radius)
        parts.append('A circle of radius %.2f m is drawn with chords of %.2f m on average; a chord that long '
                     'leaves the arc by %.2f mm RMS, so the error is the price of the compression, as in the '
                     "paper's object 9." % (radius, row['mean_edge_m'], predicted))
    elif kind == 'wall':
        parts.append('Flat faces: the outline lies on the true lines and the error left is where a vertex '
                     'is placed from noisy beams: with an edge every %.2f m each vertex carries about the '
                     'range noise (simplified / noise = %.2f here).' % (row['mean_edge_m'], simplified / noise))
    else:
        parts.append('Flat faces meeting at corners: the error comes from vertices placed from noisy beams '
                     '(an edge every %.2f m, simplified / noise = %.2f) and from corners the outline cuts.'
                     % (row['mean_edge_m'], simplified / noise))
    return ' '.join(parts)
