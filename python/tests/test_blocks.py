"""The blocks from Python: the vehicle model and the motion controller stepped in a Python loop,
and a controller written in Python driving the vehicle model."""
import math

import numpy as np
import pytest

import omnisteer


def test_vehicle_and_controller_stepped_from_python_reproduce_run(repo):
    """The loop of sim/closed_loop.h written in Python (measure and control every controller
    period, the commands held over the plant steps between) gives run()'s time series exactly:
    the same doubles (==), not only the same printed digits."""
    scenario = repo / "scenarios/thesis/clothoid.yaml"
    overrides = {"duration": 2}
    reference = omnisteer.run(scenario, set=overrides).timeseries
    vehicle = omnisteer.Vehicle(scenario, set=overrides)
    controller = omnisteer.MotionController(scenario, set=overrides)
    every = round(controller.period / vehicle.dt)
    assert every == 5
    recorded = {}
    commands = None
    for k in range(round(2.0 / vehicle.dt)):
        if k % every == 0:
            commands = controller.step(vehicle.measurement())
        out = vehicle.step(commands["steer_torque"], commands["drive_torque"], commands["brake_torque"])
        recorded[k + 1] = (out, commands)
    ticks = np.rint(reference["t"][1:] / vehicle.dt).astype(int)
    assert len(ticks) == 400
    names = vehicle.wheel_names
    for row, tick in enumerate(ticks, start=1):
        out, cmd = recorded[tick]
        assert out["t"] == reference["t"][row]
        assert out["pose"][0] == reference["x"][row]
        assert out["pose"][1] == reference["y"][row]
        assert out["pose"][2] == reference["yaw"][row]
        assert out["twist"][0] == reference["vx"][row]
        for i, w in enumerate(names):
            assert out["steer_angle"][i] == reference[f"delta_{w}"][row]
            assert out["spin_rate"][i] == reference[f"omega_{w}"][row]
            assert out["fz"][i] == reference[f"fz_{w}"][row]
            assert cmd["steer_target"][i] == reference[f"delta_target_{w}"][row]
            assert cmd["speed_target"][i] == reference[f"omega_target_{w}"][row]


STRAIGHT = {
    "name": "python_straight",
    "duration": 10,
    "initial": {"x": 0, "y": 0.3, "yaw_deg": 0, "speed_kmh": 0},
    "inputs": {"drive": {"type": "none"}},
}


class CrabController:
    """A controller written in Python for a straight along x at `speed`: every wheel steered to
    the same angle, which turns the velocity towards the line y = 0 (robot mode: the body does
    not turn), each by a PD law on its angle; each wheel's speed by a PI law."""

    def __init__(self, vehicle, speed=2.0, settle=2.0):
        self.radius = vehicle.wheel_radius
        self.speed = speed
        self.k_y = 1.0 / settle  # lateral speed asked per metre off the line [1/s]
        self.integral = np.zeros(len(vehicle.wheel_names))

    def step(self, m, dt):
        x, y, yaw = m["pose"]
        heading = math.atan2(-self.k_y * y, self.speed) - yaw
        steer = 400.0 * (heading - m["steer_angle"]) - 40.0 * m["steer_rate"]
        error = self.speed / self.radius - m["spin_rate"]
        self.integral += error * dt
        drive = 60.0 * error + 200.0 * self.integral
        return np.clip(steer, -60, 60), np.clip(drive, -140, 140)


