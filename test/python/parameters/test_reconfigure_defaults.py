"""The run-time thresholds of cfg/Detector.cfg start where config/default.yaml does."""
import os

import pytest
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


def test_reconfigure_defaults_match_the_config_file():
    config = pytest.importorskip('laser_moving_obstacles.cfg.DetectorConfig',
                                 reason='generated dynamic_reconfigure module missing: source the workspace')
    with open(os.path.join(ROOT, 'config', 'default.yaml')) as stream:
        defaults = yaml.safe_load(stream)
    assert len(config.defaults) >= 20
    for name, value in config.defaults.items():
        if name == 'groups':
            continue
        assert name in defaults, '%s is reconfigurable but not in config/default.yaml' % name
        assert value == pytest.approx(defaults[name], rel=1e-9, abs=1e-9), name
