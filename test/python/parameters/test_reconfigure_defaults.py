"""The run-time thresholds of cfg/Detector.cfg are the table's: the same parameters, defaults,
slider ranges and descriptions as config/parameter_table.yaml, and config/default.yaml's values."""
import os

import pytest
import yaml

from laser_moving_obstacles import parameter_table

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


def _described_parameters(group):
    """{name: description} of every parameter of a dynamic_reconfigure group and its subgroups."""
    found = {parameter['name']: parameter for parameter in group.get('parameters', [])}
    for subgroup in group.get('groups', {}).values() if isinstance(group.get('groups'), dict) \
            else group.get('groups', []):
        found.update(_described_parameters(subgroup))
    return found


def test_reconfigure_parameters_are_the_tables():
    config = pytest.importorskip('laser_moving_obstacles.cfg.DetectorConfig',
                                 reason='generated dynamic_reconfigure module missing: source the workspace')
    with open(os.path.join(ROOT, 'config', 'default.yaml')) as stream:
        defaults = yaml.safe_load(stream)
    live = {parameter.name: parameter for parameter in parameter_table.load_table(ROOT)
            if parameter.reconfigure is not None}
    described = _described_parameters(config.config_description)
    assert sorted(described) == sorted(live)
    for name, parameter in live.items():
        assert config.defaults[name] == pytest.approx(defaults[name], rel=1e-9, abs=1e-9), name
        assert config.defaults[name] == pytest.approx(parameter.default, rel=1e-12, abs=1e-12), name
        if parameter.reconfigure:
            assert (config.min[name], config.max[name]) == pytest.approx(parameter.reconfigure), name
        assert parameter.meaning in described[name]['description'], name
