"""The vectorised tyre against `omnisteer tire`, errors against the tool's messages, and a sweep
against `omnisteer sweep`."""
import math

import numpy as np
import pytest

import omnisteer
from conftest import read_csv

TYRE = "data/tyres/robot_10in.tir"


def cli_values(start, stop, count):
    """The values of `start:stop:count` as `omnisteer tire` makes them."""
    return [stop if i == count - 1 else start + (stop - start) * (i / (count - 1)) for i in range(count)]


@pytest.mark.parametrize("fz, gamma, vx", [(2500.0, 0.0, 5.0), (900.0, 0.035, 12.0)])
def test_vectorised_tyre_equals_the_cli(repo, cli, tmp_path, fz, gamma, vx):
    """Every row of the CLI's CSV (written with 10 significant digits, "{:.10g}") from one call
    over the whole grid: the same text for fx, fy and mz."""
    out = tmp_path / "tire.csv"
    cli("tire", repo / TYRE, "--fz", fz, "--kappa", "-0.3:0.3:13", "--alpha", "-0.2:0.2:9",
        "--gamma", gamma, "--vx", vx, "--csv", out)
    header, columns = read_csv(out)
    kappa, alpha = np.meshgrid(cli_values(-0.3, 0.3, 13), cli_values(-0.2, 0.2, 9), indexing="ij")
    forces = omnisteer.tire.Tyre(repo / TYRE).evaluate(fz, kappa.ravel(), alpha.ravel(), gamma, vx)
    assert forces["fx"].shape == (13 * 9,)
    for name in ("fx", "fy", "mz"):
        assert ["%.10g" % v for v in forces[name]] == columns[header.index(name)], name
    # broadcasting: a 2-D grid against a column of loads
    # (loads below the file's FZMAX of 1630 N, where the formula clamps the load)
    loads = np.array([[600.0], [1200.0]])
    grid = omnisteer.tire.evaluate(repo / TYRE, loads, np.linspace(-0.1, 0.1, 5), 0.0, 0.0, vx)
    assert grid["fx"].shape == (2, 5)
    assert grid["fx"][1, -1] > grid["fx"][0, -1] > 0 > grid["fx"][0, 0]
    one = omnisteer.tire.Tyre(repo / TYRE).evaluate(1200.0, 0.1, 0.0, 0.0, vx)
    assert one["fx"].shape == () and one["fx"] == grid["fx"][1, -1]


def error_of_cli(cli, *args):
    done = cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    assert done.stderr.startswith("error: ")
    return done.stderr[len("error: "):].rstrip("\n")


def test_bad_set_value_raises_the_cli_message(repo, cli, tmp_path):
    scenario = repo / "scenarios/thesis/clothoid.yaml"
    expected = error_of_cli(cli, "run", scenario, "-o", tmp_path / "out", "--set", "vehicle.mass=-5")
    with pytest.raises(omnisteer.InputError) as caught:
        omnisteer.run(scenario, set={"vehicle.mass": -5})
    assert str(caught.value) == expected
    assert "vehicle.mass" in str(caught.value)
    assert isinstance(caught.value, ValueError)


def test_bad_file_raises_with_file_line_and_key(repo, cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nduration: 5\ninitial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 0}\n"
                   "inputs:\n  drive:\n    type: torque\n    motor_torque_nm: twenty\n")
    expected = error_of_cli(cli, "run", bad, "-o", tmp_path / "out")
    with pytest.raises(omnisteer.InputError) as caught:
        omnisteer.run(bad)
    assert str(caught.value) == expected
    assert f"{bad}:7:" in str(caught.value) and "inputs.drive.motor_torque_nm" in str(caught.value)


def test_bad_dict_raises_with_the_key(repo):
    scenario = {"duration": 5, "vehicle": {"mas": 300}, "inputs": {"drive": {"type": "none"}}}
    with pytest.raises(omnisteer.InputError, match=r"vehicle\.mas\b"):
        omnisteer.run(scenario)
    with pytest.raises(omnisteer.InputError, match=r"--set"):
        omnisteer.run(repo / "scenarios/thesis/clothoid.yaml", set={"vehicle.no_such_key": 1})
    with pytest.raises(omnisteer.InputError, match="no_such_file.yaml"):
        omnisteer.run(repo / "no_such_file.yaml")
    with pytest.raises(TypeError):
        omnisteer.run(42)


def test_sweep_equals_the_cli(repo, cli, tmp_path):
    sweep_file = tmp_path / "mass.yaml"
    base = repo / "scenarios/thesis/iso3888_2_robot.yaml"
    sweep_file.write_text(f"name: mass\nbase: {base}\nvariations:\n"
                          "  - key: vehicle.mass\n    values: [250, 350]\n"
                          "  - key: duration\n    values: [3]\n")
    cli("sweep", sweep_file, "-o", tmp_path / "cli", "-q", "--jobs", "2")
    header, columns = read_csv(tmp_path / "cli" / "results.csv")
    table = omnisteer.sweep(sweep_file, jobs=2)
    assert list(table) == header
    assert list(table["vehicle.mass"]) == [250.0, 350.0]
    assert list(table["status"]) == columns[header.index("status")]
    compared = 0
    for name, cells in zip(header, columns):
        if "wall" in name or "real_time" in name or name in ("run_s", "cpu_s", "simulation_s"):
            continue
        values = table[name]
        if values.dtype.kind == "f":
            expected = np.array([float(c) if c else math.nan for c in cells])
            np.testing.assert_array_equal(values, expected, err_msg=name)
            compared += 1
        else:
            assert list(values) == cells, name
    assert compared > 10
    with pytest.raises(omnisteer.InputError, match=r"vehicle\.no_such_key"):
        omnisteer.sweep({"name": "x", "base": str(base),
                         "variations": [{"key": "vehicle.no_such_key", "values": [1]}]})
