"""Loading and validating world files (YAML, format in docs/simulator.md). Every error names the
file, the line and the key of the bad value."""
import math
import os

import numpy as np
import yaml

from laser_moving_obstacles.package_files import package_share_dir

from .located_yaml import LocatedDict, LocatedList, load_located_yaml
from .materials import MATERIAL_NAMES
from .moving_obstacles import RigidObstacle, WalkingPerson
from .robot_trajectory import ProfilePiece, RobotTrajectory, pieces_from_waypoints
from .scanner import SCANNER_FIELDS, scanner_problem
from .scanner_presets import DEFAULT_PRESET, PRESET_NAMES, PRESETS
from .shapes import box_corners, box_segments, leg_circles, polyline_segments
from .waypoint_path import WaypointPath
from .world import MovingObject, OdometryErrors, SensorMount, StaticObject, World

MAX_MAGNITUDE = 1e6  # of every number (SI units): a world within 1000 km; beyond, its squares overflow
MIN_POSITIVE = 1e-6  # of a positive size, speed, rate or time: smaller ones overflow what they divide
MAX_DURATION = 3600.0  # s, an hour: its scans are sampled at once (at 40 Hz a 0.6 GB bag)
MAX_ID = 2 ** 32 - 1  # the ground truth's messages carry ids as uint32
def worlds_directory():
    """config/worlds of the package (the source tree, or the installed package)."""
    return os.path.join(package_share_dir(), 'config', 'worlds')


class WorldFileError(ValueError):
    """A world file that cannot be used; the message names file, line and key."""


class _Node:
    """A mapping of the world file, read with checks; `where` is its key path, like static[2]."""

    def __init__(self, source, mapping, where, allowed):
        self.source = source
        self.where = where
        if not isinstance(mapping, dict):
            self._fail_at(getattr(mapping, 'line', 0), where, 'must be a mapping (key: value)')
        self.mapping = mapping
        for key in mapping:
            if key not in allowed:
                self.fail(key, 'unknown key (expected one of: %s)' % ', '.join(sorted(allowed)))

    def _fail_at(self, line, where, message):
        raise WorldFileError('%s:%d: %s: %s' % (self.source, line, where, message))

    def line(self, key=None):
        if key is not None and isinstance(self.mapping, LocatedDict) and key in self.mapping.key_lines:
            return self.mapping.key_lines[key]
        return getattr(self.mapping, 'line', 0)

    def path(self, key):
        return '%s.%s' % (self.where, key) if self.where else str(key)

    def fail(self, key, message):
        self._fail_at(self.line(key), self.path(key), message)

    def has(self, key):
        return key in self.mapping

    def number(self, key, default=None, minimum=None, positive=False, unit='', maximum=None, infinite=False):
        """The finite number under key (.inf too if infinite), within the bounds: by default
        +-MAX_MAGNITUDE, a positive one at least MIN_POSITIVE."""
        if key not in self.mapping:
            if default is None:
                self.fail(key, 'missing (a number%s)' % (', ' + unit if unit else ''))
            return default
        value = _finite_float(self.mapping[key])
        if value is None:
            if infinite and self.mapping[key] == math.inf:
                return math.inf
            self.fail(key, 'must be a number%s, got %r' % (' (' + unit + ')' if unit else '', self.mapping[key]))
        if positive and value < MIN_POSITIVE:
            self.fail(key, 'must be positive (at least %g), got %r' % (MIN_POSITIVE, value))
        low = -MAX_MAGNITUDE if minimum is None else minimum
        high = MAX_MAGNITUDE if maximum is None else maximum
        if value < low:
            self.fail(key, 'must be at least %.15g, got %r' % (low, value))
        if value > high:
            self.fail(key, 'must be at most %.15g, got %r' % (high, value))
        return value

    def boolean(self, key, default):
        value = self.mapping.get(key, default)
        if not isinstance(value, bool):
            self.fail(key, 'must be true or false, got %r' % (value,))
        return value

    def text(self, key, default=None, choices=None):
        if key not in self.mapping:
            if default is None:
                self.fail(key, 'missing')
            return default
        value = self.mapping[key]
        if not isinstance(value, str):
            self.fail(key, 'must be a string, got %r' % (value,))
        if choices is not None and value not in choices:
            self.fail(key, '%r is not one of: %s' % (value, ', '.join(choices)))
        return value

    def point(self, key, default=None):
        if key not in self.mapping and default is not None:
            return np.array(default, dtype=float)
        value = self.mapping.get(key)
        if not _is_point(value):
            self.fail(key, 'must be a point [x, y] in m (within %g), got %r' % (MAX_MAGNITUDE, value))
        return np.array(value, dtype=float)

    def size(self, key, default=None):
        value = self.point(key, default)
        if np.any(value <= 0):
            self.fail(key, 'both sizes must be positive, got %r' % (list(value),))
        return value

    def points(self, key, minimum):
        value = self.mapping.get(key)
        if not isinstance(value, list) or len(value) < minimum or not all(_is_point(p) for p in value):
            self.fail(key, 'must be a list of at least %d points [x, y] (m, within %g)' % (minimum, MAX_MAGNITUDE))
        return np.array(value, dtype=float)

    def child(self, key, allowed, required=False):
        if key not in self.mapping:
            if required:
                self.fail(key, 'missing')
            return _Node(self.source, LocatedDict(), self.path(key), allowed)
        return _Node(self.source, self.mapping[key], self.path(key), allowed)

    def items(self, key, allowed, required=False, minimum=0):
        """The mappings of a list under key."""
        if key not in self.mapping:
            if required:
                self.fail(key, 'missing')
            return []
        value = self.mapping[key]
        if not isinstance(value, list):
            self.fail(key, 'must be a list')
        if len(value) < minimum:
            self.fail(key, 'needs at least %d entries' % minimum)
        lines = getattr(value, 'item_lines', [])
        nodes = []
        for i, item in enumerate(value):
            where = '%s[%d]' % (self.path(key), i)
            if not isinstance(item, dict):
                self._fail_at(lines[i] if i < len(lines) else self.line(key), where, 'must be a mapping')
            nodes.append(_Node(self.source, item, where, allowed))
        return nodes


