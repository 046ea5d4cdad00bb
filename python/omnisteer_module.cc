// The Python module `omnisteer` (docs/python.md): the closed- and open-loop runs of `omnisteer
// run` with their time series as NumPy arrays, the sweeps of `omnisteer sweep`, and the blocks
// for a loop of one's own — the vehicle model, the motion controller, the reference trajectory,
// the inverse kinematics and the Magic Formula tyre. Bad input raises omnisteer.InputError (a
// ValueError) with the text the command-line tool prints.
//
// Everything here is glue: the scenario is read, set up and run by the same functions as the
// tool's (sweep::ReadScenarioWithOverrides, sim::MakeClosedLoopScenario, sim::RunClosedLoop, …),
// and the time series holds the cells the CSV writer writes (io::ForEachTimeSeriesCell), so a
// run gives the numbers of `omnisteer run` to the bit.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "omnisteer/motion_control/motion_controller.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"
#include "omnisteer/io/closed_loop_output.h"
#include "omnisteer/io/csv_writer.h"
#include "omnisteer/io/json_summary.h"
#include "omnisteer/kinematics/inverse_kinematics.h"
#include "omnisteer/kinematics/wheel_layout.h"
#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/magic_formula_params.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/scenario/data_dir.h"
#include "omnisteer/scenario/trajectory_file.h"
#include "omnisteer/scenario/trajectory_generator_file.h"
#include "omnisteer/scenario/yaml_reader.h"
#include "omnisteer/sim/closed_loop.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/scenario_run.h"
#include "omnisteer/sim/sensors.h"
#include "omnisteer/sweep/key_path.h"
#include "omnisteer/sweep/overrides.h"
#include "omnisteer/sweep/sweep_file.h"
#include "omnisteer/sweep/sweep_runner.h"
#include "omnisteer/trajectory/feasibility.h"
#include "omnisteer/trajectory/reference_builder.h"
#include "omnisteer/trajectory/speed_profile.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace omnisteer::python {
namespace {

namespace fs = std::filesystem;
using Array = py::array_t<double>;

// ---------------------------------------------------------------------------------------------
// Python values as YAML: a dict scenario is emitted as YAML text and read by the file reader, so
// that every check and message of a file applies to it.

YAML::Node ToYaml(const py::handle& value) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
  if (py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    if (std::isnan(v)) return YAML::Node(".nan");
    if (std::isinf(v)) return YAML::Node(v > 0 ? ".inf" : "-.inf");
    return YAML::Node(FormatNumber(v));
  }
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [k, v] : value.cast<py::dict>()) map[py::str(k).cast<std::string>()] = ToYaml(v);
    return map;
  }
  if (py::hasattr(value, "__fspath__")) {
    return YAML::Node(py::module_::import("os").attr("fspath")(value).cast<std::string>());
  }
  if (py::isinstance<py::array>(value)) return ToYaml(value.attr("tolist")());
  if (py::hasattr(value, "__index__")) return ToYaml(py::int_(py::reinterpret_borrow<py::object>(value)));
  if (py::hasattr(value, "__float__") && !py::isinstance<py::sequence>(value)) {
    return ToYaml(py::float_(py::reinterpret_borrow<py::object>(value)));
  }
  if (py::isinstance<py::sequence>(value)) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const py::handle item : value) list.push_back(ToYaml(item));
    return list;
  }
  throw py::type_error("cannot write a " + py::str(value.get_type()).cast<std::string>() +
                       " as a scenario value (expected None, bool, int, float, str, a list or a dict)");
}

std::string EmitYaml(const YAML::Node& node, bool flow) {
  YAML::Emitter e;
  if (flow) e << YAML::Flow;
  e << node;
  return e.c_str();
}

// `set={"vehicle.mass": 350}` as the texts of `--set vehicle.mass=350`; a str value is YAML text
std::vector<std::string> OverrideTexts(const py::object& set) {
  std::vector<std::string> texts;
  if (set.is_none()) return texts;
  if (!py::isinstance<py::dict>(set)) {
    throw py::type_error("set: expected a dict {key path: value}, e.g. {\"vehicle.mass\": 350}");
  }
  for (const auto& [k, v] : set.cast<py::dict>()) {
    const std::string value =
        py::isinstance<py::str>(v) ? v.cast<std::string>() : EmitYaml(ToYaml(v), true);
    texts.push_back(py::str(k).cast<std::string>() + "=" + value);
  }
  return texts;
}

bool IsPath(const py::handle& o) { return py::isinstance<py::str>(o) || py::hasattr(o, "__fspath__"); }

std::string PathText(const py::handle& o) {
  return py::module_::import("os").attr("fspath")(o).cast<std::string>();
}

// the name a dict stands under in messages (its lines are those of the YAML it was written as)
constexpr char kDictName[] = "<scenario dict>";

fs::path BaseDir(const py::object& base_dir) {
  return base_dir.is_none() ? fs::current_path() : fs::path(PathText(base_dir));
}

/// A scenario from a file path or a dict of the file's structure, with the `set` overrides
/// applied as `omnisteer run --set` applies them.
sim::ScenarioSpec ReadScenario(const py::object& scenario, const py::object& set,
                               const py::object& base_dir) {
  const std::vector<sweep::Override> overrides = sweep::ParseOverrides(OverrideTexts(set));
  if (IsPath(scenario)) return sweep::ReadScenarioWithOverrides(PathText(scenario), overrides);
  if (!py::isinstance<py::dict>(scenario)) {
    throw py::type_error("scenario: expected a file path or a dict of the scenario file's keys");
  }
  YAML::Node root = ToYaml(scenario);
  if (!root["name"]) root["name"] = "scenario";
  for (const sweep::Override& o : overrides) {
    std::string error;
    const std::vector<sweep::PathStep> steps = *sweep::ParseKeyPath(o.key, &error);
    const std::string problem = sweep::SetByPath(root, steps, YAML::Load(o.value));
    if (!problem.empty()) {
      throw InputError({Problem{"", 0, 0, "--set", "'" + o.text + "': " + problem}});
    }
  }
  return sim::ReadScenarioYaml(EmitYaml(root, false), kDictName, BaseDir(base_dir));
}