def test_a_python_controller_closes_the_loop_on_a_straight():
    vehicle = omnisteer.Vehicle(STRAIGHT)
    controller = CrabController(vehicle)
    out = vehicle.output()
    lateral = []
    for _ in range(round(10.0 / vehicle.dt)):
        state = {"pose": out["pose"], "steer_angle": out["steer_angle"], "steer_rate": out["steer_rate"],
                 "spin_rate": out["spin_rate"]}
        steer, drive = controller.step(state, vehicle.dt)
        out = vehicle.step(steer, drive)
        lateral.append(out["pose"][1])
        assert out["finite"]
    assert vehicle.t == pytest.approx(10.0)
    # at the asked speed along the line, on it, the body not turned
    assert out["speed"] == pytest.approx(2.0, rel=0.02)
    assert abs(out["pose"][1]) < 0.01, out["pose"]
    assert abs(out["pose"][2]) < 0.01
    assert out["pose"][0] > 15.0
    # it started 0.3 m off the line and came to it, without overshooting by more than 2 cm
    assert lateral[0] == pytest.approx(0.3, abs=1e-3)
    assert min(lateral) > -0.02
    # every wheel pointing along x and carrying a quarter of the weight
    assert np.all(np.abs(out["steer_angle"]) < 0.02)
    assert np.allclose(out["fz"], vehicle.mass * 9.80665 / 4, rtol=0.1)


def test_vehicle_step_checks_its_arguments():
    vehicle = omnisteer.Vehicle(STRAIGHT)
    with pytest.raises(omnisteer.InputError, match="steer_torques: expected 4 numbers"):
        vehicle.step([0.0, 0.0], np.zeros(4))
    with pytest.raises(omnisteer.InputError, match="drive_torques"):
        vehicle.step(np.zeros(4), "fast")
    assert vehicle.t == 0.0
    vehicle.step(np.zeros(4), np.full(4, 10.0))
    vehicle.step(np.zeros(4), np.full(4, 10.0))
    assert vehicle.t == pytest.approx(2 * vehicle.dt)
    assert vehicle.output()["drive_torque"] == pytest.approx(
        np.full(4, 10.0 * 0.95), rel=1e-12)  # the motor's torque through the gear, less its losses
    vehicle.reset()
    assert vehicle.t == 0.0 and vehicle.output()["pose"][1] == pytest.approx(0.3)


def test_trajectory_build_equals_the_cli(repo, cli, tmp_path):
    from conftest import read_csv
    path = repo / "scenarios/examples/corner_robot.yaml"
    cli("trajectory", path, "--csv", tmp_path / "t.csv", check=False)
    header, columns = read_csv(tmp_path / "t.csv")
    table = omnisteer.trajectory.build(path)
    assert list(table) == header
    for name, cells in zip(header, columns):
        values = table[name]
        assert len(values) == len(cells)
        np.testing.assert_allclose(values.astype(float), [float(c) for c in cells], rtol=1e-8, atol=1e-9,
                                   err_msg=name)
    with pytest.raises(omnisteer.InputError, match=r"waypoints\[1\]"):
        omnisteer.trajectory.build({"waypoints": [{"x": 0, "y": 0, "v": 1}, {"x": 0, "y": 0, "v": 1}]})


def test_kinematics_inverse_equals_the_cli(cli):
    import json
    done = cli("kinematics", "--twist", "1.5,0.5,0.8", "--cor", "0.2,-0.1", "--json")
    wheels = json.loads(done.stdout)["wheels"]
    ik = omnisteer.kinematics.inverse(None, [1.5, 0.5, 0.8], cor=[0.2, -0.1])
    assert list(ik["steer_angle"]) == pytest.approx([w["steer_angle"] for w in wheels], abs=1e-12)
    assert list(ik["speed"]) == pytest.approx([w["speed"] for w in wheels], abs=1e-12)
    # a wheel pair on the y axis turning about the CoG: the wheels at ±90°, speeds ±ω·r
    two = omnisteer.kinematics.inverse([[1.0, 0.0], [-1.0, 0.0]], (0.0, 0.0, 2.0))
    # (the rear wheel's two settings, +90° backwards and -90° forwards, are equally far from 0:
    # it rolls forwards)
    assert two["steer_angle"] == pytest.approx([math.pi / 2, -math.pi / 2])
    assert two["speed"] == pytest.approx([2.0, 2.0])
    with pytest.raises(omnisteer.InputError, match="wheels"):
        omnisteer.kinematics.inverse([[1.0, 2.0, 3.0]], (1.0, 0.0, 0.0))
