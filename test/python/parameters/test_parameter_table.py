"""config/parameter_table.yaml is the one source of every parameter: the files made from it say
what it says, and a table that contradicts itself is refused naming the parameter."""
import os
import subprocess

import pytest
import yaml

from laser_moving_obstacles import parameter_table

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


def test_every_generated_file_says_what_the_table_says():
    assert parameter_table.stale_files(ROOT) == []


def test_the_check_names_a_file_that_differs(tmp_path):
    for folder in ('config', 'cfg', os.path.join('include', 'laser_moving_obstacles', 'core')):
        os.makedirs(str(tmp_path / folder))
    with open(os.path.join(ROOT, parameter_table.TABLE_PATH)) as source:
        (tmp_path / parameter_table.TABLE_PATH).write_text(source.read())
    (tmp_path / 'README.md').write_text('# x\n%s\n%s\n' % (parameter_table.README_BEGIN, parameter_table.README_END))
    assert parameter_table.main([str(tmp_path)]) == 0
    assert parameter_table.stale_files(str(tmp_path)) == []
    (tmp_path / 'config' / 'default.yaml').write_text('min_range: 0.5\n')
    assert parameter_table.stale_files(str(tmp_path)) == [os.path.join('config', 'default.yaml')]
    script = os.path.join(ROOT, 'scripts', 'generate_parameter_files')
    result = subprocess.run([script, '--check'], stdout=subprocess.PIPE, universal_newlines=True)
    assert result.returncode == 0, result.stdout


def _table_with(tmp_path, name, **changes):
    with open(os.path.join(ROOT, parameter_table.TABLE_PATH)) as source:
        table = yaml.safe_load(source)
    for group in table['groups']:
        for entry in group['parameters']:
            if entry['name'] == name:
                entry.update(changes)
    os.makedirs(str(tmp_path / 'config'), exist_ok=True)
    (tmp_path / parameter_table.TABLE_PATH).write_text(yaml.safe_dump(table))
    return str(tmp_path)


@pytest.mark.parametrize('name, changes, message', [
    ('min_range', {'default': -1.0}, 'min_range: default -1.0 is outside [0, inf)'),
    ('max_match_distance', {'default': 0.1}, 'max_match_distance: default 0.1 is outside [match_distance, inf)'),
    ('min_object_beams', {'reconfigure': [0, 50]}, 'min_object_beams: slider bound 0.0 is outside [1, inf)'),
    ('moving_speed', {'range': '0 to 5'}, "range '0 to 5' is not an interval"),
    ('moving_speed', {'type': 'float'}, 'moving_speed: type float is not one of'),
    ('tf_wait', {'range': '[tf_ownership_wait, inf)'}, 'tf_wait: a setting of the node cannot have a range naming'),
])
def test_a_table_that_contradicts_itself_is_refused_naming_the_parameter(tmp_path, name, changes, message):
    with pytest.raises(parameter_table.TableError, match=message.replace('(', r'\(').replace('[', r'\[')
                       .replace(')', r'\)')):
        parameter_table.load_table(_table_with(tmp_path, name, **changes))


def test_angles_are_written_in_radians_to_nine_decimals():
    parameters = {parameter.name: parameter for parameter in parameter_table.load_table(ROOT)}
    assert parameters['break_grazing_angle'].default == pytest.approx(0.17453292519943295, abs=1e-15)
    assert parameter_table.yaml_value(parameters['break_grazing_angle']) == '0.174532925'
    assert parameter_table.yaml_value(parameters['min_object_beams']) == '2'
