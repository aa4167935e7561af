"""The one table of the detector's parameters (config/parameter_table.yaml), and the files made
from it: config/default.yaml, cfg/Detector.cfg, the README's parameter tables and the C++ header
with the visitor over DetectorParams, the defaults and the valid ranges.

`python3 -m laser_moving_obstacles.parameter_table [--check] [ROOT]` writes them (scripts/
generate_parameter_files), or with --check names those that differ and exits 1.
"""
import argparse
import collections
import math
import os
import re
import sys

import yaml

TABLE_PATH = os.path.join('config', 'parameter_table.yaml')
README_BEGIN = '<!-- BEGIN parameters: generated from config/parameter_table.yaml, do not edit -->'
README_END = '<!-- END parameters -->'
TYPES = ('double', 'int', 'bool', 'string')

Bound = collections.namedtuple('Bound', 'text value parameter inclusive')
Parameter = collections.namedtuple(
    'Parameter', 'name group group_title type unit default default_text lower upper range_text '
    'reconfigure field field_values meaning')


class TableError(ValueError):
    """A table that cannot be used; the message names the parameter."""


def _number(text, parameters=()):
    """The value of a bound or default written as a number, inf, pi, pi/N, N*pi or 'N deg'."""
    text = str(text).strip()
    degrees = re.fullmatch(r'(-?[0-9.]+) deg', text)
    if degrees:
        return float(degrees.group(1)) * math.pi / 180.0
    if text in ('inf', '-inf'):
        return float(text)
    pi_fraction = re.fullmatch(r'(?:([0-9.]+) ?\* ?)?pi(?: ?/ ?([0-9.]+))?', text)
    if pi_fraction:
        return float(pi_fraction.group(1) or 1) * math.pi / float(pi_fraction.group(2) or 1)
    return float(text)


def _bound(text, inclusive, names):
    """A range bound: a number, or the name of another parameter whose value it is."""
    text = text.strip()
    if text in names:
        return Bound(text, None, text, inclusive)
    return Bound(text, _number(text), None, inclusive)


def _range(text, names):
    match = re.fullmatch(r'([\[(])\s*([^,]+?)\s*,\s*([^,]+?)\s*([\])])', text.strip())
    if not match:
        raise TableError("range '%s' is not an interval such as '[0, inf)'" % text)
    return (_bound(match.group(2), match.group(1) == '[', names),
            _bound(match.group(3), match.group(4) == ']', names))


def _parameter(entry, group, names):
    name = entry['name']
    kind = entry['type']
    if kind not in TYPES:
        raise TableError('%s: type %s is not one of %s' % (name, kind, ', '.join(TYPES)))
    default = entry['default']
    default_text = str(default).lower() if isinstance(default, bool) else str(default)
    if kind in ('double', 'int'):
        default = _number(default)
        if kind == 'int':
            default = int(default)
    lower = upper = None
    if 'range' in entry:
        lower, upper = _range(entry['range'], names)
    elif kind in ('double', 'int'):
        raise TableError('%s: a number needs a range' % name)
    reconfigure = entry.get('reconfigure')
    if reconfigure:
        reconfigure = tuple(_number(value) for value in reconfigure)
    elif reconfigure is not None:
        reconfigure = ()
    return Parameter(name, group['name'], group['title'], kind, entry['unit'], default, default_text,
                     lower, upper, entry.get('range'), reconfigure, entry.get('field'),
                     entry.get('field_values'), entry['meaning'])


def _within(value, lower, upper, values):
    """Whether value lies in [lower, upper] (or open); a bound naming a parameter is its value in
    values, or no bound when values is None."""
    def bound_value(bound, unbounded):
        if bound.parameter:
            return unbounded if values is None else values[bound.parameter]
        return bound.value
    low, high = bound_value(lower, -math.inf), bound_value(upper, math.inf)
    return ((value >= low if lower.inclusive else value > low) and
            (value <= high if upper.inclusive else value < high))


def _check(parameters):
    """Names unique, bounds naming parameters of the pipeline, defaults and sliders in range."""
    seen = set()
    values = {parameter.name: parameter.default for parameter in parameters}
    for parameter in parameters:
        if parameter.name in seen:
            raise TableError('%s is in the table twice' % parameter.name)
        seen.add(parameter.name)
        if parameter.lower is None:
            continue
        if not parameter.field and (parameter.lower.parameter or parameter.upper.parameter):
            raise TableError('%s: a setting of the node cannot have a range naming another parameter'
                             % parameter.name)
        if not _within(parameter.default, parameter.lower, parameter.upper, values):
            raise TableError('%s: default %s is outside %s' % (parameter.name, parameter.default_text,
                                                               parameter.range_text))
        for value in parameter.reconfigure or ():
            if not _within(value, parameter.lower, parameter.upper, None):
                raise TableError('%s: slider bound %s is outside %s' % (parameter.name, value,
                                                                        parameter.range_text))


