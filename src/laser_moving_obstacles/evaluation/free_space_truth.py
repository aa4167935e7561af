"""Ground truth of a recording from a moving robot with reference poses: a grid map of the static
world counts, per cell, the scans whose returns hit it and the rays that passed through it;
returns in cells that rays mostly see through, away from every occupied cell, are foreground,
clustered and tracked in the map frame by ``foreground_truth``."""
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from .background_truth import most_frequent_return
from .foreground_truth import foreground_truth
from .person_clusters import ClusterParameters
from .sensor_frame import sensor_to_world, world_to_sensor
from .truth_tracks import TrackParameters


@dataclass
class FreeSpaceParameters:
    resolution: float = 0.1       # m, grid cell size
    margin: float = 0.3           # m, rays clear cells up to this short of their return; foreground
    #                               lies at least this far from every occupied cell
    min_passes: int = 3           # rays through a cell before it counts as seen free
    occupied_share: float = 0.2   # hits / (hits + passes) from which a cell is static structure
    max_range: float = 20.0       # m, longer returns are not used (heading errors grow with range)
    robot_share: float = 0.1      # a beam's most frequent return, when in this share of the scans or
    #                               more, is the robot itself (it moves along): never foreground
    robot_window: float = 0.1     # m, half-width of the range interval of such a return


@dataclass
class OccupancyCounts:
    """Hits and passes per cell of a grid whose cell (0, 0) has its corner at ``origin`` (m)."""
    origin: np.ndarray
    resolution: float
    hits: np.ndarray
    passes: np.ndarray

    def cells(self, points):
        """(row, column) index arrays of map points (N x 2), clipped to the grid."""
        indices = np.floor((np.asarray(points) - self.origin) / self.resolution).astype(int)
        return (np.clip(indices[:, 1], 0, self.hits.shape[0] - 1), np.clip(indices[:, 0], 0, self.hits.shape[1] - 1))

    def flat_cells(self, points):
        """Index of the cell of each map point in the flattened grid."""
        return np.ravel_multi_index(self.cells(points), self.hits.shape)


def usable_returns(series, index, max_range):
    ranges = series.ranges[index]
    with np.errstate(invalid='ignore'):
        return np.isfinite(ranges) & (ranges <= max_range)


def empty_grid(series, poses, parameters):
    """An OccupancyCounts covering every usable return and sensor position, one cell of border."""
    corners = [np.asarray(poses)[:, :2]]
    for index, pose in enumerate(poses):
        corners.append(sensor_to_world(series.points(index)[usable_returns(series, index, parameters.max_range)], pose))
    every = np.vstack(corners)
    origin = every.min(axis=0) - parameters.resolution
    shape = np.ceil((every.max(axis=0) + parameters.resolution - origin) / parameters.resolution).astype(int) + 1
    return OccupancyCounts(origin, parameters.resolution, np.zeros((shape[1], shape[0]), dtype=np.int32),
                           np.zeros((shape[1], shape[0]), dtype=np.int32))


def add_scan(grid, series, index, pose, parameters):
    """Counts one scan: a hit per cell its returns fall in, a pass per cell its rays cross up to
    ``margin`` before the return (each cell once per ray)."""
    usable = usable_returns(series, index, parameters.max_range)
    ranges = series.ranges[index][usable]
    angles = series.angle_min + series.angle_increment * np.nonzero(usable)[0]
    hits = np.unique(grid.flat_cells(sensor_to_world(series.points(index)[usable], pose)))
    np.add.at(grid.hits.reshape(-1), hits, 1)   # reshape of the contiguous grid: a view
    step = 0.5 * grid.resolution
    samples = np.ceil(np.maximum(ranges - parameters.margin, 0.0) / step).astype(int)
    ray = np.repeat(np.arange(len(ranges)), samples)
    along = step * (np.arange(samples.sum()) - np.repeat(np.cumsum(samples) - samples, samples))
    local = np.column_stack([along * np.cos(angles[ray]), along * np.sin(angles[ray])])
    cells = grid.flat_cells(sensor_to_world(local, pose))
    crossed = np.unique(ray.astype(np.int64) * grid.hits.size + cells) % grid.hits.size
    np.add.at(grid.passes.reshape(-1), crossed, 1)


def occupancy_counts(series, poses, parameters):
    grid = empty_grid(series, poses, parameters)
    for index, pose in enumerate(poses):
        add_scan(grid, series, index, pose, parameters)
    return grid


def robot_returns(series, parameters):
    """scans x beams, True on returns that stay where they are in the sensor frame while the
    robot moves: parts of the robot (or anything it carries along) seen by the scanner."""
    frequent, share = most_frequent_return(series.ranges, parameters.robot_window)
    with np.errstate(invalid='ignore'):
        return (np.abs(series.ranges - frequent[None, :]) <= parameters.robot_window) & \
            (share >= parameters.robot_share)[None, :]


def free_space_foreground(series, poses, grid, parameters):
    """scans x beams, True on returns in a cell seen through by min_passes rays or more,
    farther than ``margin`` from every occupied cell, and not on the robot itself."""
    observed = grid.hits + grid.passes
    occupied = (grid.hits > 0) & (grid.hits >= parameters.occupied_share * observed)
    radius = int(np.ceil(parameters.margin / grid.resolution))
    offsets = np.arange(-radius, radius + 1)
    disk = (offsets[:, None] ** 2 + offsets[None, :] ** 2) <= radius ** 2
    near_occupied = ndimage.binary_dilation(occupied, structure=disk)
    free = (grid.passes >= parameters.min_passes) & ~near_occupied
    foreground = np.zeros(series.ranges.shape, dtype=bool)
    for index, pose in enumerate(poses):
        usable = np.nonzero(usable_returns(series, index, parameters.max_range))[0]
        cells = grid.cells(sensor_to_world(series.points(index)[usable], pose))
        foreground[index, usable[free[cells]]] = True
    return foreground & ~robot_returns(series, parameters)


def moving_robot_truth(series, poses, parameters=FreeSpaceParameters(), clusters=ClusterParameters(),
                       tracking=TrackParameters()):
    """(GroundTruth, OccupancyCounts) of a ``laser_scans.ScanSeries`` whose scan i was taken from
    the sensor pose ``poses[i]`` = (x, y, yaw) in the map frame."""
    grid = occupancy_counts(series, poses, parameters)
    foreground = free_space_foreground(series, poses, grid, parameters)
    truth = foreground_truth(series, foreground,
                             to_fixed=lambda i, xy: sensor_to_world(xy, poses[i]),
                             to_sensor=lambda i, xy: world_to_sensor(np.reshape(xy, (1, 2)), poses[i])[0],
                             clusters=clusters, tracking=tracking)
    return truth, grid