def _finite_float(value):
    """value as a float if it is a finite number (not a boolean, not an integer beyond a
    float's range), else None."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    try:
        value = float(value)
    except OverflowError:
        return None
    return value if math.isfinite(value) else None


def _is_point(value):
    return isinstance(value, list) and len(value) == 2 and all(
        _finite_float(v) is not None and abs(v) <= MAX_MAGNITUDE for v in value)


_TOP_KEYS = {'extends', 'name', 'description', 'duration', 'scanner', 'robot', 'odometry', 'static', 'moving'}
_SCANNER_KEYS = {'preset', 'parameters', 'mount', 'loose_mount', 'motion_during_sweep'}
_STATIC_KEYS = {
    'wall': {'type', 'id', 'material', 'points', 'closed'},
    'box': {'type', 'id', 'material', 'center', 'size', 'yaw'},
    'circle': {'type', 'id', 'material', 'center', 'radius'},
    'cylinder': {'type', 'id', 'material', 'center', 'radius'},
    'table': {'type', 'id', 'material', 'center', 'size', 'yaw', 'leg_radius', 'leg_inset'},
    'chair': {'type', 'id', 'material', 'center', 'size', 'yaw', 'leg_radius', 'leg_inset'},
}
_MOVING_COMMON = {'type', 'id', 'material', 'waypoints', 'start', 'appear', 'leave', 'loop'}
_MOVING_KEYS = {
    'circle': _MOVING_COMMON | {'radius'},
    'box': _MOVING_COMMON | {'size'},
    'person': _MOVING_COMMON | {'leg_radius', 'leg_separation', 'stride_length', 'swing_amplitude'},
}
_FURNITURE_DEFAULTS = {'table': ((1.2, 0.8), 0.025, 0.05), 'chair': ((0.45, 0.45), 0.015, 0.02)}


def _static_object(node, object_id):
    kind = node.text('type', choices=tuple(_STATIC_KEYS))
    node = _Node(node.source, node.mapping, node.where, _STATIC_KEYS[kind])
    material = node.text('material', 'normal', MATERIAL_NAMES)
    no_segments, no_circles = np.zeros((0, 4)), np.zeros((0, 3))
    if kind == 'wall':
        points = node.points('points', 2)
        closed = node.boolean('closed', False)
        return StaticObject(object_id, kind, material, points.mean(axis=0), points,
                            polyline_segments(points, closed), no_circles)
    if kind == 'box':
        center, size, yaw = node.point('center'), node.size('size'), node.number('yaw', 0.0, unit='rad')
        return StaticObject(object_id, kind, material, center, box_corners(center, size, yaw),
                            box_segments(center, size, yaw), no_circles)
    if kind in ('circle', 'cylinder'):
        center = node.point('center')
        radius = node.number('radius', positive=True, unit='m')
        return StaticObject(object_id, kind, material, center, np.zeros((0, 2)), no_segments,
                            np.array([[center[0], center[1], radius]]))
    default_size, default_leg, default_inset = _FURNITURE_DEFAULTS[kind]
    center, size = node.point('center'), node.size('size', default_size)
    yaw = node.number('yaw', 0.0, unit='rad')
    leg_radius = node.number('leg_radius', default_leg, positive=True, unit='m')
    inset = node.number('leg_inset', default_inset, minimum=0.0, unit='m')
    legs = leg_circles(center, size, yaw, leg_radius, inset)
    return StaticObject(object_id, kind, material, center, legs[:, :2], no_segments, legs)


def _path(node):
    waypoints = []
    for i, point in enumerate(node.items('waypoints', {'x', 'y', 'speed', 'wait'}, required=True, minimum=1)):
        waypoints.append({
            'x': point.number('x', unit='m'), 'y': point.number('y', unit='m'),
            'speed': point.number('speed', positive=True, unit='m/s') if i > 0 else point.number('speed', 1.0, positive=True),
            'wait': point.number('wait', 0.0, minimum=0.0, unit='s')})
    appear = node.number('appear', 0.0, minimum=0.0, unit='s')
    leave = node.number('leave', math.inf, minimum=0.0, unit='s', infinite=True)
    if leave <= appear:
        node.fail('leave', 'must be later than appear (%g s)' % appear)
    loop = node.boolean('loop', False)
    if loop and len(waypoints) < 2:
        node.fail('loop', 'needs at least two waypoints')
    return WaypointPath(waypoints, start=node.number('start', 0.0, minimum=0.0, unit='s'),
                        appear=appear, leave=leave, loop=loop)


def _moving_object(node, object_id):
    kind = node.text('type', choices=tuple(_MOVING_KEYS))
    node = _Node(node.source, node.mapping, node.where, _MOVING_KEYS[kind])
    material = node.text('material', 'dark' if kind == 'person' else 'normal', MATERIAL_NAMES)
    path = _path(node)
    if kind == 'circle':
        radius = node.number('radius', positive=True, unit='m')
        obstacle = RigidObstacle(path, np.zeros((0, 4)), [[0.0, 0.0, radius]], turns_with_heading=False)
    elif kind == 'box':
        obstacle = RigidObstacle(path, box_segments((0.0, 0.0), node.size('size'), 0.0), np.zeros((0, 3)),
                                 turns_with_heading=True)
    else:
        obstacle = WalkingPerson(
            path, leg_radius=node.number('leg_radius', 0.06, positive=True, unit='m'),
            leg_separation=node.number('leg_separation', 0.2, minimum=0.0, unit='m'),
            stride_length=node.number('stride_length', 1.2, positive=True, unit='m'),
            swing_amplitude=node.number('swing_amplitude', 0.2, minimum=0.0, unit='m'))
    return MovingObject(object_id, kind, material, obstacle)


def _scanner(root, preset_override, parameter_overrides):
    node = root.child('scanner', _SCANNER_KEYS)
    preset = preset_override or node.text('preset', DEFAULT_PRESET, PRESET_NAMES)
    if preset not in PRESETS:
        raise WorldFileError('unknown scanner preset %r (one of: %s)' % (preset, ', '.join(PRESET_NAMES)))
    parameters = node.child('parameters', set(SCANNER_FIELDS) - {'name'})
    overrides = {}
    for key in parameters.mapping:
        overrides[key] = int(parameters.number(key, positive=True)) if key == 'beams' else parameters.number(key)
    overrides.update(parameter_overrides or {})
    scanner = PRESETS[preset].with_overrides(overrides)
    problem = scanner_problem(scanner)
    if problem:
        raise WorldFileError('%s: scanner: %s' % (root.source, problem))
    mount_node = node.child('mount', {'x', 'y', 'yaw'})
    loose = node.child('loose_mount', {'sigma_xy', 'sigma_yaw'})
    mount = SensorMount(mount_node.number('x', 0.0, unit='m'), mount_node.number('y', 0.0, unit='m'),
                        mount_node.number('yaw', 0.0, unit='rad'),
                        loose.number('sigma_xy', 0.0, minimum=0.0, unit='m'),
                        loose.number('sigma_yaw', 0.0, minimum=0.0, unit='rad'))
    return scanner, mount, node.boolean('motion_during_sweep', True)


def _robot(root):
    node = root.child('robot', {'start', 'turn_rate', 'waypoints', 'profile'})
    start = node.child('start', {'x', 'y', 'yaw'})
    start_pose = (start.number('x', 0.0, unit='m'), start.number('y', 0.0, unit='m'),
                  start.number('yaw', 0.0, unit='rad'))
    if node.has('waypoints') and node.has('profile'):
        node.fail('profile', 'give either waypoints or profile, not both')
    if node.has('profile'):
        pieces = [ProfilePiece(p.number('duration', positive=True, unit='s'), p.number('v', 0.0, unit='m/s'),
                               p.number('omega', 0.0, unit='rad/s'))
                  for p in node.items('profile', {'duration', 'v', 'omega'}, minimum=1)]
    else:
        turn_rate = node.number('turn_rate', 0.5, positive=True, unit='rad/s')
        waypoints = [{'x': p.number('x', unit='m'), 'y': p.number('y', unit='m'),
                      'speed': p.number('speed', positive=True, unit='m/s'),
                      'yaw': p.number('yaw', unit='rad') if p.has('yaw') else None,
                      'wait': p.number('wait', 0.0, minimum=0.0, unit='s')}
                     for p in node.items('waypoints', {'x', 'y', 'speed', 'yaw', 'wait'})]
        pieces = pieces_from_waypoints(start_pose, waypoints, turn_rate)
    return RobotTrajectory(start_pose, pieces)


def _odometry(root):
    node = root.child('odometry', {'track', 'wheel_radius_error_left', 'wheel_radius_error_right',
                                   'track_error', 'wheel_noise', 'slip_per_metre', 'slip_distance_min',
                                   'slip_distance_max', 'slip_duration'})
    track_error = node.number('track_error', 0.0)
    if track_error <= -1.0:
        node.fail('track_error', 'must be above -1 (the assumed track is track * (1 + track_error)), got %r'
                  % track_error)
    slip_min = node.number('slip_distance_min', 0.2, minimum=0.0, unit='m')
    slip_max = node.number('slip_distance_max', max(1.0, slip_min), minimum=0.0, unit='m')
    if slip_max < slip_min:
        node.fail('slip_distance_max', 'must be at least slip_distance_min (%r), got %r' % (slip_min, slip_max))
    return OdometryErrors(track=node.number('track', 0.4, positive=True, unit='m'),
                          wheel_radius_error_left=node.number('wheel_radius_error_left', 0.0),
                          wheel_radius_error_right=node.number('wheel_radius_error_right', 0.0),
                          track_error=track_error,
                          wheel_noise=node.number('wheel_noise', 0.0, minimum=0.0, unit='m/sqrt(m)'),
                          slip_per_metre=node.number('slip_per_metre', 0.0, minimum=0.0, unit='1/m'),
                          slip_distance_min=slip_min,
                          slip_distance_max=slip_max,
                          slip_duration=node.number('slip_duration', 1.0, minimum=0.0, unit='s'))


def _extended(root, source):
    """The mapping of a world that extends another: the base world's keys, replaced by this
    file's, with the static and moving lists of both (base first). The base must be valid alone."""
    base_name = root.text('extends')
    file_name = base_name if base_name.endswith('.yaml') else base_name + '.yaml'
    sibling = os.path.join(os.path.dirname(source), file_name)
    try:
        base_path = sibling if os.path.isfile(sibling) else resolve_world_path(base_name)
    except WorldFileError as error:
        root.fail('extends', str(error))
    if os.path.abspath(base_path) == os.path.abspath(source):
        root.fail('extends', 'a world cannot extend itself')
    base_text = _read_text(base_path)
    parse_world(base_text, base_path)
    base = load_located_yaml(base_text)
    if 'extends' in base:
        root.fail('extends', '%s extends another world itself; only one level is supported' % base_path)
    merged = LocatedDict(base)
    merged.key_lines = {}
    merged.line = root.mapping.line
    for key, value in root.mapping.items():
        if key == 'extends':
            continue
        if key in ('static', 'moving') and key in base and isinstance(value, LocatedList):
            combined = LocatedList(list(base[key]) + list(value))
            combined.line = value.line
            combined.item_lines = list(base[key].item_lines) + list(value.item_lines)
            merged[key] = combined
        else:
            merged[key] = value
        merged.key_lines[key] = root.mapping.key_lines.get(key, 0)
    return merged