void Warn(const std::string& text) {
  PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1);
  if (PyErr_Occurred() != nullptr) throw py::error_already_set();
}

void WarnScenario(const sim::ScenarioSpec& spec) {
  for (const Problem& w : spec.warnings) Warn(w.ToString());
}

py::object JsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

Array ToArray(const std::vector<double>& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

template <std::size_t N>
Array ToArray(const std::array<double, N>& v, std::size_t n) {
  Array a(static_cast<py::ssize_t>(n));
  std::copy(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n), a.mutable_data());
  return a;
}

/// `values` as n doubles (a sequence or a 1-D array); InputError at `key` otherwise.
std::vector<double> Doubles(const py::handle& values, std::size_t n, const std::string& key) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.size()) != n) {
    throw InputError(key, "expected " + std::to_string(n) + " numbers (one per wheel), found " +
                              py::repr(values).cast<std::string>());
  }
  return std::vector<double>(a.data(), a.data() + n);
}

// ---------------------------------------------------------------------------------------------
// omnisteer.run

/// The recorded cells of a run in memory, one row per sample, in the columns of the CSV.
struct Table {
  std::vector<std::string> channels;  // with units, "x[m]"
  std::vector<double> cells;
};

/// A run's samples in memory, the cells of its CSV (io::ForEachTimeSeriesCell of its kind).
class Memory final : public sim::Recorder {
 public:
  explicit Memory(Table* table, std::size_t rows) : table_(table), rows_(rows) {}
  void Begin(const plant::VehicleParams& vehicle, sim::RunKind kind) override {
    kind_ = kind;
    wheel_count_ = static_cast<int>(vehicle.wheels.size());
    table_->channels = io::TimeSeriesChannels(vehicle, kind);
    table_->cells.reserve(rows_ * table_->channels.size());
  }
  void Record(const sim::RunSample& sample) override {
    io::ForEachTimeSeriesCell(kind_, sample, wheel_count_,
                              [this](double v) { table_->cells.push_back(v); });
  }
  void End() override {}

 private:
  Table* table_;
  std::size_t rows_;
  sim::RunKind kind_ = sim::RunKind::kOpenLoop;
  int wheel_count_ = 0;
};

/// The result of omnisteer.run.
struct RunResult {
  std::string name;
  std::string kind;  // closed_loop | open_loop
  py::dict summary;
  py::dict timeseries;
  py::dict units;
};

void FillTable(const Table& table, RunResult* result) {
  const std::size_t columns = table.channels.size();
  const std::size_t rows = columns == 0 ? 0 : table.cells.size() / columns;
  for (std::size_t c = 0; c < columns; ++c) {
    const std::string& channel = table.channels[c];
    const std::size_t bracket = channel.find('[');
    const std::string name = channel.substr(0, bracket);
    const std::string unit =
        bracket == std::string::npos ? "" : channel.substr(bracket + 1, channel.size() - bracket - 2);
    Array a(static_cast<py::ssize_t>(rows));
    double* out = a.mutable_data();
    for (std::size_t r = 0; r < rows; ++r) out[r] = table.cells[r * columns + c];
    result->timeseries[py::str(name)] = a;
    result->units[py::str(name)] = unit;
  }
}

RunResult Run(const py::object& scenario, const py::object& set, const py::object& base_dir) {
  const sim::ScenarioSpec spec = ReadScenario(scenario, set, base_dir);
  WarnScenario(spec);
  RunResult result;
  result.name = spec.name;
  Table table;
  if (spec.closed_loop) {
    result.kind = "closed_loop";
    const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
    if (!setup.spec.command) {
      const FeasibilityReport report = sim::CheckScenarioFeasibility(spec, setup);
      if (!report.feasible()) {
        std::string text = "the reference is infeasible for this vehicle (running it anyway):";
        for (const Finding& f : report.findings) {
          if (f.severity == Severity::kInfeasible) text += "\n  " + f.message;
        }
        Warn(text);
      }
    }
    sim::ClosedLoopSummary summary;
    {
      Memory recorder(&table, static_cast<std::size_t>(
                                  setup.tick_count / std::max(1LL, setup.output_every) + 2));
      py::gil_scoped_release release;
      summary = sim::RunClosedLoop(setup, &recorder);
    }
    result.summary = JsonToPython(io::ClosedLoopSummaryToJson(summary, spec, setup.vehicle.params()));
  } else {
    result.kind = "open_loop";
    const sim::ScenarioSetup setup = sim::MakeScenarioSetup(spec);
    sim::RunSummary summary;
    {
      Memory recorder(&table, static_cast<std::size_t>(
                                  setup.tick_count / std::max(1LL, setup.output_every) + 2));
      py::gil_scoped_release release;
      summary = sim::RunScenario(setup, sim::RunOptions{}, &recorder);
    }
    result.summary = JsonToPython(io::SummaryToJson(summary, spec));
  }
  FillTable(table, &result);
  return result;
}

// ---------------------------------------------------------------------------------------------
// omnisteer.Vehicle


class Vehicle {
 public:
  Vehicle(const py::object& scenario, const py::object& set, const py::object& base_dir) {
    const sim::ScenarioSpec spec = ReadScenario(scenario, set, base_dir);
    WarnScenario(spec);
    if (spec.closed_loop) {
      const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
      vehicle_ = setup.vehicle;
      road_ = setup.road;
      initial_ = setup.initial_state;
      dt_ = setup.plant_step;
      sensors_ = setup.spec.sensors;
    } else {
      sim::ScenarioSetup setup = sim::MakeScenarioSetup(spec);
      vehicle_ = setup.vehicle;
      road_ = setup.road;
      initial_ = setup.initial_state;
      dt_ = spec.plant_step;
    }
    Reset();
  }

