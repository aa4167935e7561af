"""Surface materials: how strongly a surface returns the laser, and how noisy and unreliable the
return is. The sensor model scales the scanner's noise and detection range with these."""
from dataclasses import dataclass


@dataclass(frozen=True)
class Material:
    """Optical behaviour of a surface for a near-infrared time-of-flight scanner."""
    name: str
    reflectivity: float          # diffuse reflectance, 0..1 (white Kent paper is about 0.9)
    sigma_factor: float          # multiplies the scanner's range sigma
    dropout_probability: float   # probability that a beam on it returns nothing
    specular_half_angle: float = 0.0  # rad; > 0: shiny, returns only near normal incidence
    specular_reflectivity: float = 0.0  # reflectance inside specular_half_angle


# Reflectances: black paper / dark fabric about 0.1, painted walls and cardboard about 0.5, white
# paper about 0.9 (the datasheet's "white Kent sheet"); polished metal and glass are specular.
MATERIALS = {
    'dark': Material('dark', reflectivity=0.10, sigma_factor=1.5, dropout_probability=0.02),
    'normal': Material('normal', reflectivity=0.50, sigma_factor=1.0, dropout_probability=0.001),
    'bright': Material('bright', reflectivity=0.90, sigma_factor=0.8, dropout_probability=0.0005),
    # Dark trousers seen by the wheelchair's scanner: 30-60 % of a walker's beams at 3-8 m read no
    # return, and a round leg's edges, seen obliquely, return less still.
    'dark_clothing': Material('dark_clothing', reflectivity=0.45, sigma_factor=1.5, dropout_probability=0.45),
    'shiny': Material('shiny', reflectivity=0.05, sigma_factor=1.2, dropout_probability=0.05,
                      specular_half_angle=0.26, specular_reflectivity=0.9),
}
MATERIAL_NAMES = tuple(MATERIALS)


def material_index(name):
    """Index of a material name in MATERIAL_NAMES (the code stored per ray-cast primitive)."""
    return MATERIAL_NAMES.index(name)
