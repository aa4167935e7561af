"""Every tool fails the same way on bad input: one line ``TOOL: FILE...: what is wrong`` on
stderr, exit status 2, no traceback, and no output file left behind looking complete."""
import os
import subprocess

import pytest

from tool_runs import REAL, assert_standard_failure, tool_command

A_BAG = REAL / 'urg_moving_sensor_scan_tools_demo.bag'


def corrupt_files(folder):
    """{name: path} of the bad inputs of the table."""
    files = {
        'empty.bag': b'',
        'text.bag': b'hello world\n',
        'garbage.bag': bytes(range(256)) * 20,
        'utf16.yaml': 'min_range: 0.1\n'.encode('utf-16'),
        'binary.yaml': b'\x00\xff\xfe' * 100,
        'list_value.yaml': b'min_range: [1, 2]\n',
        'infinite_value.yaml': b'min_range: .inf\n',
        'seven_as_boolean.yaml': b'learn_body_mask: 7\n',
        'wrapping_integer.yaml': b'icp_max_iterations: 4294967297\n',
        'fraction_as_integer.yaml': b'max_gap_beams: 3.5\n',
        'huge_gap.yaml': b'max_gap_beams: 100000000\n',
        'duplicate_key.yaml': b'min_range: 0.1\nmin_range: 0.2\n',
        'bad_id.csv': b'stamp,id,x,y\n1.0,abc,2,3\n',
        'nan_beams.clf': b'FLASER nan 1.0 2.0 0 0 0 0 0 0 1.0 host 1.0\n',
        'negative_stamp.clf': b'FLASER 2 1.0 2.0 0 0 0 0 0 0 -5.0 host -5.0\n',
        'garbage.rawlog': bytes(range(256)) * 12,
    }
    paths = {}
    for name, content in files.items():
        path = folder / name
        path.write_bytes(content)
        paths[name] = path
    with open(str(A_BAG), 'rb') as bag:
        (folder / 'truncated.bag').write_bytes(bag.read(3000))
    paths['truncated.bag'] = folder / 'truncated.bag'
    return paths


# (tool, arguments with {file} for the bad input and {out} for an output path, bad input)
CASES = [('process_bag', ['--input', '{file}', '--output', '{out}'], bad)
         for bad in ('empty.bag', 'text.bag', 'garbage.bag', 'truncated.bag')]
CASES += [('process_bag', ['--input', str(A_BAG), '--params', '{file}', '--output', '{out}'], bad)
          for bad in ('utf16.yaml', 'binary.yaml', 'list_value.yaml', 'infinite_value.yaml', 'seven_as_boolean.yaml',
                      'wrapping_integer.yaml', 'fraction_as_integer.yaml', 'huge_gap.yaml', 'duplicate_key.yaml')]
CASES += [('evaluate', ['--run', '{file}', '--ground-truth', '{file}', '--out', '{out}'], bad)
          for bad in ('empty.bag', 'text.bag', 'garbage.bag', 'truncated.bag')]
CASES += [('evaluate', ['--run', str(A_BAG), '--ground-truth', '{file}', '--out', '{out}'], 'bad_id.csv'),
          ('evaluate', ['--run', str(A_BAG), '--ground-truth', str(A_BAG), '--out', '{out}'], None)]
CASES += [('make_ground_truth', ['--input', '{file}', '--output', '{out}'], bad)
          for bad in ('empty.bag', 'text.bag', 'garbage.bag', 'truncated.bag')]
CASES += [('replay_dataset', ['{file}', '--output', '{out}'], bad)
          for bad in ('empty.bag', 'text.bag', 'garbage.bag', 'truncated.bag', 'nan_beams.clf', 'negative_stamp.clf',
                      'garbage.rawlog')]
CASES += [('hokuyo_sim', ['--world', '{file}', '--output', '{out}', '--duration', '0.5'], bad)
          for bad in ('utf16.yaml', 'binary.yaml', 'empty.bag')]
CASES += [('hokuyo_sim', ['--world', 'corridor_two_people', '--output', '{out}', '--duration', '0.5'] + extra, None)
          for extra in (['--time-origin=-5'], ['--time-origin=5e9'], ['--time-origin=nan'],
                        ['--scanner-param', 'angle_increment=nan'], ['--scanner-param', 'beams=1e9'],
                        ['--scanner-param', 'range_max=1e300'], ['--scanner-param', 'angle_min=1e300'],
                        ['--scanner-param', 'time_increment=1e300'], ['--scanner-param', 'scan_time=1e-9'])]


@pytest.mark.parametrize('name, arguments, bad', CASES, ids=lambda value: str(value)[:40])
def test_a_bad_input_gives_one_line_naming_it_and_exit_status_2(tmp_path, name, arguments, bad):
    files = corrupt_files(tmp_path)
    path = str(files[bad]) if bad else ''
    out = tmp_path / 'out' / 'result.bag' if name != 'evaluate' else tmp_path / 'out'
    out.parent.mkdir(parents=True, exist_ok=True)
    command = tool_command(name) + [a.replace('{file}', path).replace('{out}', str(out)) for a in arguments]
    completed = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=120,
                               env=dict(os.environ, PYTHONWARNINGS='ignore'))
    assert_standard_failure(name, completed.returncode, completed.stderr.decode('utf-8', 'replace'), bad, command)
    assert not out.exists() or (out.is_dir() and not any(out.iterdir())), 'output left: %s' % out