  void Reset() {
    state_ = initial_;
    output_ = sim::OutputOfState(vehicle_, state_);
    sensor_state_ = sim::SensorState{};
    ticks_ = 0;
    output_time_ = 0.0;
  }

  py::dict Step(const py::handle& steer, const py::handle& drive, const py::handle& brake) {
    const std::size_t n = vehicle_.wheel_count();
    const std::vector<double> s = Doubles(steer, n, "steer_torques");
    const std::vector<double> d = Doubles(drive, n, "drive_torques");
    const std::vector<double> b =
        brake.is_none() ? std::vector<double>(n, 0.0) : Doubles(brake, n, "brake_torques");
    plant::VehicleInput input;
    for (std::size_t i = 0; i < n; ++i) {
      input.steer_torque[i] = s[i];
      // motor side, as the motion controller commands it (WheelCommands::motor_torque)
      input.motor_torque[i] = d[i] / vehicle_.params().motor.gear_ratio;
      input.brake_torque[i] = b[i];
    }
    plant::Step(vehicle_, *road_, input, dt_, &state_, &output_);
    output_time_ = time() + dt_;  // as the run loop counts it: t_k + dt
    ++ticks_;
    return Output();
  }

  [[nodiscard]] double time() const { return static_cast<double>(ticks_) * dt_; }

  py::dict Output() const {
    const std::size_t n = vehicle_.wheel_count();
    const plant::VehicleOutput& o = output_;
    py::dict d;
    d["t"] = output_time_;
    d["pose"] = ToArray(std::array<double, 3>{o.pose.x, o.pose.y, o.pose.theta}, 3);
    d["twist"] = ToArray(std::array<double, 3>{o.twist_B.vx, o.twist_B.vy, o.twist_B.omega}, 3);
    d["acceleration"] = ToArray(
        std::array<double, 3>{o.acceleration_B.x(), o.acceleration_B.y(), o.acceleration_B.z()}, 3);
    d["speed"] = o.speed;
    d["z"] = o.z;
    d["roll"] = o.roll;
    d["pitch"] = o.pitch;
    d["wheels_lifted"] = o.wheels_lifted;
    d["finite"] = o.finite;
    auto wheel = [&](double plant::WheelOutput::*field) {
      Array a(static_cast<py::ssize_t>(n));
      for (std::size_t i = 0; i < n; ++i) a.mutable_data()[i] = o.wheels[i].*field;
      return a;
    };
    d["steer_angle"] = wheel(&plant::WheelOutput::steer_angle);
    d["steer_rate"] = wheel(&plant::WheelOutput::steer_rate);
    d["spin_rate"] = wheel(&plant::WheelOutput::spin_rate);
    d["fz"] = wheel(&plant::WheelOutput::fz);
    d["fx"] = wheel(&plant::WheelOutput::fx);
    d["fy"] = wheel(&plant::WheelOutput::fy);
    d["mz"] = wheel(&plant::WheelOutput::mz);
    d["kappa"] = wheel(&plant::WheelOutput::slip_ratio);
    d["alpha"] = wheel(&plant::WheelOutput::slip_angle);
    d["steer_torque"] = wheel(&plant::WheelOutput::steer_torque);
    d["motor_torque"] = wheel(&plant::WheelOutput::motor_torque);
    d["drive_torque"] = wheel(&plant::WheelOutput::drive_torque);
    d["brake_torque"] = wheel(&plant::WheelOutput::brake_torque);
    d["mu"] = wheel(&plant::WheelOutput::mu);
    return d;
  }

  py::dict Measurement() {
    const motion_control::RobotMeasurement m = sim::Measure(sensors_, output_, time(), &sensor_state_);
    const std::size_t n = vehicle_.wheel_count();
    py::dict d;
    d["t"] = m.time;
    d["pose"] = ToArray(std::array<double, 3>{m.pose_W.x, m.pose_W.y, m.pose_W.theta}, 3);
    d["velocity"] = ToArray(std::array<double, 2>{m.velocity_W.x(), m.velocity_W.y()}, 2);
    d["steer_angle"] = ToArray(m.steer_angle, n);
    d["wheel_speed"] = ToArray(m.wheel_speed, n);
    d["steer_effort"] = ToArray(m.steer_effort, n);
    d["drive_effort"] = ToArray(m.drive_effort, n);
    d["pose_time"] = m.pose_time;
    return d;
  }

  [[nodiscard]] double dt() const { return dt_; }
  [[nodiscard]] std::vector<std::string> WheelNames() const {
    std::vector<std::string> names;
    for (const plant::WheelParams& w : vehicle_.params().wheels) names.push_back(w.name);
    return names;
  }
  [[nodiscard]] py::array_t<double> WheelPositions() const {
    py::array_t<double> a({static_cast<py::ssize_t>(vehicle_.wheel_count()), py::ssize_t{2}});
    auto r = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < vehicle_.wheel_count(); ++i) {
      r(static_cast<py::ssize_t>(i), 0) = vehicle_.params().wheels[i].position_B.x();
      r(static_cast<py::ssize_t>(i), 1) = vehicle_.params().wheels[i].position_B.y();
    }
    return a;
  }
  [[nodiscard]] double Mass() const { return vehicle_.params().mass; }
  [[nodiscard]] double WheelRadius() const {
    return plant::EffectiveRollingRadius(vehicle_.params(),
                                         vehicle_.derived().static_deflection[0]);
  }
  [[nodiscard]] double GearRatio() const { return vehicle_.params().motor.gear_ratio; }

 private:
  plant::VehicleModel vehicle_;
  std::shared_ptr<const plant::Road> road_;
  plant::VehicleState initial_;
  plant::VehicleState state_;
  plant::VehicleOutput output_;
  sim::SensorParams sensors_;
  sim::SensorState sensor_state_;
  double dt_ = 0.001;
  long long ticks_ = 0;       // plant steps taken
  double output_time_ = 0.0;  // the time of output_ [s]
};

