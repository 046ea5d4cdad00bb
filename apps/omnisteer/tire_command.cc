// `omnisteer tire`: the steady-state Magic Formula tyre (PAC2002) of a `.tir` file, evaluated
// over a sweep of slip ratio and slip angle and written as CSV (docs/tyre_model.md).
//
// Units: a bare number is in SI as the CSV is (N, rad, m/s, Pa); a value may instead carry a
// unit suffix, the ones of the scenario files among them (`--alpha 3deg`, `--gamma -1.5deg`,
// `--pressure 2.2bar`, `--fz 3kN`, `--vx 36km/h`). An unknown suffix is bad input (exit 2)
// naming the option and the units it takes.

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "apps/omnisteer/command.h"
#include "apps/omnisteer/number_argument.h"
#include "omnisteer/files/atomic_file.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"
#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/magic_formula_params.h"

namespace omnisteer::cli {

namespace {

struct TireOptions {
  std::string file;                  // the .tir property file
  std::string fz;                    // vertical load [N] (or kN)
  std::string kappa;                 // slip ratio [-]: a number or start:stop:count
  std::string alpha;                 // slip angle [rad] (or deg): a number or start:stop:count
  std::string gamma = "0";           // inclination angle [rad] (or deg)
  std::string vx;                    // wheel-centre speed [m/s] (or km/h); empty: the file's LONGVL
  std::string friction_scale = "1";  // road mu / nominal mu
  std::string pressure;              // inflation pressure [Pa] (or kPa, bar, psi); empty: INFLPRES
  std::string csv;                   // output file
  bool pure = false;                 // no combined-slip weighting (USE_MODE 3)
};

/// A list of values: one number, or `count` evenly spaced values from start to stop inclusive.
struct Sweep {
  std::vector<double> values;
};

constexpr long kMaxCount = 1000000;
constexpr std::size_t kMaxRows = 10000000;

// the units each option takes; the first is the unit of a bare number (factor 1)
constexpr UnitSuffix kLoadUnits[] = {{"N", 1.0}, {"kN", 1e3}};
constexpr UnitSuffix kNoUnits[] = {{"", 1.0}};
constexpr UnitSuffix kAngleUnits[] = {{"rad", 1.0}, {"deg", kPi / 180.0}};
constexpr UnitSuffix kSpeedUnits[] = {{"m/s", 1.0}, {"km/h", 1.0 / 3.6}};
constexpr UnitSuffix kPressureUnits[] = {
    {"Pa", 1.0}, {"kPa", 1e3}, {"bar", 1e5}, {"psi", 6894.757293168361}};

/// "a bare number is rad, or give a unit: rad, deg (e.g. 3deg)"; "" for an option without units.
std::string UnitsText(std::span<const UnitSuffix> units) {
  if (units.size() < 2) return "";
  std::string names;
  for (const UnitSuffix& u : units) names += (names.empty() ? "" : ", ") + std::string(u.suffix);
  return fmt::format("; a bare number is {}, or give a unit: {} (e.g. 3{})", units[0].suffix, names,
                     units[1].suffix);
}

/// A finite number, bare or with one of `units`, within [lo, hi] (in the unit of a bare
/// number); a problem naming `option` otherwise.
std::optional<double> ParseNumber(std::string_view option, const std::string& text, double lo,
                                  double hi, std::string_view expected,
                                  std::span<const UnitSuffix> units, Diagnostics* diagnostics) {
  const std::optional<double> value = ParseFiniteQuantity(text, units);
  if (!value || *value < lo || *value > hi) {
    diagnostics->Add(std::string(option),
                     fmt::format("found \"{}\"; expected {}{}", text, expected, UnitsText(units)));
    return std::nullopt;
  }
  return value;
}

/// `x` or `start:stop:count` (inclusive ends, count >= 1), every value within [lo, hi]; `x`,
/// start and stop bare or each with one of `units`.
std::optional<Sweep> ParseSweep(std::string_view option, const std::string& text, double lo,
                                double hi, std::string_view unit, std::span<const UnitSuffix> units,
                                Diagnostics* diagnostics) {
  const std::string expected = fmt::format(
      "a number or a range start:stop:count (inclusive ends, count an integer >= 1) "
      "with values in [{:.4g}, {:.4g}] {}{}",
      lo, hi, unit, UnitsText(units));
  std::vector<std::string_view> parts;
  std::string_view rest(text);
  while (true) {
    const std::size_t colon = rest.find(':');
    parts.push_back(rest.substr(0, colon));
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  const auto bad = [&](const std::string& what) {
    diagnostics->Add(std::string(option),
                     fmt::format("found \"{}\"{}; expected {}", text, what, expected));
    return std::nullopt;
  };
  if (parts.size() != 1 && parts.size() != 3) {
    return bad(fmt::format(" with {} colon-separated parts", parts.size()));
  }
  const std::optional<double> start = ParseFiniteQuantity(parts[0], units);
  const std::string_view with_unit = units.size() > 1 ? ", bare or with a unit below" : "";
  if (!start) {
    return bad(fmt::format(" (\"{}\" is not a finite number{})", parts[0], with_unit));
  }
  Sweep sweep;
  if (parts.size() == 1) {
    if (*start < lo || *start > hi) return bad("");
    sweep.values.push_back(*start);
    return sweep;
  }
  const std::optional<double> stop = ParseFiniteQuantity(parts[1], units);
  if (!stop) {
    return bad(fmt::format(" (stop \"{}\" is not a finite number{})", parts[1], with_unit));
  }
  const std::optional<double> count = ParseFiniteDouble(parts[2]);
  if (!count || *count < 1.0 || *count != std::floor(*count) ||
      *count > static_cast<double>(kMaxCount)) {
    return bad(fmt::format(" (count \"{}\" is not an integer in [1, {}])", parts[2], kMaxCount));
  }
  if (*start < lo || *start > hi || *stop < lo || *stop > hi) return bad(" (outside the range)");
  const long n = static_cast<long>(*count);
  for (long i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
    sweep.values.push_back(i == n - 1 && n > 1 ? *stop : *start + (*stop - *start) * t);
  }
  return sweep;
}

struct Row {
  double kappa = 0.0;
  double alpha = 0.0;
  plant::MagicFormulaOutput out;
};

/// Writes the CSV atomically (a temporary file next to `path`, then moved into place).
void WriteCsv(const std::string& path, const plant::MagicFormulaInput& base,
              const std::vector<Row>& rows) {
  std::string text = "fz,kappa,alpha,gamma,vx,fx,fy,mz\n";
  for (const Row& r : rows) {
    text +=
        fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", base.fz,
                    r.kappa, r.alpha, base.gamma, base.vx, r.out.fx, r.out.fy, r.out.mz);
  }
  WriteTextAtomically(text, path);  // OutputError (exit 4) naming the file
}

int Run(const TireOptions& options) {
  Diagnostics diagnostics;
  const std::optional<double> fz = ParseNumber(
      "--fz", options.fz, 0.0, 1e7, "a vertical load in [0, 1e7] N", kLoadUnits, &diagnostics);
  const std::optional<Sweep> kappa =
      ParseSweep("--kappa", options.kappa, -10.0, 10.0, "(slip ratio)", kNoUnits, &diagnostics);
  const std::optional<Sweep> alpha =
      ParseSweep("--alpha", options.alpha, -kPi / 2, kPi / 2, "rad (slip angle, ±90 deg)",
                 kAngleUnits, &diagnostics);
  const std::optional<double> gamma =
      ParseNumber("--gamma", options.gamma, -kPi / 2, kPi / 2,
                  "an inclination angle in [-pi/2, pi/2] rad (±90 deg)", kAngleUnits, &diagnostics);
  std::optional<double> vx;
  if (!options.vx.empty()) {
    vx = ParseNumber("--vx", options.vx, -1e3, 1e3, "a speed in [-1000, 1000] m/s", kSpeedUnits,
                     &diagnostics);
  }
  const std::optional<double> mu =
      ParseNumber("--friction-scale", options.friction_scale, 0.0, 10.0,
                  "a friction scale in [0, 10]", kNoUnits, &diagnostics);
  std::optional<double> pressure;
  if (!options.pressure.empty()) {
    pressure = ParseNumber("--pressure", options.pressure, 1e3, 1e7,
                           "an inflation pressure in [1e3, 1e7] Pa (0.01 to 100 bar)",
                           kPressureUnits, &diagnostics);
  }
  if (kappa && alpha && kappa->values.size() * alpha->values.size() > kMaxRows) {
    diagnostics.Add("--kappa", fmt::format("{} x {} rows; expected at most {} rows in total",
                                           kappa->values.size(), alpha->values.size(), kMaxRows));
  }
  diagnostics.ThrowIfAny();

  // every problem of the tyre file at once (file, line, [SECTION].KEY)
  Diagnostics warnings;
  plant::MagicFormulaParams params = plant::LoadMagicFormulaParams(options.file, &warnings);
  // unknown keys of the file: named with the nearest known one, and the run goes on
  for (const Problem& w : warnings.problems()) {
    std::fprintf(stderr, "warning: %s\n", w.ToString().c_str());
  }
  if (pressure) {
    if (!plant::HasPressureTerms(params)) {
      throw InputError("--pressure",
                       fmt::format("{} has no pressure terms (FITTYP {}, no NOMPRES); expected "
                                   "an MF 6.1 file (FITTYP 61 or 62) with NOMPRES",
                                   options.file, params.model.fittyp));
    }
    params = plant::WithInflationPressure(std::move(params), *pressure);
  }

  plant::MagicFormulaInput base;
  base.fz = *fz;
  base.gamma = *gamma;
  base.vx = vx.value_or(params.model.longvl);
  base.friction_scale = *mu;
  const plant::SlipCombination combination =
      options.pure ? plant::SlipCombination::kPure : plant::SlipCombination::kCombined;

  const plant::TyreModel tyre(params);
  std::vector<Row> rows;
  rows.reserve(kappa->values.size() * alpha->values.size());
  for (const double k : kappa->values) {
    for (const double a : alpha->values) {
      plant::MagicFormulaInput in = base;
      in.kappa = k;
      in.alpha = a;
      rows.push_back(Row{k, a, plant::EvaluateMagicFormula(tyre, in, combination)});
    }
  }
  WriteCsv(options.csv, base, rows);

  // summary: the largest |Fx| and |Fy| found and where
  const Row* peak_x = &rows.front();
  const Row* peak_y = &rows.front();
  for (const Row& r : rows) {
    if (std::abs(r.out.fx) > std::abs(peak_x->out.fx)) peak_x = &r;
    if (std::abs(r.out.fy) > std::abs(peak_y->out.fy)) peak_y = &r;
  }
  const auto mu_of = [&](double f) { return *fz > 0.0 ? std::abs(f) / *fz : 0.0; };
  std::printf(
      "tyre %s (FITTYP %d, FNOMIN %.6g N, R0 %.6g m), %s slip, Fz %.6g N, gamma %.6g rad "
      "(%.6g deg), vx %.6g m/s",
      options.file.c_str(), params.model.fittyp, params.vertical.fnomin,
      params.dimension.unloaded_radius, options.pure ? "pure" : "combined", base.fz, base.gamma,
      RadToDeg(base.gamma), base.vx);
  if (plant::HasPressureTerms(params)) {
    std::printf(", pressure %.6g Pa (%.6g bar; NOMPRES %.6g Pa)",
                params.operating.inflation_pressure, params.operating.inflation_pressure / 1e5,
                params.operating.nominal_pressure);
  }
  std::printf("\n");
  std::printf("largest |Fx|: Fx = %.6g N (|Fx|/Fz %.4f) at kappa %.6g, alpha %.6g rad (%.6g deg)\n",
              peak_x->out.fx, mu_of(peak_x->out.fx), peak_x->kappa, peak_x->alpha,
              RadToDeg(peak_x->alpha));
  std::printf("largest |Fy|: Fy = %.6g N (|Fy|/Fz %.4f) at kappa %.6g, alpha %.6g rad (%.6g deg)\n",
              peak_y->out.fy, mu_of(peak_y->out.fy), peak_y->kappa, peak_y->alpha,
              RadToDeg(peak_y->alpha));
  std::printf("%zu rows written to %s (ISO axes: Fx forward, Fy left, Mz about +z up)\n",
              rows.size(), options.csv.c_str());
  return kExitOk;
}

}  // namespace

CommandRunner RegisterTireCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "tire",
      "Evaluate the steady-state Magic Formula tyre (PAC2002 or MF 6.1) of a .tir file over slip "
      "ratio and\n"
      "slip angle and write fz,kappa,alpha,gamma,vx,fx,fy,mz as CSV (SI, radians, ISO axes).\n"
      "A bare number is SI (N, rad, m/s, Pa); a value may carry a unit instead: 3deg, 0.05rad,\n"
      "3kN, 36km/h, 2.2bar, 220kPa, 32psi, 220000Pa. The .tir file's [UNITS] are honoured.");
  auto options = std::make_shared<TireOptions>();
  sub->add_option("file", options->file, "tyre property file (.tir)")->required();
  sub->add_option("--fz", options->fz, "vertical load: N, or with a unit N, kN (3kN)")->required();
  sub->add_option("--kappa", options->kappa,
                  "slip ratio [-]: a number or start:stop:count (inclusive)")
      ->required();
  sub->add_option("--alpha", options->alpha,
                  "slip angle: a number or start:stop:count (inclusive); radians, or with a "
                  "unit rad, deg on each value (3deg, -5deg:5deg:11)")
      ->required();
  sub->add_option("--gamma", options->gamma,
                  "inclination angle: radians, or with a unit rad, deg (default 0)");
  sub->add_option("--vx", options->vx,
                  "wheel-centre speed: m/s, or with a unit m/s, km/h (default: the file's "
                  "LONGVL)");
  sub->add_option("--pressure", options->pressure,
                  "inflation pressure: Pa, or with a unit Pa, kPa, bar, psi (2.2bar; MF 6.1 "
                  "files with NOMPRES; default the file's INFLPRES)");
  sub->add_option("--friction-scale", options->friction_scale,
                  "road friction / nominal friction, scales LMUX and LMUY (default 1)");
  sub->add_flag("--pure", options->pure, "pure slip: no combined-slip weighting (USE_MODE 3)");
  sub->add_option("--csv", options->csv, "output CSV file")->required();
  return [options] { return Run(*options); };
}

}  // namespace omnisteer::cli