def load_table(root):
    """The parameters of ROOT's table, in its order."""
    with open(os.path.join(root, TABLE_PATH)) as stream:
        table = yaml.safe_load(stream)
    names = {entry['name'] for group in table['groups'] for entry in group['parameters']}
    parameters = [_parameter(entry, group, names)
                  for group in table['groups'] for entry in group['parameters']]
    _check(parameters)
    return parameters


def _groups(parameters):
    """(name, title, parameters) per group, in the table's order."""
    groups = collections.OrderedDict()
    for parameter in parameters:
        groups.setdefault((parameter.group, parameter.group_title), []).append(parameter)
    return [(name, title, members) for (name, title), members in groups.items()]


def yaml_value(parameter):
    """The default as config/default.yaml writes it: angles to 9 decimals (as the code's)."""
    if parameter.type == 'double':
        if parameter.default_text.endswith('deg'):
            return '%.9f' % parameter.default
        return repr(parameter.default)
    return parameter.default_text


def _unit_and_meaning(parameter):
    return parameter.meaning if parameter.unit == '-' else '%s: %s' % (parameter.unit, parameter.meaning)


def render_default_yaml(parameters):
    lines = ['# Defaults of the detector\'s parameters (private namespace). SI units: metres, radians, seconds.',
             '# Generated from config/parameter_table.yaml by scripts/generate_parameter_files: do not edit.',
             '# Ranges and meanings: README.md, Parameters; in depth: docs/parameters.md.']
    for _, title, members in _groups(parameters):
        lines += ['', '# ' + title]
        for parameter in members:
            lines.append('%s: %s  # %s' % (parameter.name, yaml_value(parameter), _unit_and_meaning(parameter)))
    return '\n'.join(lines) + '\n'


def render_reconfigure_cfg(parameters):
    kinds = {'double': 'double_t', 'int': 'int_t', 'bool': 'bool_t'}
    lines = ['#!/usr/bin/env python3',
             '"""Thresholds of the detector that can be changed at run time (dynamic_reconfigure).',
             '',
             'Generated from config/parameter_table.yaml by scripts/generate_parameter_files: do not edit.',
             '"""',
             'from dynamic_reconfigure.parameter_generator_catkin import ParameterGenerator, bool_t, double_t, int_t',
             '',
             "PACKAGE = 'laser_moving_obstacles'",
             '',
             'generator = ParameterGenerator()']
    for group, _, members in _groups(parameters):
        live = [parameter for parameter in members if parameter.reconfigure is not None]
        if not live:
            continue
        lines += ['', '%s = generator.add_group(%r)' % (group, group)]
        for parameter in live:
            arguments = [repr(parameter.name), kinds[parameter.type], '0', repr(_unit_and_meaning(parameter)),
                         repr(parameter.default)]
            arguments += [repr(int(value) if parameter.type == 'int' else value) for value in parameter.reconfigure]
            lines.append('%s.add(%s)' % (group, ', '.join(arguments)))
    lines += ['', "exit(generator.generate(PACKAGE, 'detector', 'Detector'))"]
    return '\n'.join(lines) + '\n'


def _readme_default(parameter):
    if parameter.default_text.endswith('deg'):
        return '%.4f (%s)' % (parameter.default, parameter.default_text)
    return parameter.default_text


def _readme_range(parameter):
    return parameter.range_text or {'bool': 'true, false', 'string': 'a frame'}[parameter.type]


def render_readme_block(parameters):
    lines = [README_BEGIN,
             '| name | unit | default | range | meaning |',
             '|---|---|---|---|---|']
    for _, title, members in _groups(parameters):
        lines.append('| **%s** | | | | |' % title)
        for parameter in members:
            name = '`%s`%s' % (parameter.name, ' *' if parameter.reconfigure is not None else '')
            lines.append('| %s | %s | %s | %s | %s |' % (name, parameter.unit, _readme_default(parameter),
                                                         _readme_range(parameter), parameter.meaning))
    lines += ['', '\\* can be changed while the node runs (dynamic_reconfigure, group and name as here).',
              README_END]
    return '\n'.join(lines)


def _cpp_string(text):
    return '"%s"' % text.replace('\\', '\\\\').replace('"', '\\"')


def _cpp_bound(bound, indices):
    if bound is None:
        return '{0.0, -1, true}'
    if bound.parameter:
        return '{0.0, %d, %s}' % (indices[bound.parameter], 'true' if bound.inclusive else 'false')
    value = bound.value
    text = ('kInfinity' if value > 0 else '-kInfinity') if math.isinf(value) else repr(float(value))
    return '{%s, -1, %s}' % (text, 'true' if bound.inclusive else 'false')