// ---------------------------------------------------------------------------------------------
// omnisteer.MotionController

const char* ModeName(motion_control::ControlMode mode) {
  switch (mode) {
    case motion_control::ControlMode::kTracking: return "tracking";
    case motion_control::ControlMode::kStopping: return "stopping";
    case motion_control::ControlMode::kStopped: return "stopped";
    case motion_control::ControlMode::kArrived: return "arrived";
  }
  return "tracking";
}

class MotionController {
 public:
  MotionController(const py::object& scenario, const py::object& set, const py::object& base_dir) {
    const sim::ScenarioSpec spec = ReadScenario(scenario, set, base_dir);
    WarnScenario(spec);
    if (!spec.closed_loop) {
      throw InputError("trajectory", "the motion controller follows a closed-loop scenario's "
                                     "trajectory: expected a scenario with a trajectory: section");
    }
    sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
    model_ = std::move(setup.controller);
    table_ = std::move(setup.spec.table);
    tracking_ = !setup.spec.command.has_value();
  }

  py::dict StepReference(const py::dict& measurement) {
    if (!tracking_) {
      throw InputError("command", "the scenario commands a twist and has no reference: call "
                                  "step_twist(twist, measurement)");
    }
    const motion_control::RobotMeasurement m = ToMeasurement(measurement);
    return ToPython(motion_control::Step(model_, table_, m, &state_));
  }

  py::dict StepTwist(const py::handle& twist, const py::dict& measurement) {
    const std::vector<double> t = Doubles(twist, 3, "twist");
    const motion_control::RobotMeasurement m = ToMeasurement(measurement);
    return ToPython(motion_control::StepTwist(model_, Twist2{t[0], t[1], t[2]}, m, &state_));
  }

  void Reset() { state_ = motion_control::MotionControllerState{}; }
  void Stop(double time) { motion_control::RequestStop(&state_, time); }
  [[nodiscard]] double period() const { return model_.params.period; }
  [[nodiscard]] std::size_t wheel_count() const { return model_.wheel_count; }
  [[nodiscard]] py::list Events() const {
    py::list events;
    for (std::size_t i = 0; i < state_.log.count; ++i) {
      const motion_control::MonitorEvent& e = state_.log.events[i];
      py::dict d;
      d["time_s"] = e.time;
      d["monitor"] = motion_control::MonitorName(e.monitor);
      d["wheel"] = e.wheel;
      d["value"] = e.value;
      d["severity"] = e.fault ? "fault" : "warning";
      events.append(d);
    }
    return events;
  }

 private:
  motion_control::RobotMeasurement ToMeasurement(const py::dict& d) const {
    const std::size_t n = model_.wheel_count;
    auto need = [&](const char* key) -> py::handle {
      if (!d.contains(key)) {
        throw InputError(std::string("measurement.") + key,
                         "missing; expected the keys t, pose, velocity, steer_angle, wheel_speed "
                         "(as Vehicle.measurement() gives them)");
      }
      return d[key];
    };
    motion_control::RobotMeasurement m;
    m.time = need("t").cast<double>();
    const std::vector<double> pose = Doubles(need("pose"), 3, "measurement.pose");
    m.pose_W = Pose2{pose[0], pose[1], pose[2]};
    const std::vector<double> v = Doubles(need("velocity"), 2, "measurement.velocity");
    m.velocity_W = Vector2(v[0], v[1]);
    const std::vector<double> steer = Doubles(need("steer_angle"), n, "measurement.steer_angle");
    const std::vector<double> speed = Doubles(need("wheel_speed"), n, "measurement.wheel_speed");
    for (std::size_t i = 0; i < n; ++i) {
      m.steer_angle[i] = steer[i];
      m.wheel_speed[i] = speed[i];
    }
    if (d.contains("pose_time")) m.pose_time = d["pose_time"].cast<double>();
    if (d.contains("steer_effort")) {
      const std::vector<double> e = Doubles(d["steer_effort"], n, "measurement.steer_effort");
      for (std::size_t i = 0; i < n; ++i) m.steer_effort[i] = e[i];
    }
    if (d.contains("drive_effort")) {
      const std::vector<double> e = Doubles(d["drive_effort"], n, "measurement.drive_effort");
      for (std::size_t i = 0; i < n; ++i) m.drive_effort[i] = e[i];
    }
    return m;
  }

  py::dict ToPython(const motion_control::MotionControllerOutput& o) const {
    const std::size_t n = model_.wheel_count;
    py::dict d;
    d["steer_torque"] = ToArray(o.commands.steer_torque, n);
    d["drive_torque"] = ToArray(o.commands.drive_torque, n);
    d["motor_torque"] = ToArray(o.commands.motor_torque, n);
    d["brake_torque"] = ToArray(o.commands.brake_torque, n);
    Array steer_target(static_cast<py::ssize_t>(n)), speed_target(static_cast<py::ssize_t>(n));
    for (std::size_t i = 0; i < n; ++i) {
      steer_target.mutable_data()[i] = o.wheels[i].steer_target;
      speed_target.mutable_data()[i] = o.wheels[i].speed_target;
    }
    d["steer_target"] = steer_target;
    d["speed_target"] = speed_target;
    d["twist"] = ToArray(std::array<double, 3>{o.twist_B.vx, o.twist_B.vy, o.twist_B.omega}, 3);
    d["cross_track_error"] = o.twist.location.cross_track_error;
    d["mode"] = ModeName(o.mode);
    d["fault"] = o.fault;
    d["warning"] = o.warning;
    return d;
  }

  motion_control::MotionControllerModel model_;
  ReferenceTable table_;
  motion_control::MotionControllerState state_;
  bool tracking_ = true;
};

// ---------------------------------------------------------------------------------------------
// omnisteer.trajectory.build

