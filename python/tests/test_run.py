"""omnisteer.run against `omnisteer run`: the time series and the summary of the same scenario.

timeseries.csv holds each value with 9 significant digits (printf %.9g, omnisteer/io/
number_text.h). Each channel of run() is formatted the same way and compared with the CSV's text
cell by cell, so every value agrees to the precision the file has; the names are the CSV's
header without the unit suffix, and the units are the suffixes. test_blocks.py shows that the
arrays are the doubles of the simulation itself (the blocks stepped from Python reproduce them
with ==).
"""
import json
import math

import numpy as np
import pytest

import omnisteer
from conftest import general9, read_csv

# volatile: how long the run took on this machine, and the file stamps of the run folder
VOLATILE = {"wall_time_s", "real_time_factor", "run_id", "files"}


def compare_with_cli(result, folder):
    header, columns = read_csv(folder / "timeseries.csv")
    names = [h.split("[")[0] for h in header]
    units = [h.split("[")[1].rstrip("]") for h in header]
    assert list(result.timeseries) == names
    assert [result.units[n] for n in names] == units
    for name, cells in zip(names, columns):
        values = result.timeseries[name]
        assert isinstance(values, np.ndarray) and values.dtype == np.float64
        assert len(values) == len(cells), name
        text = [general9(v) for v in values]
        if text != cells:
            i = next(i for i, (a, b) in enumerate(zip(text, cells)) if a != b)
            raise AssertionError(f"{name}[{i}]: run() {text[i]}, the CLI {cells[i]}")
    cli_summary = json.loads((folder / "summary.json").read_text())
    ours = {k: v for k, v in result.summary.items() if k not in VOLATILE}
    theirs = {k: v for k, v in cli_summary.items() if k not in VOLATILE}
    assert ours == theirs


@pytest.mark.parametrize("scenario, overrides", [
    ("scenarios/thesis/clothoid.yaml", {}),
    ("scenarios/thesis/iso3888_2_robot.yaml", {"vehicle.mass": 350, "trajectory.speed_kmh": 35}),
    ("scenarios/thesis/steering_step.yaml", {}),
    ("scenarios/design/full_acceleration.yaml", {"duration": 5}),
])
def test_run_equals_the_cli(repo, cli, tmp_path, scenario, overrides):
    sets = [a for k, v in overrides.items() for a in ("--set", f"{k}={v}")]
    cli("run", "-q", "-o", tmp_path / "cli", repo / scenario, *sets)
    result = omnisteer.run(repo / scenario, set=overrides)
    compare_with_cli(result, tmp_path / "cli")
    assert result.kind == ("open_loop" if "design" in scenario else "closed_loop")


def test_a_dict_scenario_runs_as_its_file(repo, tmp_path, cli):
    scenario = {
        "name": "from_dict",
        "duration": 3,
        "initial": {"x": 0, "y": 0, "yaw_deg": 0, "speed_kmh": 5},
        "inputs": {"drive": {"type": "torque", "motor_torque_nm": 8.5},
                   "steer": {"layout": "front_ackermann", "angle_deg": 3}},
    }
    import yaml_free_writer  # noqa: F401  (a tiny YAML writer of the test, see below)
    path = tmp_path / "from_dict.yaml"
    path.write_text(yaml_free_writer.dump(scenario))
    cli("run", "-q", "-o", tmp_path / "cli", path)
    result = omnisteer.run(scenario)
    assert result.name == "from_dict"
    compare_with_cli(result, tmp_path / "cli")
    # and a changed mass changes the run
    heavier = omnisteer.run(scenario, set={"vehicle.mass": 400})
    assert heavier.timeseries["x"][-1] < result.timeseries["x"][-1]


def test_the_result_is_usable(repo):
    r = omnisteer.run(repo / "scenarios/thesis/clothoid.yaml", set={"duration": 4})
    assert r.summary["termination"] == "duration"
    t = r.timeseries["t"]
    assert t[0] == 0.0 and math.isclose(t[-1], 4.0) and np.all(np.diff(t) > 0)
    assert r.units["x"] == "m" and r.units["yaw_rate"] == "rad/s"
    assert "clothoid" in repr(r)
