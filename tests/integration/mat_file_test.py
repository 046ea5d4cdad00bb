#!/usr/bin/env python3
"""timeseries.mat read back with an independent reader (scipy.io.loadmat, Debian python3-scipy):
every channel equals the CSV's column to the bit, `units` names each channel's unit and `summary`
holds summary.json. Run by ctest: mat_file_test.py OMNISTEER_PROGRAM SCENARIO_DIR."""
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import scipy.io


def run(program, args):
    r = subprocess.run([program, *args], capture_output=True, text=True)
    return r.returncode, r.stderr


def check_folder(folder):
    mat = scipy.io.loadmat(os.path.join(folder, 'timeseries.mat'), squeeze_me=True,
                           struct_as_record=False)
    with open(os.path.join(folder, 'timeseries.csv')) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array([[float(c) for c in r] for r in rows[1:]])
    assert len(header) > 50, header
    for i, cell in enumerate(header):
        name, _, unit = cell.partition('[')
        unit = unit[:-1]
        values = np.atleast_1d(mat[name])
        assert values.shape == (len(rows) - 1,), (name, values.shape)
        assert np.array_equal(values, data[:, i]), name  # bit-identical: both parse the same text
        assert getattr(mat['units'], name) == unit, (name, getattr(mat['units'], name), unit)
    with open(os.path.join(folder, 'summary.json')) as f:
        summary = json.load(f)
    s = mat['summary']
    assert s.termination == summary['termination']
    assert s.time_to_goal_s == summary['time_to_goal_s']
    assert s.max_abs_cross_track_error_m == summary['max_abs_cross_track_error_m']
    assert s.scenario == summary['scenario']
    # a key that is not a MATLAB name: reference.csv -> reference_csv
    assert s.files.timeseries_csv.fnv1a64 == summary['files']['timeseries.csv']['fnv1a64']
    # null -> empty
    assert np.size(s.first_lift_time_s) == 0 and summary['first_lift_time_s'] is None
    return len(header)


def main():
    program, scenarios = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        # --mat on a closed-loop run
        out = os.path.join(tmp, 'iso')
        rc, err = run(program, ['run', '-q', '-o', out,
                                os.path.join(scenarios, 'thesis', 'iso3888_2_robot.yaml'), '--mat'])
        assert rc == 0, err
        channels = check_folder(out)
        # the scenario key output: {mat: true} on an open-loop run
        with open(os.path.join(scenarios, 'design', 'full_acceleration.yaml')) as f:
            text = f.read()
        scenario = os.path.join(tmp, 'full_acceleration_mat.yaml')
        with open(scenario, 'w') as f:
            f.write(text + '\noutput: {mat: true}\n')
        out = os.path.join(tmp, 'open')
        rc, err = run(program, ['run', '-q', '-o', out, scenario])
        assert rc == 0, err
        assert os.path.exists(os.path.join(out, 'timeseries.mat'))
        # a bad value of the key: the file, the key and what was expected; nothing written
        with open(scenario, 'w') as f:
            f.write(text + '\noutput: {mat: maybe}\n')
        out = os.path.join(tmp, 'bad')
        rc, err = run(program, ['run', '-q', '-o', out, scenario])
        assert rc == 2 and 'output.mat' in err and 'full_acceleration_mat.yaml' in err, err
        assert not os.path.exists(out)
        # a sweep's results.mat: numbers as columns, text as cells, as results.csv
        sweep = os.path.join(tmp, 'masses.yaml')
        with open(sweep, 'w') as f:
            f.write('name: masses\nbase: ' + os.path.join(scenarios, 'thesis', 'iso3888_2_robot.yaml') +
                    '\nvariations:\n  - key: vehicle.mass\n    values: [250, 350]\n')
        out = os.path.join(tmp, 'sweep')
        rc, err = run(program, ['sweep', sweep, '-o', out, '-q', '--mat'])
        assert rc == 0, err
        table = scipy.io.loadmat(os.path.join(out, 'results.mat'), squeeze_me=True)
        with open(os.path.join(out, 'results.csv')) as f:
            results = list(csv.DictReader(f))
        assert list(table['vehicle_mass']) == [250.0, 350.0]
        assert list(table['status']) == [r['status'] for r in results]
        assert list(table['time_to_goal_s']) == [float(r['time_to_goal_s']) for r in results]
    print(f'timeseries.mat: {channels} channels equal to the CSV, units and summary checked; '
          'results.mat equal to results.csv')


if __name__ == '__main__':
    main()