py::dict BuildTrajectory(const py::object& waypoints) {
  YamlReader reader = IsPath(waypoints)
                          ? YamlReader::FromFile(PathText(waypoints))
                          : YamlReader::FromString(EmitYaml(ToYaml(waypoints), false), "<waypoints dict>");
  TrajectorySection section;
  if (HasTrajectorySection(reader)) {
    section = ReadTrajectorySection(reader);
  } else {
    section.spec = ReadTrajectory(reader);
  }
  const TrajectorySpec& spec = section.spec;
  ReferenceTable table;
  if (spec.speed_profile == SpeedProfileKind::kFastest) {
    FeasibilityOptions options;
    options.lateral_acceleration_limit = spec.lateral_acceleration_limit_g * kGravity;
    SpeedProfileOptions profile_options;
    profile_options.limits = options;
    profile_options.reserve = spec.speed_profile_reserve;
    table = BuildReference(spec, FastestSpeedProfile(spec, profile_options));
  } else {
    table = BuildReference(spec);
  }
  const std::vector<ReferenceRow>& rows = table.rows();
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::dict d;
  auto column = [&](const char* name, double ReferenceRow::*field) {
    Array a(n);
    for (py::ssize_t i = 0; i < n; ++i) a.mutable_data()[i] = rows[static_cast<std::size_t>(i)].*field;
    d[name] = a;
  };
  column("x", &ReferenceRow::x);
  column("y", &ReferenceRow::y);
  column("s", &ReferenceRow::s);
  column("beta", &ReferenceRow::beta);
  column("v", &ReferenceRow::v);
  column("t", &ReferenceRow::t);
  column("tx", &ReferenceRow::tx);
  column("ty", &ReferenceRow::ty);
  column("curvature", &ReferenceRow::curvature);
  column("cx", &ReferenceRow::cx);
  column("cy", &ReferenceRow::cy);
  column("a", &ReferenceRow::a);
  py::array_t<bool> user(n);
  for (py::ssize_t i = 0; i < n; ++i) user.mutable_data()[i] = rows[static_cast<std::size_t>(i)].user_point;
  d["user_point"] = user;
  return d;
}

// ---------------------------------------------------------------------------------------------
// omnisteer.kinematics.inverse

py::dict Inverse(const py::object& wheels, const py::handle& twist, const py::object& cor,
                 const py::object& previous, const py::object& wheel_radius) {
  WheelLayout layout = ThesisRobotLayout();
  if (!wheels.is_none()) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(wheels);
    if (!a || a.ndim() != 2 || a.shape(1) != 2 || a.shape(0) < 1 ||
        a.shape(0) > static_cast<py::ssize_t>(motion_control::kMaxControlWheels)) {
      throw InputError("wheels", "expected the wheel positions as N rows (x, y) in B [m], 1 <= N <= " +
                                     std::to_string(motion_control::kMaxControlWheels) + ", found " +
                                     py::repr(wheels).cast<std::string>());
    }
    layout.positions_B.clear();
    layout.names.clear();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      const double x = a.at(i, 0), y = a.at(i, 1);
      if (!std::isfinite(x) || !std::isfinite(y)) {
        throw InputError("wheels[" + std::to_string(i) + "]", "found a non-finite position");
      }
      layout.positions_B.emplace_back(x, y);
      layout.names.push_back("w" + std::to_string(i));
    }
  }
  if (!wheel_radius.is_none()) {
    const double r = wheel_radius.cast<double>();
    if (!(r > 0.0) || !std::isfinite(r)) {
      throw InputError("wheel_radius", "found " + FormatNumber(r) + ", expected a radius > 0 m");
    }
    layout.wheel_radius = r;
  }
  const std::size_t n = layout.positions_B.size();
  const std::vector<double> t = Doubles(twist, 3, "twist");
  for (const double v : t) {
    if (!std::isfinite(v)) throw InputError("twist", "found a non-finite component");
  }
  Vector2 centre = Vector2::Zero();
  if (!cor.is_none()) {
    const std::vector<double> c = Doubles(cor, 2, "cor");
    centre = Vector2(c[0], c[1]);
  }
  const std::vector<double> prev = previous.is_none() ? std::vector<double>(n, 0.0)
                                                      : Doubles(previous, n, "previous");
  std::vector<WheelCommand> commands(n);
  (void)InverseKinematicsAbout(layout, Twist2{t[0], t[1], t[2]}, centre, prev, commands);
  Array angle(static_cast<py::ssize_t>(n)), speed(static_cast<py::ssize_t>(n)),
      rate(static_cast<py::ssize_t>(n));
  py::array_t<bool> reversed(static_cast<py::ssize_t>(n)), held(static_cast<py::ssize_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    angle.mutable_data()[i] = commands[i].steer_angle;
    speed.mutable_data()[i] = commands[i].speed;
    rate.mutable_data()[i] = commands[i].wheel_rate;
    reversed.mutable_data()[i] = commands[i].reversed;
    held.mutable_data()[i] = commands[i].held;
  }
  py::dict d;
  d["steer_angle"] = angle;
  d["speed"] = speed;
  d["wheel_rate"] = rate;
  d["reversed"] = reversed;
  d["held"] = held;
  return d;
}

// ---------------------------------------------------------------------------------------------
// omnisteer.tire

class Tyre {
 public:
  Tyre(const py::object& file, const py::object& pressure) {
    file_ = PathText(file);
    Diagnostics warnings;
    params_ = plant::LoadMagicFormulaParams(file_, &warnings);
    for (const Problem& w : warnings.problems()) Warn(w.ToString());
    if (!pressure.is_none()) {
      if (!plant::HasPressureTerms(params_)) {
        throw InputError("pressure", file_ + " has no pressure terms (FITTYP " +
                                         std::to_string(params_.model.fittyp) +
                                         ", no NOMPRES); expected an MF 6.1 file (FITTYP 61 or 62) "
                                         "with NOMPRES");
      }
      params_ = plant::WithInflationPressure(std::move(params_), pressure.cast<double>());
    }
    tyre_ = plant::TyreModel(params_);
  }