def parse_world(text, source='<world>', preset=None, scanner_parameters=None):
    """A World from world-file text. preset and scanner_parameters override the file's scanner."""
    try:
        data = load_located_yaml(text)
    except yaml.reader.ReaderError as error:
        raise WorldFileError('%s:%d: not valid YAML: character #x%04x: %s' % (
            source, text.count('\n', 0, error.position) + 1, error.character, error.reason))
    except yaml.YAMLError as error:
        mark = getattr(error, 'problem_mark', None)
        line = mark.line + 1 if mark is not None else 0
        raise WorldFileError('%s:%d: not valid YAML: %s' % (source, line, getattr(error, 'problem', error)))
    if data is None:
        raise WorldFileError('%s:1: the file is empty' % source)
    root = _Node(source, data, '', _TOP_KEYS)
    if root.has('extends'):
        root = _Node(source, _extended(root, source), '', _TOP_KEYS)
    scanner, mount, motion_during_sweep = _scanner(root, preset, scanner_parameters)
    ids_seen = {}
    static_nodes = root.items('static', set().union(*_STATIC_KEYS.values()))
    moving_nodes = root.items('moving', set().union(*_MOVING_KEYS.values()))
    explicit = {int(n.number('id', maximum=MAX_ID)) for n in static_nodes + moving_nodes if n.has('id')}
    next_id = [1]

    def object_id(node):
        if node.has('id'):
            value = node.number('id', minimum=0, maximum=MAX_ID)
            if value != int(value):
                node.fail('id', 'must be a whole number')
            value = int(value)
        else:
            while next_id[0] in explicit or next_id[0] in ids_seen:
                next_id[0] += 1
            value = next_id[0]
        if value in ids_seen:
            node.fail('id', 'id %d is already used by %s' % (value, ids_seen[value]))
        ids_seen[value] = node.where
        return value

    static_objects = [_static_object(n, object_id(n)) for n in static_nodes]
    moving_objects = [_moving_object(n, object_id(n)) for n in moving_nodes]
    name = root.text('name', os.path.splitext(os.path.basename(source))[0])
    return World(name=name, description=root.text('description', ''),
                 duration=root.number('duration', 30.0, positive=True, unit='s', maximum=MAX_DURATION),
                 scanner=scanner, mount=mount, motion_during_sweep=motion_during_sweep,
                 robot=_robot(root), odometry=_odometry(root), static_objects=static_objects,
                 moving_objects=moving_objects, source=source)


