"""scripts/demo as the README shows it: after its set-up (install, build), scripts/lib/demo_run.sh
runs every section and each prints what it found."""
import os
import re
import subprocess

import pytest

from laser_moving_obstacles.experiments.pipeline_runs import ProcessBagError, find_process_bag
from tool_runs import REAL, REPOSITORY

RECORDINGS = ('people_walking_static_robot_leg_tracker_demo', 'urg_moving_sensor_scan_tools_demo',
              'two_lasers_obstacle_detector_demo', 'sick_figure8_malaga_with_reference')
SUMMARY = r'\d+ scans, \d+ scans/s, [\d.]+ us/scan median'  # process_bag's last line


def test_the_demo_runs_every_section_and_reports_its_figures(tmp_path):
    try:
        process_bag = find_process_bag()
    except ProcessBagError as error:
        pytest.skip(str(error))
    environment = dict(os.environ, LMO_DEMO_DIR=str(tmp_path), LMO_BIN=os.path.dirname(process_bag),
                       LMO_SHARED=str(REAL.parent.parent))
    completed = subprocess.run(['bash', str(REPOSITORY / 'scripts' / 'lib' / 'demo_run.sh')], env=environment,
                               capture_output=True, text=True, timeout=600)
    assert completed.returncode == 0, completed.stderr[-3000:]
    output = completed.stdout
    # The simulated scenario, every 40th scan of 800, then the run's summary.
    assert len(re.findall(r'^scan +\d+ +t=', output, re.M)) == 20, output[:3000]
    assert re.search(r'^800 scans, ', output, re.M), output
    for recording in RECORDINGS:
        if (REAL / (recording + '.bag')).exists():
            assert re.search(r'^%s: +%s$' % (recording, SUMMARY), output, re.M), (recording, output)
        else:
            assert '%s: not found' % recording in output
    figures = re.search(r'precision / recall / F1 \(gate 0.50 m\) +([\d.]+) / ([\d.]+) / ([\d.]+)', output)
    assert figures, output
    assert all(0.0 <= float(value) <= 1.0 for value in figures.groups())
    assert (tmp_path / 'evaluation' / 'report.md').is_file()
