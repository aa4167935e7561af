"""A short simulated run through the real process_bag: Table 2 rows on the Table 2 scene carry the
paper's object numbers and sensible errors, and the demo evaluation prints its table. Skips when
process_bag is not built."""
import pytest

from laser_moving_obstacles.experiments.demo_evaluation import demo_evaluation, format_table
from laser_moving_obstacles.experiments.pipeline_runs import ProcessBagError, find_process_bag, process, simulate
from laser_moving_obstacles.package_files import default_params_file
from laser_moving_obstacles.experiments.table2 import measure_table2


@pytest.fixture(scope='module')
def process_bag():
    try:
        return find_process_bag()
    except ProcessBagError as error:
        pytest.skip(str(error))


def test_table2_rows_on_the_table2_scene(process_bag, tmp_path):
    simulation_bag, run_bag = tmp_path / 'simulation.bag', tmp_path / 'run.bag'
    _, world = simulate('table2_ten_objects', simulation_bag, 1.0, 3)
    speed = process(simulation_bag, run_bag, (), default_params_file(), process_bag)
    assert speed['scans'] == 40
    summary = measure_table2(str(run_bag), str(simulation_bag), world)
    rows = {row['id']: row for row in summary['objects']}
    assert sorted(rows) == list(range(1, 11))
    for row in rows.values():
        # the simulated UTM-30LX has sigma 10 mm within 10 m, more at oblique incidence
        assert 7.0 < row['rmse_noise_mm'] < 20.0, row
        assert row['rmse_simplified_mm'] < 25.0, row
        assert row['compression'] > 1.5, row
    assert rows[9]['kind'] in ('circle', 'cylinder')
    # Table 2, object 9: the paper's circle is simplified to an RMSE (eq. 17) of 15.6 mm
    assert rows[9]['rmse_simplified_mm'] <= 15.6, rows[9]


def test_demo_evaluation_table(process_bag, tmp_path):
    figures = demo_evaluation(str(tmp_path), default_params_file(), duration=8.0, seed=2)
    assert figures['scans'] == 320
    assert (tmp_path / 'report.md').exists() and (tmp_path / 'metrics.json').exists()
    assert figures['laser_odometry_ate_m'] < 0.1
    assert figures['wheel_odometry_ate_m'] < 0.1
    assert figures['detection']['recall'] is not None and figures['detection']['recall'] > 0.3
    # The person's legs are reported separately: the one-to-one precision counts the second one as
    # a false positive, the share of reports on the person does not.
    assert figures['detection']['report_precision'] >= figures['detection']['precision']
    assert figures['detection']['report_precision'] > 0.9
    table = format_table(figures)
    assert 'precision / recall / F1' in table and 'ATE laser odometry / wheel odometry' in table
    assert 'MOVING reports on the moving person' in table