  py::dict Evaluate(const py::object& fz, const py::object& kappa, const py::object& alpha,
                    const py::object& gamma, const py::object& vx, const py::object& friction_scale,
                    bool pure) const {
    py::module_ np = py::module_::import("numpy");
    const py::object vx_value = vx.is_none() ? py::object(py::float_(params_.model.longvl)) : vx;
    const py::tuple arrays = np.attr("broadcast_arrays")(fz, kappa, alpha, gamma, vx_value, friction_scale);
    std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>> in;
    for (const py::handle a : arrays) {
      in.push_back(py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          np.attr("ascontiguousarray")(a, "dtype"_a = "float64")));
    }
    const py::tuple shape = arrays[0].attr("shape");
    const auto size = static_cast<std::size_t>(in[0].size());
    Array fx(shape.cast<std::vector<py::ssize_t>>()), fy(shape.cast<std::vector<py::ssize_t>>()),
        mz(shape.cast<std::vector<py::ssize_t>>()), my(shape.cast<std::vector<py::ssize_t>>());
    const plant::SlipCombination combination =
        pure ? plant::SlipCombination::kPure : plant::SlipCombination::kCombined;
    for (std::size_t i = 0; i < size; ++i) {
      plant::MagicFormulaInput x;
      x.fz = in[0].data()[i];
      x.kappa = in[1].data()[i];
      x.alpha = in[2].data()[i];
      x.gamma = in[3].data()[i];
      x.vx = in[4].data()[i];
      x.friction_scale = in[5].data()[i];
      const plant::MagicFormulaOutput o = plant::EvaluateMagicFormula(tyre_, x, combination);
      fx.mutable_data()[i] = o.fx;
      fy.mutable_data()[i] = o.fy;
      mz.mutable_data()[i] = o.mz;
      my.mutable_data()[i] = o.my;
    }
    py::dict d;
    d["fx"] = fx;
    d["fy"] = fy;
    d["mz"] = mz;
    d["my"] = my;
    return d;
  }

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] double longvl() const { return params_.model.longvl; }
  [[nodiscard]] double fnomin() const { return params_.vertical.fnomin; }
  [[nodiscard]] double unloaded_radius() const { return params_.dimension.unloaded_radius; }

 private:
  std::string file_;
  plant::MagicFormulaParams params_;
  plant::TyreModel tyre_;  ///< params_, compiled
};

// ---------------------------------------------------------------------------------------------
// omnisteer.sweep

py::dict ReadResultsTable(const fs::path& file) {
  const FileContents contents = ReadWholeFile(file.string());
  py::module_ csv = py::module_::import("csv");
  py::module_ io = py::module_::import("io");
  const py::list rows = py::list(csv.attr("reader")(io.attr("StringIO")(contents.text)));
  py::dict table;
  if (rows.empty()) return table;
  const py::list header = rows[0];
  const std::size_t columns = header.size();
  const std::size_t n = rows.size() - 1;
  py::module_ np = py::module_::import("numpy");
  for (std::size_t c = 0; c < columns; ++c) {
    std::vector<double> numbers(n);
    bool numeric = true;
    py::list texts;
    for (std::size_t r = 0; r < n; ++r) {
      const py::list row = rows[r + 1];
      const std::string cell = c < row.size() ? row[c].cast<std::string>() : std::string();
      texts.append(cell);
      if (!numeric) continue;
      if (cell.empty()) {
        numbers[r] = std::nan("");
        continue;
      }
      char* end = nullptr;
      numbers[r] = std::strtod(cell.c_str(), &end);
      numeric = end == cell.c_str() + cell.size();
    }
    const py::object name = header[c];
    if (numeric) {
      table[name] = ToArray(numbers);
    } else {
      table[name] = np.attr("array")(texts, "dtype"_a = "str");
    }
  }
  return table;
}

py::dict Sweep(const py::object& sweep_file, const py::object& output, int jobs,
               const py::object& base_dir) {
  const sweep::SweepSpec spec =
      IsPath(sweep_file) ? sweep::ReadSweepFile(PathText(sweep_file))
                         : sweep::ReadSweepYaml(EmitYaml(ToYaml(sweep_file), false),
                                                "<sweep dict>", BaseDir(base_dir));
  py::object tempdir;
  fs::path dir;
  if (output.is_none()) {
    tempdir = py::module_::import("tempfile").attr("TemporaryDirectory")("prefix"_a = "omnisteer-sweep-");
    dir = fs::path(tempdir.attr("name").cast<std::string>()) / spec.name;
  } else {
    dir = PathText(output);
  }
  sweep::SweepOptions options;
  options.jobs = jobs;
  options.progress = false;
  {
    py::gil_scoped_release release;
    (void)sweep::RunSweep(spec, dir, options);
  }
  py::dict table = ReadResultsTable(dir / "results.csv");
  if (!tempdir.is_none()) tempdir.attr("cleanup")();
  return table;
}

}  // namespace
}  // namespace omnisteer::python

namespace osp = omnisteer::python;