def shipped_worlds():
    """Names of the worlds in config/worlds."""
    directory = worlds_directory()
    if not os.path.isdir(directory):
        return []
    return sorted(os.path.splitext(f)[0] for f in os.listdir(directory) if f.endswith('.yaml'))


def resolve_world_path(world):
    """Path of a world given as a file path or as the name of a shipped world."""
    if os.path.isfile(world):
        return world
    candidate = os.path.join(worlds_directory(), world if world.endswith('.yaml') else world + '.yaml')
    if os.path.isfile(candidate):
        return candidate
    raise WorldFileError('%s: no such world file, and not a shipped world (shipped: %s)'
                         % (world, ', '.join(shipped_worlds()) or 'none'))


def _read_text(path):
    """The text of a world file (UTF-8, no NUL), or WorldFileError."""
    try:
        with open(path, encoding='utf-8') as handle:
            text = handle.read()
    except UnicodeDecodeError:
        raise WorldFileError('%s: not a text file (binary, or not UTF-8)' % path)
    except OSError as error:
        raise WorldFileError('%s: %s' % (path, error.strerror or error))
    if '\0' in text:
        raise WorldFileError('%s: not a text file (binary, or not UTF-8)' % path)
    return text


def load_world(world, preset=None, scanner_parameters=None):
    """A World from a file path or a shipped world's name."""
    path = resolve_world_path(world)
    return parse_world(_read_text(path), path, preset, scanner_parameters)
