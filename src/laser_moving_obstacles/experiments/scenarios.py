"""The simulated scenes of the reproduction: the paper's four experiments of "Verification and
experiments" and the Table 2 scene, as shipped worlds (config/worlds) with a duration and seed."""
from dataclasses import dataclass


@dataclass(frozen=True)
class Experiment:
    key: str            # short name, used for file names
    world: str          # shipped world
    title: str
    paper_figures: str  # the paper's figures of this experiment
    duration: float     # s simulated
    seed: int
    robot_moves: bool
    obstacle_moves: bool


PAPER_EXPERIMENTS = (
    Experiment('static_robot_static_scene', 'lab_static_robot_static_scene',
               'static robot, static scene', 'Figs. 25, 32', 30.0, 1, False, False),
    Experiment('moving_robot_static_scene', 'lab_moving_robot_static_scene',
               'moving robot, static scene', 'Figs. 26, 32', 40.0, 2, True, False),
    Experiment('static_robot_moving_obstacle', 'lab_static_robot_moving_obstacle',
               'static robot, one moving obstacle', 'Figs. 27-31, 33', 30.0, 3, False, True),
    Experiment('moving_robot_moving_obstacle', 'lab_moving_robot_moving_obstacle',
               'moving robot, one moving obstacle', 'Figs. 27, 33', 40.0, 4, True, True),
)

TABLE2_SCENE = Experiment('table2_ten_objects', 'table2_ten_objects',
                          'Table 2 scene: ten objects, static scanner', 'Table 2, Fig. 24', 10.0, 5, False, False)

DEMO_SCENE = Experiment('demo', 'lab_moving_robot_moving_obstacle',
                        'moving robot, one moving obstacle (demo)', 'Figs. 27, 33', 20.0, 7, True, True)


@dataclass(frozen=True)
class LocalisationMode:
    """How the detector localises the scanner between scans."""
    key: str
    label: str
    process_bag_flags: tuple


WHEEL_PRIOR = LocalisationMode('wheel_prior', 'laser odometry, wheel odometry as prior', ())
LASER_ONLY = LocalisationMode('laser_only', 'laser odometry alone (constant-velocity prior)',
                              ('--no-wheel-odometry',))
LOCALISATION_MODES = (WHEEL_PRIOR, LASER_ONLY)
