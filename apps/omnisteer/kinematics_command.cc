// `omnisteer kinematics`: wheel commands, ICR and mobility of N steered wheels for one twist
// (inverse kinematics §4.3.5.1, mobility §2.2.1.2, singularities §2.2.2).

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apps/omnisteer/command.h"
#include "apps/omnisteer/number_argument.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"
#include "omnisteer/kinematics/forward_kinematics.h"
#include "omnisteer/kinematics/inverse_kinematics.h"
#include "omnisteer/kinematics/wheel_layout.h"

namespace omnisteer::cli {

namespace {

struct KinematicsOptions {
  std::string wheels;       // "x1,y1;x2,y2;..." [m], empty for the thesis robot
  std::string twist;        // "vx,vy,omega" [m/s, m/s, rad/s]
  std::string cor;          // "x,y" [m], the point the twist is given about; empty for the CoG
  std::string radius;       // wheel radius [m]; empty for the layout's
  std::string steer_limit;  // symmetric steering stop [deg]; empty for the layout's
  bool json = false;
  // which of the optional values were given on the command line (an empty one is an error)
  bool wheels_given = false;
  bool cor_given = false;
  bool radius_given = false;
  bool steer_limit_given = false;
};

std::vector<std::string_view> Split(std::string_view s, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = s.find(separator, start);
    parts.push_back(s.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

// One number of an option's comma-separated tuple, with the magnitude it may have: beyond it the
// value is a typo or a unit mix-up (and products of such values overflow to inf, which the
// inverse kinematics would answer with "held" wheels).
struct Component {
  std::string name;  // "vx"
  std::string unit;  // "m/s"
  double max_abs;    // |value| <= max_abs
};

// The limits of the options (README.md "omnisteer kinematics"): a speed of 1000 m/s
// (3600 km/h), a yaw rate of 1000 rad/s (~9500 rpm) and a position 1 km from the CoG are beyond
// any wheeled vehicle, yet leave every product of the kinematics far from overflow.
constexpr double kMaxSpeed = 1e3;     // |vx|, |vy| [m/s]
constexpr double kMaxYawRate = 1e3;   // |omega| [rad/s]
constexpr double kMaxPosition = 1e3;  // |x|, |y| of a wheel and of --cor [m]
constexpr double kMinRadius = 1e-3;   // --radius [m]
constexpr double kMaxRadius = 10.0;   // --radius [m]

std::vector<Component> TwistComponents() {
  return {{"vx", "m/s", kMaxSpeed}, {"vy", "m/s", kMaxSpeed}, {"omega", "rad/s", kMaxYawRate}};
}

std::vector<Component> PointComponents() {
  return {{"x", "m", kMaxPosition}, {"y", "m", kMaxPosition}};
}

// a comma-separated list of exactly components.size() finite numbers, each within its
// magnitude; problems go to `diagnostics`
std::optional<std::vector<double>> ParseTuple(std::string_view option, std::string_view text,
                                              const std::vector<Component>& components,
                                              Diagnostics* diagnostics) {
  std::vector<std::string> names;
  std::vector<std::string> ranges;
  for (const Component& c : components) {
    names.push_back(c.name);
    ranges.push_back(fmt::format("|{}| <= {:g} {}", c.name, c.max_abs, c.unit));
  }
  const std::string expected =
      fmt::format("expected {} comma-separated finite numbers {} with {}", names.size(),
                  fmt::join(names, ","), fmt::join(ranges, ", "));
  if (Trim(text).empty()) {
    diagnostics->Add(std::string(option), "found an empty value; " + expected);
    return std::nullopt;
  }
  const std::vector<std::string_view> parts = Split(text, ',');
  if (parts.size() != names.size()) {
    diagnostics->Add(std::string(option),
                     fmt::format("found \"{}\" with {} component{}; {}", text, parts.size(),
                                 parts.size() == 1 ? "" : "s", expected));
    return std::nullopt;
  }
  std::vector<double> values;
  bool ok = true;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Component& c = components[k];
    const std::optional<double> value = ParseDouble(parts[k]);
    if (!value) {
      diagnostics->Add(std::string(option), fmt::format("found \"{}\" with {} = \"{}\", not a "
                                                        "number; {}",
                                                        text, c.name, Trim(parts[k]), expected));
      ok = false;
    } else if (!std::isfinite(*value)) {
      diagnostics->Add(std::string(option), fmt::format("found \"{}\" with {} = {}; {}", text,
                                                        c.name, *value, expected));
      ok = false;
    } else if (!(std::abs(*value) <= c.max_abs)) {
      diagnostics->Add(std::string(option),
                       fmt::format("found \"{}\" with {} = {:g} {}, more than {:g} {} in "
                                   "magnitude; {}",
                                   text, c.name, *value, c.unit, c.max_abs, c.unit, expected));
      ok = false;
    } else {
      values.push_back(*value);
    }
  }
  if (!ok) return std::nullopt;
  return values;
}

// a single finite number within [lo, hi] (lo_open: (lo, hi])
std::optional<double> ParseBounded(std::string_view option, std::string_view text, double lo,
                                   bool lo_open, double hi, std::string_view expected,
                                   Diagnostics* diagnostics) {
  const std::optional<double> value = ParseDouble(text);
  if (!value || !std::isfinite(*value) || !(lo_open ? *value > lo : *value >= lo) ||
      !(*value <= hi)) {
    diagnostics->Add(std::string(option), fmt::format("found \"{}\"; expected {}", text, expected));
    return std::nullopt;
  }
  return value;
}

WheelLayout BuildLayout(const KinematicsOptions& options, Diagnostics* diagnostics) {
  WheelLayout layout = ThesisRobotLayout();
  if (options.wheels_given) {
    layout.positions_B.clear();
    layout.names.clear();
    const std::vector<std::string_view> wheels = Split(options.wheels, ';');
    for (std::size_t i = 0; i < wheels.size(); ++i) {
      const std::string option = fmt::format("--wheels (wheel {})", i);
      const auto xy = ParseTuple(option, Trim(wheels[i]), PointComponents(), diagnostics);
      if (xy) {
        layout.positions_B.emplace_back((*xy)[0], (*xy)[1]);
        layout.names.push_back(fmt::format("w{}", i));
      }
    }
    if (!diagnostics->empty()) return layout;
  }
  if (options.radius_given) {
    if (const auto r = ParseBounded(
            "--radius", options.radius, kMinRadius, false, kMaxRadius,
            fmt::format("a wheel radius within [{:g}, {:g}] m", kMinRadius, kMaxRadius),
            diagnostics)) {
      layout.wheel_radius = *r;
    }
  }
  if (options.steer_limit_given) {
    if (const auto limit = ParseBounded("--steer-limit", options.steer_limit, 0.0, true, 180.0,
                                        "a steering stop in (0, 180] [deg]", diagnostics)) {
      layout.min_steer_angle = -DegToRad(*limit);
      layout.max_steer_angle = DegToRad(*limit);
    }
  }
  for (const std::string& problem : ValidateLayout(layout)) {
    diagnostics->Add("--wheels", problem);
  }
  return layout;
}

std::string Flags(const WheelCommand& c) {
  std::string flags;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!flags.empty()) flags += ",";
    flags += name;
  };
  add(c.reversed, "reversed");
  add(c.held, "held");
  add(c.unreachable, "unreachable");
  return flags.empty() ? "-" : flags;
}

nlohmann::json Point(const Vector2& p) { return {{"x", p.x()}, {"y", p.y()}}; }

int Run(const KinematicsOptions& options) {
  Diagnostics diagnostics;
  const WheelLayout layout = BuildLayout(options, &diagnostics);
  const auto twist_values = ParseTuple("--twist", options.twist, TwistComponents(), &diagnostics);
  std::optional<std::vector<double>> cor_values;
  if (options.cor_given) {
    cor_values = ParseTuple("--cor", options.cor, PointComponents(), &diagnostics);
  }
  diagnostics.ThrowIfAny();

  const Twist2 twist{(*twist_values)[0], (*twist_values)[1], (*twist_values)[2]};
  const Vector2 centre_B =
      cor_values ? Vector2((*cor_values)[0], (*cor_values)[1]) : Vector2::Zero();
  const Twist2 twist_cog = TwistAboutCog(twist, centre_B);

  // previous angles 0: a wheel that cannot be steered by the twist stays straight
  const std::size_t n = layout.positions_B.size();
  const std::vector<double> previous(n, 0.0);
  std::vector<WheelCommand> commands(n);
  const InverseKinematicsStatus status =
      InverseKinematicsAbout(layout, twist, centre_B, previous, commands);
  std::vector<double> angles(n);
  for (std::size_t i = 0; i < n; ++i) angles[i] = commands[i].steer_angle;
  const MobilityResult mobility = AnalyseMobility(layout, angles);
  Vector2 twist_icr = Vector2::Zero();
  const bool twist_has_icr = TwistIcr(twist_cog, &twist_icr);
  const bool zero_twist = twist_cog.vx == 0.0 && twist_cog.vy == 0.0 && twist_cog.omega == 0.0;

  if (options.json) {
    nlohmann::json wheels = nlohmann::json::array();
    for (std::size_t i = 0; i < n; ++i) {
      const WheelCommand& c = commands[i];
      wheels.push_back({{"name", layout.names[i]},
                        {"x", layout.positions_B[i].x()},
                        {"y", layout.positions_B[i].y()},
                        {"steer_angle", c.steer_angle},
                        {"speed", c.speed},
                        {"wheel_rate", c.wheel_rate},
                        {"reversed", c.reversed},
                        {"held", c.held},
                        {"unreachable", c.unreachable}});
    }
    nlohmann::json out;
    out["wheels"] = std::move(wheels);
    out["twist_cog"] = {{"vx", twist_cog.vx}, {"vy", twist_cog.vy}, {"omega", twist_cog.omega}};
    out["icr"] = twist_has_icr ? Point(twist_icr) : nlohmann::json(nullptr);
    out["mobility"] = {{"rank", mobility.rank},
                       {"degree_of_mobility", mobility.degree_of_mobility},
                       {"degree_of_steerability", mobility.degree_of_steerability},
                       {"singular", mobility.singular},
                       {"translation_only", mobility.translation_only},
                       {"icr", mobility.has_icr ? Point(mobility.icr_B) : nlohmann::json(nullptr)},
                       {"nearest_wheel", mobility.nearest_wheel},
                       {"icr_to_wheel_distance", mobility.icr_to_wheel_distance},
                       {"smallest_singular_value", mobility.smallest_singular_value}};
    out["unreachable_wheels"] = status.unreachable_wheels;
    std::printf("%s\n", out.dump(2).c_str());
    return status.unreachable_wheels > 0 ? kExitLimitExceeded : kExitOk;
  }

  // the report for a human
  fmt::print("{} wheels{}, wheel radius {:g} m, steering stops {:g} to {:g} deg\n", n,
             !options.wheels_given ? " (thesis robot, ISO axes: x forward, y left)" : "",
             layout.wheel_radius, RadToDeg(layout.min_steer_angle),
             RadToDeg(layout.max_steer_angle));
  if (cor_values) {
    fmt::print("twist about ({:g}, {:g}) m: vx {:g} m/s, vy {:g} m/s, omega {:g} rad/s\n",
               centre_B.x(), centre_B.y(), twist.vx, twist.vy, twist.omega);
  }
  fmt::print("twist about the CoG: vx {:g} m/s, vy {:g} m/s, omega {:g} rad/s\n\n", twist_cog.vx,
             twist_cog.vy, twist_cog.omega);
  fmt::print("{:>3}  {:<6} {:>8} {:>8} {:>12} {:>12} {:>12} {:>13}  {}\n", "#", "wheel", "x [m]",
             "y [m]", "steer [rad]", "steer [deg]", "speed [m/s]", "rate [rad/s]", "flags");
  for (std::size_t i = 0; i < n; ++i) {
    const WheelCommand& c = commands[i];
    fmt::print("{:>3}  {:<6} {:>8.4f} {:>8.4f} {:>12.6f} {:>12.3f} {:>12.6f} {:>13.5f}  {}\n", i,
               layout.names[i], layout.positions_B[i].x(), layout.positions_B[i].y(), c.steer_angle,
               RadToDeg(c.steer_angle), c.speed, c.wheel_rate, Flags(c));
  }
  fmt::print("\n");
  if (twist_has_icr) {
    fmt::print("ICR of the twist: ({:.4f}, {:.4f}) m in the body frame\n", twist_icr.x(),
               twist_icr.y());
  } else if (zero_twist) {
    fmt::print("ICR of the twist: none (zero twist, steering angles held)\n");
  } else {
    fmt::print("ICR of the twist: at infinity (pure translation)\n");
  }
  fmt::print(
      "mobility of the commanded angles: rank {}, degree of mobility dm = {}, degree of "
      "steerability ds = {}, singular: {}\n",
      mobility.rank, mobility.degree_of_mobility, mobility.degree_of_steerability,
      mobility.singular ? "yes" : "no");
  if (mobility.has_icr) {
    fmt::print("  ICR of the angles ({:.4f}, {:.4f}) m, nearest wheel {} at {:.4f} m\n",
               mobility.icr_B.x(), mobility.icr_B.y(), layout.names[mobility.nearest_wheel],
               mobility.icr_to_wheel_distance);
  } else if (mobility.translation_only) {
    fmt::print("  the wheels are parallel: the angles allow translation only\n");
  } else if (mobility.rank < 2) {
    fmt::print("  the wheel axes lie on one line: the ICR may be anywhere on it (2.2.2)\n");
  } else if (mobility.rank == 3) {
    fmt::print("  the angles are inconsistent: no motion without slip\n");
  }
  if (mobility.singular && mobility.has_icr) {
    fmt::print("  the ICR is at wheel {}: its steering rate is unbounded near here (eq. 2.36)\n",
               layout.names[mobility.nearest_wheel]);
  }
  if (status.unreachable_wheels > 0) {
    std::fflush(stdout);
    std::fprintf(stderr,
                 "omnisteer kinematics: %d wheel(s) cannot reach their heading within the "
                 "steering stops; their angles are clamped to the nearest stop\n",
                 status.unreachable_wheels);
    return kExitLimitExceeded;
  }
  return kExitOk;
}

}  // namespace