PYBIND11_MODULE(omnisteer, m) {
  m.doc() =
      "omnisteer: trajectory tracking and vehicle dynamics for four-wheel-steered, "
      "four-wheel-driven vehicles.\n\n"
      "run(scenario, set=...) runs a scenario as `omnisteer run` does; sweep(...) runs a sweep;\n"
      "Vehicle, MotionController, trajectory.build, kinematics.inverse and tire.evaluate are the\n"
      "blocks for a loop of one's own. Every quantity is SI (m, s, rad, N, N m). Bad input raises\n"
      "omnisteer.InputError (a ValueError) with the message of the command-line tool.";
#ifdef OMNISTEER_VERSION
  m.attr("__version__") = OMNISTEER_VERSION;
#endif

  static py::exception<omnisteer::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<omnisteer::OutputError> output_error(m, "OutputError", PyExc_OSError);
  input_error.doc() =
      "Bad input: a scenario, sweep, trajectory or tyre file (or dict) or an argument. The "
      "message is the command-line tool's: every problem, one a line, each with its file, line "
      "and key.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const omnisteer::InputError& e) {
      input_error(e.what());
    } catch (const omnisteer::OutputError& e) {
      output_error(e.what());
    }
  });

  py::class_<osp::RunResult>(m, "RunResult",
                             "The result of run(): summary (the dict of summary.json), timeseries "
                             "(a dict of NumPy arrays, one per channel of timeseries.csv, SI) and "
                             "units (channel -> unit).")
      .def_readonly("name", &osp::RunResult::name, "the scenario's name")
      .def_readonly("kind", &osp::RunResult::kind, "'closed_loop' or 'open_loop'")
      .def_readonly("summary", &osp::RunResult::summary,
                    "the run's summary, the keys of summary.json (termination, errors, "
                    "accelerations, torques, monitor events, …)")
      .def_readonly("timeseries", &osp::RunResult::timeseries,
                    "channel name (as the CSV header without the unit) -> NumPy array, one value "
                    "per recorded sample")
      .def_readonly("units", &osp::RunResult::units, "channel name -> unit ('m', 'rad/s', …)")
      .def("__repr__", [](const osp::RunResult& r) {
        const std::size_t samples =
            r.timeseries.contains("t") ? py::len(py::object(r.timeseries["t"])) : 0;
        const std::string termination =
            r.summary.contains("termination")
                ? py::str(py::object(r.summary["termination"])).cast<std::string>()
                : std::string("?");
        return "<omnisteer.RunResult " + r.name + " (" + r.kind + "): " + termination + ", " +
               std::to_string(samples) + " samples of " +
               std::to_string(py::len(r.timeseries)) + " channels>";
      });

  m.def("run", &osp::Run, "scenario"_a, py::kw_only(), "set"_a = py::none(), "base_dir"_a = py::none(),
        "Runs a scenario as `omnisteer run` does (closed loop with a trajectory: section, else open "
        "loop) and returns a RunResult with the same numbers as the tool's files.\n\n"
        "scenario: a scenario file path, or a dict of the same structure (read as that file would "
        "be; a relative tyre_file against base_dir, default the current directory).\n"
        "set: {key path: value} as `--set KEY=VALUE`, applied in order, e.g. "
        "{'vehicle.mass': 350}; a str value is YAML text.");
  m.def("sweep", &osp::Sweep, "sweep_file"_a, py::kw_only(), "output"_a = py::none(), "jobs"_a = 0,
        "base_dir"_a = py::none(),
        "Runs a sweep as `omnisteer sweep` does and returns its results table (results.csv) as a "
        "dict column -> NumPy array (numbers as float, words as str).\n\n"
        "sweep_file: a sweep file path or a dict of its structure; output: the sweep folder "
        "(kept, resumed as by the tool), default a temporary one removed afterwards; jobs: worker "
        "threads (0: every core).");
  m.def(
      "find_data_file",
      [](const std::string& relative) -> py::object {
        const std::optional<std::filesystem::path> f = omnisteer::FindDataFile(relative);
        if (!f) return py::none();
        return py::module_::import("pathlib").attr("Path")(f->string());
      },
      "relative"_a,
      "The shipped file `relative` (e.g. 'scenarios/thesis/clothoid.yaml', 'tyres/robot_10in.tir') "
      "as a pathlib.Path, found as the tool finds it ($OMNISTEER_DATA_DIR, the installed share/"
      "omnisteer, the source tree), or None.");

  py::class_<osp::Vehicle>(
      m, "Vehicle",
      "The vehicle model (plant) of a scenario: its vehicle, road and start state. step() advances "
      "it by one plant period dt with torques held over the step and returns its output: 't', "
      "'pose' [x, y, yaw] in W, 'twist' [vx, vy, yaw_rate] and 'acceleration' [ax, ay, az] in the "
      "body frame, 'speed', 'z', 'roll', 'pitch', 'wheels_lifted', 'finite', and per wheel (NumPy "
      "arrays in the order of wheel_names) 'steer_angle', 'steer_rate', 'spin_rate', 'fz', 'fx', "
      "'fy', 'mz', 'kappa', 'alpha', 'steer_torque', 'motor_torque', 'drive_torque', "
      "'brake_torque', 'mu'.")
      .def(py::init<const py::object&, const py::object&, const py::object&>(), "scenario"_a,
           py::kw_only(), "set"_a = py::none(), "base_dir"_a = py::none(),
           "scenario and set as for run()")
      .def("step", &osp::Vehicle::Step, "steer_torques"_a, "drive_torques"_a,
           "brake_torques"_a = py::none(),
           "One plant step. steer_torques [N m] at the steering axes; drive_torques [N m] at the "
           "wheels as the motion controller commands them (the motor gives drive/gear_ratio, less "
           "the gear's losses, within its limits); brake_torques [N m] >= 0 (default 0). Returns the "
           "output after the step (see the class).")
      .def("measurement", &osp::Vehicle::Measurement,
           "What the robot measures now, through the scenario's sensors: 't', 'pose' [x, y, yaw], "
           "'velocity' [vx, vy] of the CoG in W, 'steer_angle', 'wheel_speed', 'steer_effort', "
           "'drive_effort' per wheel and 'pose_time' — the input of MotionController.step.")
      .def("output", &osp::Vehicle::Output, "The output of the last step (of the start state before any).")
      .def("reset", &osp::Vehicle::Reset, "Back to the scenario's start state at t = 0.")
      .def_property_readonly("t", &osp::Vehicle::time,
                             "simulated time [s]: steps taken x dt, the time of the next measurement")
      .def_property_readonly("dt", &osp::Vehicle::dt, "the plant period [s] (scenario plant_step)")
      .def_property_readonly("wheel_names", &osp::Vehicle::WheelNames)
      .def_property_readonly("wheel_positions", &osp::Vehicle::WheelPositions,
                             "wheel centres (x, y) in the body frame about the CoG [m], one row a wheel")
      .def_property_readonly("mass", &osp::Vehicle::Mass, "[kg]")
      .def_property_readonly("wheel_radius", &osp::Vehicle::WheelRadius,
                             "effective rolling radius at the static load [m]")
      .def_property_readonly("gear_ratio", &osp::Vehicle::GearRatio,
                             "wheel speed = motor speed / gear_ratio");

  py::class_<osp::MotionController>(
      m, "MotionController",
      "The motion controller of a closed-loop scenario (its reference trajectory and controller "
      "parameters): locator and twist, inverse kinematics, steering and wheel-speed control. "
      "step() is one controller period; hold its commands over the period (period / dt plant "
      "steps).")
      .def(py::init<const py::object&, const py::object&, const py::object&>(), "scenario"_a,
           py::kw_only(), "set"_a = py::none(), "base_dir"_a = py::none(),
           "scenario and set as for run(); it needs a trajectory: section")
      .def("step", &osp::MotionController::StepReference, "measurement"_a,
           "One step following the reference. measurement: a dict as Vehicle.measurement() gives. "
           "Returns per wheel 'steer_torque', 'drive_torque' (at the wheel), 'motor_torque', "
           "'brake_torque', 'steer_target', 'speed_target', and 'twist' [vx, vy, omega] (body), "
           "'cross_track_error', 'mode', 'fault', 'warning'.")
      .def("step_twist", &osp::MotionController::StepTwist, "twist"_a, "measurement"_a,
           "One step following a commanded body twist [vx, vy, omega] instead of the reference.")
      .def("stop", &osp::MotionController::Stop, "time"_a, "Starts the controlled stop at `time` [s].")
      .def("reset", &osp::MotionController::Reset, "Back to the state before the first step.")
      .def_property_readonly("period", &osp::MotionController::period, "controller period [s]")
      .def_property_readonly("wheel_count", &osp::MotionController::wheel_count)
      .def_property_readonly("events", &osp::MotionController::Events,
                             "the monitor events so far: dicts time_s, monitor, wheel, value, severity");

  py::module_ trajectory = m.def_submodule("trajectory", "Reference trajectories (omnisteer trajectory).");
  trajectory.def("build", &osp::BuildTrajectory, "waypoints"_a,
                 "Builds the reference table of a waypoint file (path) or a dict of its structure "
                 "(waypoints, polar or pieces, or a trajectory: section with a generator) and "
                 "returns its columns as NumPy arrays: x, y, s, beta, v, t, tx, ty, curvature, cx, "
                 "cy, a, user_point (the columns of `omnisteer trajectory --csv`, SI).");

  py::module_ kinematics = m.def_submodule("kinematics", "Inverse kinematics (omnisteer kinematics).");
  kinematics.def("inverse", &osp::Inverse, "wheels"_a, "twist"_a, py::kw_only(), "cor"_a = py::none(),
                 "previous"_a = py::none(), "wheel_radius"_a = py::none(),
                 "Steering angle and wheel speed of each wheel for a body twist.\n\n"
                 "wheels: wheel centres, N rows (x, y) in the body frame [m], or None for the thesis "
                 "robot; twist: (vx, vy, omega) [m/s, rad/s] about the CoG, or about cor (x, y); "
                 "previous: the wheels' current angles (default 0). Returns 'steer_angle' [rad], "
                 "'speed' [m/s], 'wheel_rate' [rad/s], 'reversed', 'held' per wheel.");

  py::module_ tire = m.def_submodule("tire", "The Magic Formula tyre of a .tir file (omnisteer tire).");
  py::class_<osp::Tyre>(tire, "Tyre", "A tyre read from a .tir file (PAC2002 or MF 6.1).")
      .def(py::init<const py::object&, const py::object&>(), "file"_a, py::kw_only(),
           "pressure"_a = py::none(), "pressure: the inflation pressure [Pa] of an MF 6.1 file")
      .def("evaluate", &osp::Tyre::Evaluate, "fz"_a, "kappa"_a, "alpha"_a, "gamma"_a = 0.0,
           "vx"_a = py::none(), py::kw_only(), "friction_scale"_a = 1.0, "pure"_a = false,
           "Steady-state forces over NumPy arrays at once (broadcast): fz [N], kappa [-], alpha "
           "[rad], gamma [rad], vx [m/s] (default the file's LONGVL). Returns 'fx', 'fy' [N], "
           "'mz', 'my' [N m] in ISO axes, arrays of the broadcast shape.")
      .def_property_readonly("file", &osp::Tyre::file)
      .def_property_readonly("longvl", &osp::Tyre::longvl, "LONGVL [m/s]")
      .def_property_readonly("fnomin", &osp::Tyre::fnomin, "FNOMIN [N]")
      .def_property_readonly("unloaded_radius", &osp::Tyre::unloaded_radius, "R0 [m]");
  tire.def(
      "evaluate",
      [](const py::object& file, const py::object& fz, const py::object& kappa,
         const py::object& alpha, const py::object& gamma, const py::object& vx,
         const py::object& pressure, const py::object& friction_scale, bool pure) {
        return osp::Tyre(file, pressure).Evaluate(fz, kappa, alpha, gamma, vx, friction_scale, pure);
      },
      "file"_a, "fz"_a, "kappa"_a, "alpha"_a, "gamma"_a = 0.0, "vx"_a = py::none(), py::kw_only(),
      "pressure"_a = py::none(), "friction_scale"_a = 1.0, "pure"_a = false,
      "Tyre(file, pressure=pressure).evaluate(fz, kappa, alpha, gamma, vx, ...)");
}
