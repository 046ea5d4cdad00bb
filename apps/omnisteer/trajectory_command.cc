// `omnisteer trajectory FILE.yaml [--csv OUT.csv] [--cones OUT.csv]`: builds the reference
// trajectory (matrix M, §4.3.2) of a waypoint file or of a file with a `trajectory:` section
// (waypoint forms or a manoeuvre generator, §4.4), writes it as CSV and prints the feasibility
// report for the thesis robot (a file without a vehicle; `validate` checks a scenario's own);
// `--cones` writes the ISO 3888-2 cone layout of an `iso3888_2` generator.

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "apps/omnisteer/command.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/atomic_file.h"
#include "omnisteer/io/run_description.h"
#include "omnisteer/scenario/trajectory_file.h"
#include "omnisteer/scenario/trajectory_generator_file.h"
#include "omnisteer/trajectory/feasibility.h"
#include "omnisteer/trajectory/reference_builder.h"
#include "omnisteer/trajectory/speed_profile.h"

namespace omnisteer::cli {

namespace {

// writes `out` next to `path` and renames it into place, so that a failed run neither leaves
// half a file nor destroys an existing one; `option` names the command-line option in messages
void WriteFile(const std::string& out, const std::string& path, const std::string& option) {
  try {
    WriteTextAtomically(out, path);
  } catch (const OutputError& e) {
    throw OutputError(e.path(), option + ": " + e.what());
  }
}

void WriteCsv(const ReferenceTable& table, const std::string& path) {
  WriteFile(io::ReferenceTableCsv(table), path, "--csv");
}

void WriteCones(const Iso3888Track& track, const std::string& path) {
  std::string out = "x,y\n";
  for (const Cone& c : track.cones) fmt::format_to(std::back_inserter(out), "{},{}\n", c.x, c.y);
  WriteFile(out, path, "--cones");
}

}  // namespace

CommandRunner RegisterTrajectoryCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "trajectory",
      "Build the reference trajectory (matrix M) of a waypoint file or of a file with a "
      "`trajectory:` section (waypoints or a generator: corner, clothoid_half_circle, s_curve, "
      "iso3888_2, straight, acceleration_braking, mu_split_braking), check its feasibility and "
      "optionally write it as CSV (x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point).");
  auto file = std::make_shared<std::string>();
  auto csv = std::make_shared<std::string>();
  sub->add_option("file", *file, "waypoint file or file with a trajectory: section (YAML)")
      ->required();
  sub->add_option("--csv", *csv, "write the table to this CSV file");
  auto cones = std::make_shared<std::string>();
  sub->add_option("--cones", *cones,
                  "write the cone layout (x,y) of an iso3888_2 generator to this CSV file");
  auto mode = std::make_shared<std::string>();
  sub->add_option("--mode", *mode,
                  "body angle: 'waypoints' (beta per point, the file's default), 'car' (beta = 0) "
                  "or 'robot' (body yaw constant); overrides the file's `mode`")
      ->check(CLI::IsMember({"waypoints", "car", "robot"}));
  auto fastest = std::make_shared<bool>(false);
  sub->add_flag("--fastest", *fastest,
                "drive the path at the fastest speeds the vehicle allows (the points' v become "
                "caps; the start speed and the goal's are kept): trajectory.speed_profile: fastest");
  auto profile_csv = std::make_shared<std::string>();
  sub->add_option("--profile", *profile_csv,
                  "with --fastest: write the speed profile (s,v,v_given,v_max,a,t,limit) to this "
                  "CSV file");
  return [file, csv, cones, mode, fastest, profile_csv]() -> int {
    YamlReader reader = YamlReader::FromFile(*file);
    TrajectorySection section;
    if (HasTrajectorySection(reader)) {
      section = ReadTrajectorySection(reader);
    } else {
      section.spec = ReadTrajectory(reader);
    }
    if (!cones->empty() && !section.iso3888_track) {
      throw InputError("--cones",
                       "the trajectory of '" + *file +
                           "' has no cone layout (expected trajectory: {generator: iso3888_2})");
    }
    TrajectorySpec& spec = section.spec;
    if (*mode == "car") spec.body_mode = BodyMode::kCar;
    if (*mode == "robot") spec.body_mode = BodyMode::kRobot;
    if (*mode == "waypoints") spec.body_mode = BodyMode::kWaypoints;
    if (*fastest) spec.speed_profile = SpeedProfileKind::kFastest;
    if (!profile_csv->empty() && spec.speed_profile != SpeedProfileKind::kFastest) {
      throw InputError("--profile",
                       "found no fastest speed profile to write, expected --fastest or "
                       "trajectory.speed_profile: fastest in '" + *file + "'");
    }
    FeasibilityOptions options;
    options.lateral_acceleration_limit = spec.lateral_acceleration_limit_g * kGravity;
    SpeedProfile profile;
    double given_duration = 0.0;
    ReferenceTable table;
    if (spec.speed_profile == SpeedProfileKind::kFastest) {
      SpeedProfileOptions profile_options;
      profile_options.limits = options;
      profile_options.reserve = spec.speed_profile_reserve;
      profile = FastestSpeedProfile(spec, profile_options);
      table = BuildReference(spec, profile);
      given_duration = BuildReference(spec).duration();
    } else {
      table = BuildReference(spec);
    }
    const FeasibilityReport report = CheckFeasibility(table, options);
    if (!csv->empty()) WriteCsv(table, *csv);
    if (!profile_csv->empty()) WriteFile(io::SpeedProfileCsv(profile), *profile_csv, "--profile");
    if (!cones->empty()) WriteCones(*section.iso3888_track, *cones);
    fmt::print("{}: {} user points, {} rows, length {:.3f} m, duration {:.3f} s\n", *file,
               table.user_point_count(), table.size(), table.length(), table.duration());
    if (!section.generator.empty()) fmt::print("generator: {}\n", section.generator);
    if (!profile.samples.empty()) {
      // the share of the path each limit sets the speed on
      std::array<double, 8> length{};
      for (std::size_t k = 0; k + 1 < profile.samples.size(); ++k) {
        length[static_cast<std::size_t>(profile.samples[k].limit)] +=
            profile.samples[k + 1].s - profile.samples[k].s;
      }
      std::string shares;
      for (std::size_t i = 0; i < length.size(); ++i) {
        if (length[i] <= 0.0) continue;
        shares += fmt::format("{}{} {:.0f} %", shares.empty() ? "" : ", ",
                              SpeedLimitName(static_cast<SpeedLimit>(i)),
                              100.0 * length[i] / table.length());
      }
      fmt::print(
          "fastest speed profile: {:.3f} s (the given speeds: {:.3f} s, {:+.1f} %); the speed is "
          "set by: {}\n",
          profile.duration(), given_duration,
          100.0 * (profile.duration() - given_duration) / given_duration, shares);
    }
    if (section.iso3888_track) {
      const Iso3888Track& t = *section.iso3888_track;
      fmt::print(
          "ISO 3888-2 lanes: widths {:.4f} / {:.4f} / {:.4f} m, centres y = {:.4f} / {:.4f} "
          "/ {:.4f} m, {} cones\n",
          t.lane_width[0], t.lane_width[1], t.lane_width[2], t.lane_centre_y[0], t.lane_centre_y[1],
          t.lane_centre_y[2], t.cones.size());
    }
    fmt::print(
        "vehicle: the thesis robot (top speed {:.3f} m/s; `omnisteer validate` checks a "
        "scenario's own vehicle)\n",
        options.vehicle.max_wheel_speed * options.vehicle.wheel_radius);
    fmt::print("{}", report.ToString());
    return report.feasible() ? kExitOk : kExitLimitExceeded;
  };
}

}  // namespace omnisteer::cli