def _cpp_spec(parameter, indices):
    kind = 'ParameterType::' + parameter.type.capitalize()
    default = repr(float(parameter.default)) if parameter.type != 'string' else '0.0'
    return '    {%s, %s, %s, %s, %s, %s, %s, %s, %s, %s},' % (
        _cpp_string(parameter.name), _cpp_string(parameter.group), kind, _cpp_string(parameter.unit), default,
        _cpp_string(parameter.default_text), _cpp_bound(parameter.lower, indices),
        _cpp_bound(parameter.upper, indices), _cpp_string(parameter.range_text or ''),
        _cpp_string(parameter.meaning))


def _cpp_visit(parameter):
    if not parameter.field_values:
        return ['  visit("%s", params.%s);' % (parameter.name, parameter.field)]
    when_false, when_true = parameter.field_values
    return ['  {',
            '    bool %s = params.%s == %s;' % (parameter.name, parameter.field, when_true),
            '    visit("%s", %s);' % (parameter.name, parameter.name),
            '    params.%s = %s ? %s : %s;' % (parameter.field, parameter.name, when_true, when_false),
            '  }']


def render_cpp_header(parameters):
    pipeline = [parameter for parameter in parameters if parameter.field]
    node = [parameter for parameter in parameters if not parameter.field]
    indices = {parameter.name: index for index, parameter in enumerate(pipeline)}
    lines = ['// Generated from config/parameter_table.yaml by scripts/generate_parameter_files: do not edit.',
             '#pragma once',
             '',
             '#include "laser_moving_obstacles/core/detector_params.h"',
             '#include "laser_moving_obstacles/core/parameter_spec.h"',
             '',
             'namespace laser_moving_obstacles {',
             '',
             '/// The pipeline\'s parameters, in the order forEachParameter() visits them.',
             'inline constexpr ParameterSpec kDetectorParameterSpecs[] = {']
    lines += [_cpp_spec(parameter, indices) for parameter in pipeline]
    lines += ['};',
              '',
              '/// Settings the ROS node reads itself (frames, TF, markers).',
              'inline constexpr ParameterSpec kNodeSettingSpecs[] = {']
    lines += [_cpp_spec(parameter, {}) for parameter in node]
    lines += ['};',
              '',
              '/// Calls visit(name, field) for every parameter of the pipeline, with the name users set it by',
              '/// (ROS private parameters, process_bag\'s YAML file, dynamic_reconfigure). Fields are double, int,',
              '/// unsigned, std::size_t or bool; the classification mode is the bool `paper_mode`.',
              'template <class Visitor>',
              'void forEachParameter(DetectorParams& params, Visitor&& visit) {']
    for parameter in pipeline:
        lines += _cpp_visit(parameter)
    lines += ['}', '', '}  // namespace laser_moving_obstacles']
    return '\n'.join(lines) + '\n'


def _with_readme_block(readme, block):
    begin, end = readme.find(README_BEGIN), readme.find(README_END)
    if begin < 0 or end < begin:
        raise TableError('README.md has no parameter block (%s ... %s)' % (README_BEGIN, README_END))
    return readme[:begin] + block + readme[end + len(README_END):]


def generated_files(root):
    """{path relative to root: content} of every file made from the table."""
    parameters = load_table(root)
    with open(os.path.join(root, 'README.md')) as stream:
        readme = stream.read()
    return {
        os.path.join('config', 'default.yaml'): render_default_yaml(parameters),
        os.path.join('cfg', 'Detector.cfg'): render_reconfigure_cfg(parameters),
        os.path.join('include', 'laser_moving_obstacles', 'core', 'detector_parameter_table.h'):
            render_cpp_header(parameters),
        'README.md': _with_readme_block(readme, render_readme_block(parameters)),
    }


def stale_files(root):
    """The generated files whose content differs from what the table gives."""
    stale = []
    for path, content in sorted(generated_files(root).items()):
        try:
            with open(os.path.join(root, path)) as stream:
                current = stream.read()
        except OSError:
            current = None
        if current != content:
            stale.append(path)
    return stale


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('root', nargs='?', default=os.getcwd(), help='the package folder (default: here)')
    parser.add_argument('--check', action='store_true', help='only name the files that differ; exit 1 if any')
    args = parser.parse_args(argv)
    try:
        if args.check:
            stale = stale_files(args.root)
            for path in stale:
                print('%s differs from %s: run scripts/generate_parameter_files' % (path, TABLE_PATH))
            return 1 if stale else 0
        for path, content in generated_files(args.root).items():
            with open(os.path.join(args.root, path), 'w') as stream:
                stream.write(content)
            if path.endswith('.cfg'):
                os.chmod(os.path.join(args.root, path), 0o755)
    except (OSError, TableError, yaml.YAMLError, KeyError) as error:
        print('%s: %s' % (os.path.join(args.root, TABLE_PATH), error), file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