CommandRunner RegisterKinematicsCommand(CLI::App& app) {
  auto options = std::make_shared<KinematicsOptions>();
  CLI::App* sub = app.add_subcommand(
      "kinematics",
      "Steering angles and wheel speeds of N steered wheels for one body twist (inverse "
      "kinematics, thesis 4.3.5.1), with the ICR and the mobility of the result (2.2.1).\n"
      "Angles are from the body x-axis (forward), counter-clockwise positive; the previous "
      "angles are taken as 0.");
  CLI::Option* wheels =
      sub->add_option("--wheels", options->wheels,
                      "wheel centres from the CoG \"x1,y1;x2,y2;...\" [m], each within 1000 m "
                      "(default: the thesis robot fl, fr, rl, rr)")
          ->type_name("X,Y;X,Y;...");
  sub->add_option("--twist", options->twist,
                  "body twist vx,vy,omega [m/s, m/s, rad/s], |vx|, |vy| <= 1000 m/s, "
                  "|omega| <= 1000 rad/s")
      ->type_name("VX,VY,OMEGA")
      ->required();
  CLI::Option* cor =
      sub->add_option("--cor", options->cor,
                      "point x,y [m] the twist is given about, within 1000 m (default: the CoG)")
          ->type_name("X,Y");
  CLI::Option* radius =
      sub->add_option("--radius", options->radius, "wheel radius [m], 0.001 ... 10 (default 0.215)")
          ->type_name("R");
  CLI::Option* steer_limit = sub->add_option("--steer-limit", options->steer_limit,
                                             "symmetric steering stop [deg] (default 135)")
                                 ->type_name("DEG");
  sub->add_flag("--json", options->json, "print JSON instead of the table");
  return [options, wheels, cor, radius, steer_limit] {
    options->wheels_given = wheels->count() > 0;
    options->cor_given = cor->count() > 0;
    options->radius_given = radius->count() > 0;
    options->steer_limit_given = steer_limit->count() > 0;
    return Run(*options);
  };
}

}  // namespace omnisteer::cli
