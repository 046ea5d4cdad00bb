#include "omnisteer/plant/tyre/magic_formula_params.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"

namespace omnisteer::plant {

namespace {

/// What a value must satisfy.
enum class Rule { kAny, kPositive, kNonNegative, kNegative };
enum class Need { kRequired, kOptional };

/// The dimension of a key's value: the powers of the five quantities of a [UNITS] section.
/// The SI value is the file's times the product of each unit's SI value to its power.
struct Dim {
  int length = 0;
  int force = 0;
  int angle = 0;
  int mass = 0;
  int time = 0;
};

constexpr Dim kNumber{};             // a number of the fit (most P, Q, R, S, L keys)
constexpr Dim kLength{.length = 1};  // UNLOADED_RADIUS, WIDTH
constexpr Dim kForce{.force = 1};    // FNOMIN, FZMAX
constexpr Dim kForcePerLength{.length = -1, .force = 1};      // VERTICAL_STIFFNESS
constexpr Dim kDamping{.length = -1, .force = 1, .time = 1};  // VERTICAL_DAMPING
constexpr Dim kPressure{.length = -2, .force = 1};            // INFLPRES, NOMPRES
constexpr Dim kSpeed{.length = 1, .time = -1};                // LONGVL, VXLOW
constexpr Dim kMass{.mass = 1};                               // MBELT
constexpr Dim kAngle{.angle = 1};             // ALPMIN, a shift of α (PHY1, QHZ1, RHX1)
constexpr Dim kPerAngle{.angle = -1};         // a factor of α or γ (PKY1, QBZ1, PKY3)
constexpr Dim kPerAngleSquared{.angle = -2};  // a factor of γ² (PDY3, QDZ4)
constexpr Dim kPerAngleCubed{.angle = -3};    // RBX3: γ² in a factor of α
constexpr Dim kLengthPerAngle{.length = 1, .angle = -1};  // QTZ1 (gyroscopic couple)

/// The values an engineer accepts for a key, in SI units, from a small robot wheel to a
/// mining-truck tyre; a value outside is a file in other units than its [UNITS] says, or a
/// typing error.
struct Plausible {
  double lo;
  double hi;
  std::string_view note;  // what the range covers
};

constexpr Plausible kRadiusRange{0.02, 2.5, "a 4 cm robot wheel to a mining-truck tyre"};
constexpr Plausible kRimRadiusRange{0.0, 2.5, "0 when absent, at most a mining-truck rim"};
constexpr Plausible kWidthRange{0.005, 1.5, "a 5 mm robot wheel to a mining-truck tyre"};
constexpr Plausible kRimWidthRange{0.0, 1.5, "0 when absent, at most a mining-truck rim"};
constexpr Plausible kAspectRatioRange{0.0, 1.5, "a ratio: 80 % is written 0.8; 0 when unknown"};
constexpr Plausible kLoadRange{1.0, 1.0e6, "a 0.1 kg robot wheel to a mining-truck tyre"};
constexpr Plausible kStiffnessRange{1.0e3, 1.0e8, "a soft robot wheel to a solid industrial tyre"};
constexpr Plausible kDampingRange{0.0, 1.0e6, "0 to ten times a truck tyre's"};
constexpr Plausible kPressureRange{1.0e4, 5.0e6, "0.1 to 50 bar"};
constexpr Plausible kSpeedRange{1.0e-3, 150.0, "1 mm/s to 540 km/h"};
constexpr Plausible kAngleRange{-3.2, 3.2,
                                "at most half a turn; a file in degrees says ANGLE = 'degree'"};
constexpr Plausible kBeltMassRange{0.0, 1000.0, "0 to a mining-truck tyre's belt"};

/// One numeric key: where it lives, whether it must be there, where it goes, its dimension
/// and, for the keys a wrong unit makes absurd, the values an engineer accepts.
struct KeySpec {
  std::string_view section;
  std::string_view key;
  Need need;
  Rule rule;
  double& (*field)(MagicFormulaParams&);
  Dim dim = kNumber;
  const Plausible* plausible = nullptr;
};

using P = MagicFormulaParams;

// clang-format off
constexpr KeySpec kKeys[] = {
    {"MODEL", "VXLOW", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.model.vxlow; }, kSpeed, &kSpeedRange},
    {"MODEL", "LONGVL", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.model.longvl; }, kSpeed, &kSpeedRange},

    {"OPERATING_CONDITIONS", "INFLPRES", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.operating.inflation_pressure; }, kPressure, &kPressureRange},
    {"OPERATING_CONDITIONS", "NOMPRES", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.operating.nominal_pressure; }, kPressure, &kPressureRange},

    {"DIMENSION", "UNLOADED_RADIUS", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.dimension.unloaded_radius; }, kLength, &kRadiusRange},
    {"DIMENSION", "WIDTH", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.dimension.width; }, kLength, &kWidthRange},
    {"DIMENSION", "ASPECT_RATIO", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.dimension.aspect_ratio; }, kNumber, &kAspectRatioRange},
    {"DIMENSION", "RIM_RADIUS", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.dimension.rim_radius; }, kLength, &kRimRadiusRange},
    {"DIMENSION", "RIM_WIDTH", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.dimension.rim_width; }, kLength, &kRimWidthRange},

    {"VERTICAL", "FNOMIN", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.vertical.fnomin; }, kForce, &kLoadRange},
    {"VERTICAL", "VERTICAL_STIFFNESS", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.vertical.vertical_stiffness; }, kForcePerLength, &kStiffnessRange},
    {"VERTICAL", "VERTICAL_DAMPING", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.vertical.vertical_damping; }, kDamping, &kDampingRange},
    {"VERTICAL", "BREFF", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.vertical.breff; }},
    {"VERTICAL", "DREFF", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.vertical.dreff; }},
    {"VERTICAL", "FREFF", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.vertical.freff; }},
    {"VERTICAL", "PFZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.vertical.pfz1; }},

    {"LONG_SLIP_RANGE", "KPUMIN", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.kpumin; }},
    {"LONG_SLIP_RANGE", "KPUMAX", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.kpumax; }},
    {"SLIP_ANGLE_RANGE", "ALPMIN", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.alpmin; }, kAngle, &kAngleRange},
    {"SLIP_ANGLE_RANGE", "ALPMAX", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.alpmax; }, kAngle, &kAngleRange},
    {"INCLINATION_ANGLE_RANGE", "CAMMIN", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.cammin; }, kAngle, &kAngleRange},
    {"INCLINATION_ANGLE_RANGE", "CAMMAX", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.cammax; }, kAngle, &kAngleRange},
    {"VERTICAL_FORCE_RANGE", "FZMIN", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.ranges.fzmin; }, kForce},
    {"VERTICAL_FORCE_RANGE", "FZMAX", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.ranges.fzmax; }, kForce},

    {"SCALING_COEFFICIENTS", "LFZO", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.scaling.lfzo; }},
    {"SCALING_COEFFICIENTS", "LCX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lcx; }},
    {"SCALING_COEFFICIENTS", "LMUX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lmux; }},
    {"SCALING_COEFFICIENTS", "LEX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lex; }},
    {"SCALING_COEFFICIENTS", "LKX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lkx; }},
    {"SCALING_COEFFICIENTS", "LHX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lhx; }},
    {"SCALING_COEFFICIENTS", "LVX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lvx; }},
    {"SCALING_COEFFICIENTS", "LGAX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lgax; }},
    {"SCALING_COEFFICIENTS", "LCY", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lcy; }},
    {"SCALING_COEFFICIENTS", "LMUY", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lmuy; }},
    {"SCALING_COEFFICIENTS", "LEY", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.ley; }},
    {"SCALING_COEFFICIENTS", "LKY", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lky; }},
    {"SCALING_COEFFICIENTS", "LHY", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lhy; }},
    {"SCALING_COEFFICIENTS", "LVY", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lvy; }},
    {"SCALING_COEFFICIENTS", "LGAY", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lgay; }},
    {"SCALING_COEFFICIENTS", "LTR", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.ltr; }},
    {"SCALING_COEFFICIENTS", "LRES", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lres; }},
    {"SCALING_COEFFICIENTS", "LGAZ", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lgaz; }},
    {"SCALING_COEFFICIENTS", "LXAL", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lxal; }},
    {"SCALING_COEFFICIENTS", "LYKA", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lyka; }},
    {"SCALING_COEFFICIENTS", "LVYKA", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lvyka; }},
    {"SCALING_COEFFICIENTS", "LS", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.ls; }},
    {"SCALING_COEFFICIENTS", "LSGKP", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lsgkp; }},
    {"SCALING_COEFFICIENTS", "LSGAL", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lsgal; }},
    {"SCALING_COEFFICIENTS", "LGYR", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lgyr; }},
    {"SCALING_COEFFICIENTS", "LMX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lmx; }},
    {"SCALING_COEFFICIENTS", "LVMX", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lvmx; }},
    {"SCALING_COEFFICIENTS", "LMY", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lmy; }},
    {"SCALING_COEFFICIENTS", "LKYC", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lkyc; }},
    {"SCALING_COEFFICIENTS", "LKZC", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.scaling.lkzc; }},

    {"LONGITUDINAL_COEFFICIENTS", "PCX1", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.longitudinal.pcx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "PDX1", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.longitudinal.pdx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "PDX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pdx2; }},
    {"LONGITUDINAL_COEFFICIENTS", "PDX3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pdx3; }, kPerAngleSquared},
    {"LONGITUDINAL_COEFFICIENTS", "PEX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pex1; }},
    {"LONGITUDINAL_COEFFICIENTS", "PEX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pex2; }},
    {"LONGITUDINAL_COEFFICIENTS", "PEX3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pex3; }},
    {"LONGITUDINAL_COEFFICIENTS", "PEX4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pex4; }},
    {"LONGITUDINAL_COEFFICIENTS", "PKX1", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.longitudinal.pkx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "PKX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pkx2; }},
    {"LONGITUDINAL_COEFFICIENTS", "PKX3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pkx3; }},
    {"LONGITUDINAL_COEFFICIENTS", "PHX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.phx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "PHX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.phx2; }},
    {"LONGITUDINAL_COEFFICIENTS", "PVX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pvx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "PVX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pvx2; }},
    {"LONGITUDINAL_COEFFICIENTS", "RBX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rbx1; }, kPerAngle},
    {"LONGITUDINAL_COEFFICIENTS", "RBX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rbx2; }},
    {"LONGITUDINAL_COEFFICIENTS", "RCX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rcx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "REX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rex1; }},
    {"LONGITUDINAL_COEFFICIENTS", "REX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rex2; }},
    {"LONGITUDINAL_COEFFICIENTS", "RHX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rhx1; }, kAngle},
    {"LONGITUDINAL_COEFFICIENTS", "RBX3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rbx3; }, kPerAngleCubed},
    {"LONGITUDINAL_COEFFICIENTS", "PTX1", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.longitudinal.ptx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "PTX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.ptx2; }},
    {"LONGITUDINAL_COEFFICIENTS", "PTX3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.ptx3; }},
    {"LONGITUDINAL_COEFFICIENTS", "PPX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.ppx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "PPX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.ppx2; }},
    {"LONGITUDINAL_COEFFICIENTS", "PPX3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.ppx3; }},
    {"LONGITUDINAL_COEFFICIENTS", "PPX4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.ppx4; }},

    {"LATERAL_COEFFICIENTS", "PCY1", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.lateral.pcy1; }},
    {"LATERAL_COEFFICIENTS", "PDY1", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.lateral.pdy1; }},
    {"LATERAL_COEFFICIENTS", "PDY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pdy2; }},
    {"LATERAL_COEFFICIENTS", "PDY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pdy3; }, kPerAngleSquared},
    {"LATERAL_COEFFICIENTS", "PEY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey1; }},
    {"LATERAL_COEFFICIENTS", "PEY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey2; }},
    {"LATERAL_COEFFICIENTS", "PEY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey3; }},
    {"LATERAL_COEFFICIENTS", "PEY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey4; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "PKY1", Need::kRequired, Rule::kNegative, [](P& p) -> double& { return p.lateral.pky1; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "PKY2", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.lateral.pky2; }},
    {"LATERAL_COEFFICIENTS", "PKY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pky3; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "PKY4", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.lateral.pky4; }},
    {"LATERAL_COEFFICIENTS", "PKY5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pky5; }, kPerAngleSquared},
    {"LATERAL_COEFFICIENTS", "PKY6", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pky6; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "PKY7", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pky7; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "PEY5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey5; }, kPerAngleSquared},
    {"LATERAL_COEFFICIENTS", "PHY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.phy1; }, kAngle},
    {"LATERAL_COEFFICIENTS", "PHY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.phy2; }, kAngle},
    {"LATERAL_COEFFICIENTS", "PHY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.phy3; }},
    {"LATERAL_COEFFICIENTS", "PVY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pvy1; }},
    {"LATERAL_COEFFICIENTS", "PVY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pvy2; }},
    {"LATERAL_COEFFICIENTS", "PVY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pvy3; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "PVY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pvy4; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "RBY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rby1; }},
    {"LATERAL_COEFFICIENTS", "RBY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rby2; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "RBY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rby3; }, kAngle},
    {"LATERAL_COEFFICIENTS", "RCY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rcy1; }},
    {"LATERAL_COEFFICIENTS", "REY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rey1; }},
    {"LATERAL_COEFFICIENTS", "REY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rey2; }},
    {"LATERAL_COEFFICIENTS", "RHY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rhy1; }},
    {"LATERAL_COEFFICIENTS", "RHY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rhy2; }},
    {"LATERAL_COEFFICIENTS", "RVY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy1; }},
    {"LATERAL_COEFFICIENTS", "RVY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy2; }},
    {"LATERAL_COEFFICIENTS", "RVY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy3; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "RVY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy4; }, kPerAngle},
    {"LATERAL_COEFFICIENTS", "RVY5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy5; }},
    {"LATERAL_COEFFICIENTS", "RVY6", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy6; }},
    {"LATERAL_COEFFICIENTS", "PTY1", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.lateral.pty1; }},
    {"LATERAL_COEFFICIENTS", "PTY2", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.lateral.pty2; }},
    {"LATERAL_COEFFICIENTS", "RBY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rby4; }, kPerAngleSquared},
    {"LATERAL_COEFFICIENTS", "PPY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy1; }},
    {"LATERAL_COEFFICIENTS", "PPY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy2; }},
    {"LATERAL_COEFFICIENTS", "PPY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy3; }},
    {"LATERAL_COEFFICIENTS", "PPY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy4; }},
    {"LATERAL_COEFFICIENTS", "PPY5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy5; }},

    {"ROLLING_COEFFICIENTS", "QSY1", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.rolling.qsy1; }},
    {"ROLLING_COEFFICIENTS", "QSY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.rolling.qsy2; }},
    {"ROLLING_COEFFICIENTS", "QSY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.rolling.qsy3; }},
    {"ROLLING_COEFFICIENTS", "QSY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.rolling.qsy4; }},

    {"ALIGNING_COEFFICIENTS", "QBZ1", Need::kRequired, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz1; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QBZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz2; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QBZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz3; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QBZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz4; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QBZ5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz5; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QBZ6", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz6; }, kPerAngleSquared},
    {"ALIGNING_COEFFICIENTS", "QBZ9", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz9; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QBZ10", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz10; }},
    {"ALIGNING_COEFFICIENTS", "QCZ1", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.aligning.qcz1; }},
    {"ALIGNING_COEFFICIENTS", "QDZ1", Need::kRequired, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz1; }},
    {"ALIGNING_COEFFICIENTS", "QDZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz2; }},
    {"ALIGNING_COEFFICIENTS", "QDZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz3; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QDZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz4; }, kPerAngleSquared},
    {"ALIGNING_COEFFICIENTS", "QDZ6", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz6; }},
    {"ALIGNING_COEFFICIENTS", "QDZ7", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz7; }},
    {"ALIGNING_COEFFICIENTS", "QDZ8", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz8; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QDZ9", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz9; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QDZ10", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz10; }, kPerAngleSquared},
    {"ALIGNING_COEFFICIENTS", "QDZ11", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz11; }, kPerAngleSquared},
    {"ALIGNING_COEFFICIENTS", "QEZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez1; }},
    {"ALIGNING_COEFFICIENTS", "QEZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez2; }},
    {"ALIGNING_COEFFICIENTS", "QEZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez3; }},
    {"ALIGNING_COEFFICIENTS", "QEZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez4; }},
    {"ALIGNING_COEFFICIENTS", "QEZ5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez5; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QHZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qhz1; }, kAngle},
    {"ALIGNING_COEFFICIENTS", "QHZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qhz2; }, kAngle},
    {"ALIGNING_COEFFICIENTS", "QHZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qhz3; }},
    {"ALIGNING_COEFFICIENTS", "QHZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qhz4; }},
    {"ALIGNING_COEFFICIENTS", "SSZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ssz1; }},
    {"ALIGNING_COEFFICIENTS", "SSZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ssz2; }},
    {"ALIGNING_COEFFICIENTS", "SSZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ssz3; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "SSZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ssz4; }, kPerAngle},
    {"ALIGNING_COEFFICIENTS", "QTZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qtz1; }, kLengthPerAngle},
    {"ALIGNING_COEFFICIENTS", "MBELT", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.aligning.mbelt; }, kMass, &kBeltMassRange},
    {"ALIGNING_COEFFICIENTS", "PPZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ppz1; }},
    {"ALIGNING_COEFFICIENTS", "PPZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ppz2; }},
};
// clang-format on

/// Sections without which the model cannot be evaluated.
constexpr std::string_view kRequiredSections[] = {
    "MODEL",
    "DIMENSION",
    "VERTICAL",
    "SCALING_COEFFICIENTS",
    "LONGITUDINAL_COEFFICIENTS",
    "LATERAL_COEFFICIENTS",
    "ALIGNING_COEFFICIENTS",
};

std::string KeyPath(std::string_view section, std::string_view key) {
  return "[" + std::string(section) + "]." + std::string(key);
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

/// The edit distance (insertions, deletions, substitutions) of `a` and `b`, ignoring case.
std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::toupper(static_cast<unsigned char>(a[i - 1])) ==
                        std::toupper(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The keys the reader interprets outside the table above.
constexpr std::pair<std::string_view, std::string_view> kSpecialKeys[] = {
    {"MODEL", "FITTYP"},   {"MODEL", "PROPERTY_FILE_FORMAT"},
    {"MODEL", "USE_MODE"}, {"MODEL", "TYRESIDE"},
    {"UNITS", "LENGTH"},   {"UNITS", "FORCE"},
    {"UNITS", "ANGLE"},    {"UNITS", "MASS"},
    {"UNITS", "TIME"},
};

/// Keys that real files carry in the sections the reader checks and that this model does not
/// use (Adams solver switches, the MF 6.2 vertical and rolling-resistance extensions, the
/// Magic Formula's Mx and parking-moment scaling): known, read by nobody, never a warning.
constexpr std::pair<std::string_view, std::string_view> kUnusedKeys[] = {
    {"MODEL", "ROAD_INCREMENT"},
    {"MODEL", "ROAD_DIRECTION"},
    {"MODEL", "USER_SUB_ID"},
    {"MODEL", "N_TIRE_STATES"},
    {"MODEL", "HMAX_LOCAL"},
    {"MODEL", "TIME_SWITCH_INTEG"},
    {"MODEL", "CONTACT_MODEL"},
    {"MODEL", "FE_METHOD"},
    {"MODEL", "MFSAFE1"},
    {"MODEL", "MFSAFE2"},
    {"MODEL", "MFSAFE3"},
    {"MODEL", "FUNCTION_NAME"},
    {"MODEL", "SWITCH_INTEG"},
    {"VERTICAL", "MC_CONTOUR_A"},
    {"VERTICAL", "MC_CONTOUR_B"},
    {"VERTICAL", "Q_RE0"},
    {"VERTICAL", "Q_V1"},
    {"VERTICAL", "Q_V2"},
    {"VERTICAL", "Q_FZ1"},
    {"VERTICAL", "Q_FZ2"},
    {"VERTICAL", "Q_FZ3"},
    {"VERTICAL", "Q_FCX"},
    {"VERTICAL", "Q_FCY"},
    {"VERTICAL", "Q_FCY2"},
    {"VERTICAL", "Q_CAM"},
    {"VERTICAL", "Q_CAM1"},
    {"VERTICAL", "Q_CAM2"},
    {"VERTICAL", "Q_CAM3"},
    {"VERTICAL", "Q_FYS1"},
    {"VERTICAL", "Q_FYS2"},
    {"VERTICAL", "Q_FYS3"},
    {"VERTICAL", "BOTTOM_OFFST"},
    {"VERTICAL", "BOTTOM_STIFF"},
    {"SCALING_COEFFICIENTS", "LMP"},
    {"SCALING_COEFFICIENTS", "LMUV"},
    {"SCALING_COEFFICIENTS", "LCZ"},
    {"ROLLING_COEFFICIENTS", "QSY5"},
    {"ROLLING_COEFFICIENTS", "QSY6"},
    {"ROLLING_COEFFICIENTS", "QSY7"},
    {"ROLLING_COEFFICIENTS", "QSY8"},
};

/// Sections the reader does not interpret, whose keys and rows are free (headers, tables,
/// the MF 6.2 / MF-Swift data of other models): known, never a warning.
constexpr std::string_view kFreeSections[] = {
    "MDI_HEADER",
    "SHAPE",
    "OVERTURNING_COEFFICIENTS",
    "TURNSLIP_COEFFICIENTS",
    "INERTIA",
    "STRUCTURAL",
    "CONTACT_PATCH",
    "INFLATION_PRESSURE_RANGE",
    "DEFLECTION_LOAD_CURVE",
    "BOTTOMING_CURVE",
    "LOADED_RADIUS_CURVE",
    "TYRE_CARCASS",
};

/// Sections without which nothing is read but which are optional.
constexpr std::string_view kOptionalSections[] = {
    "UNITS",
    "OPERATING_CONDITIONS",
    "LONG_SLIP_RANGE",
    "SLIP_ANGLE_RANGE",
    "INCLINATION_ANGLE_RANGE",
    "VERTICAL_FORCE_RANGE",
    "ROLLING_COEFFICIENTS",
};

/// A unit name of a [UNITS] section and its value in SI units.
struct UnitName {
  std::string_view name;
  double si;
};

// the Adams/TNO names (Adams Tire, "Units Supported in Tire Property Files") with their
// spelled-out, plural and usual short forms
constexpr UnitName kLengthUnits[] = {
    {"meter", 1.0},
    {"meters", 1.0},
    {"metre", 1.0},
    {"metres", 1.0},
    {"m", 1.0},
    {"millimeter", 1e-3},
    {"millimeters", 1e-3},
    {"millimetre", 1e-3},
    {"millimetres", 1e-3},
    {"mm", 1e-3},
    {"centimeter", 1e-2},
    {"centimeters", 1e-2},
    {"centimetre", 1e-2},
    {"centimetres", 1e-2},
    {"cm", 1e-2},
    {"kilometer", 1e3},
    {"kilometers", 1e3},
    {"kilometre", 1e3},
    {"kilometres", 1e3},
    {"km", 1e3},
    {"inch", 0.0254},
    {"inches", 0.0254},
    {"in", 0.0254},
    {"foot", 0.3048},
    {"feet", 0.3048},
    {"ft", 0.3048},
    {"mile", 1609.344},
    {"miles", 1609.344},
};
constexpr UnitName kForceUnits[] = {
    {"newton", 1.0},
    {"newtons", 1.0},
    {"n", 1.0},
    {"kilonewton", 1e3},
    {"kilonewtons", 1e3},
    {"kilo_newton", 1e3},
    {"knewton", 1e3},
    {"kn", 1e3},
    {"millinewton", 1e-3},
    {"pound_force", 4.4482216152605},
    {"lbf", 4.4482216152605},
    {"kpound_force", 4448.2216152605},
    {"kip", 4448.2216152605},
    {"kg_force", 9.80665},
    {"kilogram_force", 9.80665},
    {"kgf", 9.80665},
    {"ounce_force", 0.27801385095378125},
    {"dyne", 1e-5},
};
constexpr UnitName kAngleUnits[] = {
    {"radian", 1.0},         {"radians", 1.0},         {"rad", 1.0},
    {"degree", kPi / 180.0}, {"degrees", kPi / 180.0}, {"deg", kPi / 180.0},
};
constexpr UnitName kMassUnits[] = {
    {"kg", 1.0},
    {"kilogram", 1.0},
    {"kilograms", 1.0},
    {"gram", 1e-3},
    {"grams", 1e-3},
    {"g", 1e-3},
    {"tonne", 1e3},
    {"megagram", 1e3},
    {"pound_mass", 0.45359237},
    {"lbm", 0.45359237},
    {"kpound_mass", 453.59237},
    {"slug", 14.593902937206364},  // lbf·s²/ft
    {"ounce_mass", 0.028349523125},
};
constexpr UnitName kTimeUnits[] = {
    {"second", 1.0},       {"seconds", 1.0},       {"sec", 1.0},    {"s", 1.0},
    {"millisecond", 1e-3}, {"milliseconds", 1e-3}, {"milli", 1e-3}, {"ms", 1e-3},
    {"minute", 60.0},      {"minutes", 60.0},      {"min", 60.0},   {"hour", 3600.0},
    {"hours", 3600.0},     {"h", 3600.0},
};

std::span<const UnitName> UnitsOf(std::string_view quantity) {
  if (EqualsIgnoreCase(quantity, "LENGTH")) return kLengthUnits;
  if (EqualsIgnoreCase(quantity, "FORCE")) return kForceUnits;
  if (EqualsIgnoreCase(quantity, "ANGLE")) return kAngleUnits;
  if (EqualsIgnoreCase(quantity, "MASS")) return kMassUnits;
  if (EqualsIgnoreCase(quantity, "TIME")) return kTimeUnits;
  return {};
}

/// The SI value of each [UNITS] quantity of one file, with the names as written (for messages).
struct FileUnits {
  double length = 1.0;
  double force = 1.0;
  double angle = 1.0;
  double mass = 1.0;
  double time = 1.0;
  bool present = false;  // the file has a [UNITS] section
  std::string length_name = "meter";
  std::string force_name = "newton";
  std::string angle_name = "radian";
  std::string mass_name = "kg";
  std::string time_name = "second";
};

/// base^power by multiplications (exact for base 1: an SI file's numbers stay the file's).
double PowerOf(double base, int power) {
  double result = 1.0;
  for (int i = 0; i < power; ++i) result *= base;
  for (int i = 0; i > power; --i) result /= base;
  return result;
}

/// The SI value of one file unit of `dim`.
double ScaleOf(const FileUnits& u, Dim dim) {
  return PowerOf(u.length, dim.length) * PowerOf(u.force, dim.force) * PowerOf(u.angle, dim.angle) *
         PowerOf(u.mass, dim.mass) * PowerOf(u.time, dim.time);
}

/// "LENGTH = 'mm', FORCE = 'kN'": the [UNITS] entries `dim` depends on, for a message.
std::string UnitsText(const FileUnits& u, Dim dim) {
  std::string text;
  const auto add = [&](int power, std::string_view quantity, const std::string& name) {
    if (power == 0) return;
    text += (text.empty() ? "" : ", ") + std::string(quantity) + " = '" + name + "'";
  };
  add(dim.length, "LENGTH", u.length_name);
  add(dim.force, "FORCE", u.force_name);
  add(dim.angle, "ANGLE", u.angle_name);
  add(dim.mass, "MASS", u.mass_name);
  add(dim.time, "TIME", u.time_name);
  return u.present ? "[UNITS] " + text : "no [UNITS] section: SI, " + text;
}

/// Reads the [UNITS] section; a unit it does not know is a problem naming the ones it knows.
FileUnits ReadUnits(const TirFile& tir, Diagnostics& d) {
  FileUnits u;
  const TirSection* section = tir.FindSection("UNITS");
  if (section == nullptr) return u;
  u.present = true;
  const auto read = [&](std::string_view quantity, double* si, std::string* name) {
    const TirEntry* e = tir.Find("UNITS", quantity);
    if (e == nullptr) return;  // SI
    const std::optional<double> factor = TirUnitFactor(quantity, e->value);
    if (!factor) {
      d.Add(Problem{tir.file(), e->line, 0, KeyPath(section->name, e->key),
                    "unknown " + Lower(quantity) + " unit '" + e->value + "', expected one of " +
                        TirUnitNames(quantity)});
      return;
    }
    *si = *factor;
    *name = e->value;
  };
  read("LENGTH", &u.length, &u.length_name);
  read("FORCE", &u.force, &u.force_name);
  read("ANGLE", &u.angle, &u.angle_name);
  read("MASS", &u.mass, &u.mass_name);
  read("TIME", &u.time, &u.time_name);
  return u;
}

std::string RuleText(Rule rule) {
  switch (rule) {
    case Rule::kPositive:
      return "a number > 0";
    case Rule::kNonNegative:
      return "a number >= 0";
    case Rule::kNegative:
      return "a number < 0";
    case Rule::kAny:
      break;
  }
  return "a number";
}

bool Satisfies(double v, Rule rule) {
  switch (rule) {
    case Rule::kPositive:
      return v > 0.0;
    case Rule::kNonNegative:
      return v >= 0.0;
    case Rule::kNegative:
      return v < 0.0;
    case Rule::kAny:
      break;
  }
  return true;
}

/// Reads FITTYP or, without it, PROPERTY_FILE_FORMAT.
void ReadModelKind(const TirFile& tir, MagicFormulaParams& p, Diagnostics& d) {
  const TirSection* model = tir.FindSection("MODEL");
  if (model == nullptr) return;  // reported as a missing section
  if (const TirEntry* e = tir.Find("MODEL", "FITTYP")) {
    const std::optional<double> v = TirFile::ParseNumber(e->value);
    // compared as a double before any conversion: 1e60 does not fit an int
    const bool known = v && (*v == 6.0 || *v == 21.0 || *v == 61.0 || *v == 62.0);
    const int code = known ? static_cast<int>(*v) : -1;
    if (!known) {
      d.Add(Problem{tir.file(), e->line, 0, KeyPath(model->name, e->key),
                    "unknown FITTYP `" + e->value +
                        "`, expected 6 or 21 (PAC2002 / MF 5.2) or 61 or 62 (MF 6.1)"});
    } else {
      p.model.fittyp = code;
    }
  } else if (const TirEntry* f = tir.Find("MODEL", "PROPERTY_FILE_FORMAT")) {
    if (EqualsIgnoreCase(f->value, "PAC2002") || EqualsIgnoreCase(f->value, "MF_05")) {
      p.model.fittyp = 6;
    } else if (EqualsIgnoreCase(f->value, "MF_61") || EqualsIgnoreCase(f->value, "MF_62")) {
      p.model.fittyp = 61;
    } else {
      d.Add(Problem{tir.file(), f->line, 0, KeyPath(model->name, f->key),
                    "unknown PROPERTY_FILE_FORMAT `" + f->value +
                        "`, expected 'PAC2002' or 'MF_05' (or FITTYP = 6, 21, 61, 62)"});
    }
  } else {
    d.Add(Problem{tir.file(), model->line, 0, KeyPath(model->name, "FITTYP"),
                  "required key is missing: expected FITTYP (6, 21, 61, 62) or "
                  "PROPERTY_FILE_FORMAT ('PAC2002')"});
  }
  if (const TirEntry* e = tir.Find("MODEL", "USE_MODE")) {
    // 0–4 (Fz only, Fx, Fy, uncombined, combined), +10 with relaxation, negative mirrored;
    // checked as a double before any conversion (1e308 does not fit an int, 2.5 is no mode)
    const std::optional<double> v = TirFile::ParseNumber(e->value);
    const double m = v ? std::abs(*v) : -1.0;
    const bool known = v && m == std::floor(m) && (m <= 4.0 || (m >= 10.0 && m <= 14.0));
    if (!known) {
      d.Add(Problem{tir.file(), e->line, 0, KeyPath(model->name, e->key),
                    "found `" + e->value +
                        "`, expected an integer 0 to 4, or 10 to 14 (with relaxation), or "
                        "their negatives (mirrored)"});
    } else {
      p.model.use_mode = static_cast<int>(*v);
    }
  }
  if (const TirEntry* e = tir.Find("MODEL", "TYRESIDE")) {
    if (EqualsIgnoreCase(e->value, "LEFT")) {
      p.model.tyre_side = TyreSide::kLeft;
    } else if (EqualsIgnoreCase(e->value, "RIGHT")) {
      p.model.tyre_side = TyreSide::kRight;
    } else {
      d.Add(Problem{tir.file(), e->line, 0, KeyPath(model->name, e->key),
                    "found `" + e->value + "`, expected 'LEFT' or 'RIGHT'"});
    }
  }
}

/// Checks between keys (ranges in order, rim inside the tyre).
void CheckConsistency(const TirFile& tir, const MagicFormulaParams& p, Diagnostics& d) {
  const auto order = [&](std::string_view section, std::string_view lo_key, std::string_view hi_key,
                         double lo, double hi) {
    if (lo < hi) return;
    const TirEntry* e = tir.Find(section, hi_key);
    d.Add(Problem{tir.file(), e != nullptr ? e->line : 0, 0, KeyPath(section, hi_key),
                  "found " + FormatSixDigits(hi) + ", expected more than " + std::string(lo_key) +
                      " = " + FormatSixDigits(lo)});
  };
  order("LONG_SLIP_RANGE", "KPUMIN", "KPUMAX", p.ranges.kpumin, p.ranges.kpumax);
  order("SLIP_ANGLE_RANGE", "ALPMIN", "ALPMAX", p.ranges.alpmin, p.ranges.alpmax);
  order("INCLINATION_ANGLE_RANGE", "CAMMIN", "CAMMAX", p.ranges.cammin, p.ranges.cammax);
  order("VERTICAL_FORCE_RANGE", "FZMIN", "FZMAX", p.ranges.fzmin, p.ranges.fzmax);
  if (p.dimension.unloaded_radius > 0.0 && p.dimension.rim_radius >= p.dimension.unloaded_radius) {
    const TirEntry* e = tir.Find("DIMENSION", "RIM_RADIUS");
    d.Add(Problem{tir.file(), e != nullptr ? e->line : 0, 0, KeyPath("DIMENSION", "RIM_RADIUS"),
                  "found " + FormatSixDigits(p.dimension.rim_radius) +
                      ", expected less than UNLOADED_RADIUS = " +
                      FormatSixDigits(p.dimension.unloaded_radius)});
  }
}

bool IsIn(std::span<const std::string_view> names, std::string_view name) {
  return std::any_of(names.begin(), names.end(),
                     [&](std::string_view n) { return EqualsIgnoreCase(n, name); });
}

/// The sections whose keys the reader checks.
bool IsCheckedSection(std::string_view name) {
  return IsIn(kRequiredSections, name) || IsIn(kOptionalSections, name);
}

/// Every key the reader knows in the checked section `section`, in table order.
std::vector<std::string_view> KnownKeysOf(std::string_view section) {
  std::vector<std::string_view> keys;
  for (const KeySpec& spec : kKeys) {
    if (EqualsIgnoreCase(spec.section, section)) keys.push_back(spec.key);
  }
  using KeyTable = std::span<const std::pair<std::string_view, std::string_view>>;
  for (const KeyTable table : {KeyTable(kSpecialKeys), KeyTable(kUnusedKeys)}) {
    for (const auto& [s, key] : table) {
      if (EqualsIgnoreCase(s, section)) keys.push_back(key);
    }
  }
  return keys;
}

/// The first of `candidates` nearest to `name` by edit distance ("" when there is none).
std::string_view Nearest(std::string_view name, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_distance = 0;
  for (const std::string_view c : candidates) {
    const std::size_t distance = EditDistance(name, c);
    if (best.empty() || distance < best_distance) {
      best = c;
      best_distance = distance;
    }
  }
  return best;
}

/// Warns of every key of a checked section and every section the reader does not know,
/// naming the nearest known one; free-form sections are not looked into.
void WarnOfUnknownKeys(const TirFile& tir, Diagnostics* warnings) {
  std::vector<std::string_view> sections;
  using Names = std::span<const std::string_view>;
  for (const Names table :
       {Names(kRequiredSections), Names(kOptionalSections), Names(kFreeSections)}) {
    sections.insert(sections.end(), table.begin(), table.end());
  }
  for (const TirSection& section : tir.sections()) {
    if (IsIn(kFreeSections, section.name)) continue;
    if (!IsCheckedSection(section.name)) {
      warnings->Add(
          Problem{tir.file(), section.line, 0, "[" + section.name + "]",
                  "unknown section, its keys are ignored; the nearest known section is [" +
                      std::string(Nearest(section.name, sections)) + "]"});
      continue;
    }
    const std::vector<std::string_view> known = KnownKeysOf(section.name);
    for (const TirEntry& e : section.entries) {
      if (IsIn(known, e.key)) continue;
      // a key of another section, in the wrong place
      std::string_view home;
      for (const std::string_view other : sections) {
        if (IsCheckedSection(other) && IsIn(KnownKeysOf(other), e.key)) {
          home = other;
          break;
        }
      }
      const std::string message =
          home.empty() ? "unknown key, ignored; the nearest known key of [" + section.name +
                             "] is " + std::string(Nearest(e.key, known))
                       : "unknown key in this section, ignored; " + Upper(e.key) +
                             " is a key of [" + std::string(home) + "]";
      warnings->Add(Problem{tir.file(), e.line, 0, KeyPath(section.name, e.key), message});
    }
  }
}

bool IsNumber(Dim dim) {
  return dim.length == 0 && dim.force == 0 && dim.angle == 0 && dim.mass == 0 && dim.time == 0;
}

/// The SI unit of `dim` for a message: "m", "N/m", "N s/m", "Pa", "1/rad^2"; "" for a number.
std::string SiUnitText(Dim dim) {
  if (dim.length == -2 && dim.force == 1 && dim.angle == 0 && dim.mass == 0 && dim.time == 0) {
    return "Pa";
  }
  std::string above;
  std::string below;
  const auto add = [](std::string* text, int power, std::string_view unit) {
    if (power == 0) return;
    const int n = power < 0 ? -power : power;
    *text +=
        (text->empty() ? "" : " ") + std::string(unit) + (n > 1 ? "^" + std::to_string(n) : "");
  };
  for (const bool up : {true, false}) {
    std::string* text = up ? &above : &below;
    const auto pick = [&](int power) { return (power > 0) == up ? power : 0; };
    add(text, pick(dim.force), "N");
    add(text, pick(dim.mass), "kg");
    add(text, pick(dim.length), "m");
    add(text, pick(dim.time), "s");
    add(text, pick(dim.angle), "rad");
  }
  if (below.empty()) return above;
  return (above.empty() ? "1" : above) + "/" +
         (below.find(' ') != std::string::npos ? "(" + below + ")" : below);
}

/// "215 m (`215` with [UNITS] LENGTH = 'meter')" for a value with a dimension when the units
/// matter (`with_units`, or the file is not in SI); the SI number alone otherwise.
std::string FoundText(const TirEntry& e, double si, Dim dim, const FileUnits& u, bool with_units) {
  if (IsNumber(dim) || (!with_units && ScaleOf(u, dim) == 1.0)) return FormatSixDigits(si);
  return FormatSixDigits(si) + " " + SiUnitText(dim) + " (`" + e.value + "` with " +
         UnitsText(u, dim) + ")";
}

}  // namespace

MagicFormulaParams ReadMagicFormulaParams(const TirFile& tir, Diagnostics* warnings) {
  Diagnostics d;
  for (const Problem& problem : tir.problems()) d.Add(problem);
  if (warnings != nullptr) WarnOfUnknownKeys(tir, warnings);

  MagicFormulaParams p;
  p.source = tir.file();
  const FileUnits units = ReadUnits(tir, d);

  for (const std::string_view section : kRequiredSections) {
    if (tir.FindSection(section) == nullptr) {
      d.Add(Problem{tir.file(), 0, 0, "[" + std::string(section) + "]",
                    "required section is missing"});
    }
  }
  ReadModelKind(tir, p, d);

  for (const KeySpec& spec : kKeys) {
    const TirSection* section = tir.FindSection(spec.section);
    const TirEntry* entry = tir.Find(spec.section, spec.key);
    const std::string path = KeyPath(spec.section, spec.key);
    if (entry == nullptr) {
      // a missing section is reported once, not once per key
      if (spec.need == Need::kRequired && section != nullptr) {
        d.Add(Problem{tir.file(), section->line, 0, path,
                      "required key is missing, expected " + RuleText(spec.rule)});
      }
      continue;
    }
    const std::optional<double> number = TirFile::ParseNumber(entry->value);
    if (!number || entry->quoted) {
      const std::string found =
          entry->quoted ? "the quoted string '" + entry->value + "'" : "`" + entry->value + "`";
      d.Add(Problem{tir.file(), entry->line, 0, path,
                    "found " + found + ", expected " + RuleText(spec.rule)});
      continue;
    }
    // to SI; a unit of SI value 1 leaves the file's number as it is
    const double scale = ScaleOf(units, spec.dim);
    const double value = scale == 1.0 ? *number : *number * scale;
    if (!Satisfies(value, spec.rule)) {
      std::string why;
      if (spec.key == "PKY1") {
        why =
            " (ISO / TYDEX W-axis files have a negative cornering stiffness; a positive PKY1 "
            "is a file in another sign convention)";
      }
      d.Add(Problem{tir.file(), entry->line, 0, path,
                    "found " + FoundText(*entry, value, spec.dim, units, false) + ", expected " +
                        RuleText(spec.rule) + why});
      continue;
    }
    if (spec.plausible != nullptr && (value < spec.plausible->lo || value > spec.plausible->hi)) {
      const Plausible& range = *spec.plausible;
      const std::string si_unit = SiUnitText(spec.dim);
      const std::string unit = si_unit.empty() ? "" : " " + si_unit;
      d.Add(Problem{tir.file(), entry->line, 0, path,
                    "found " + FoundText(*entry, value, spec.dim, units, true) + ", expected " +
                        FormatSixDigits(range.lo) + unit + " to " + FormatSixDigits(range.hi) +
                        unit + " (" + std::string(range.note) + ")"});
      continue;
    }
    spec.field(p) = value;
  }
  p.rolling.present = tir.Find("ROLLING_COEFFICIENTS", "QSY1") != nullptr;
  p.vertical.file_vertical_stiffness = p.vertical.vertical_stiffness;

  CheckConsistency(tir, p, d);
  d.ThrowIfAny();
  // an MF 6.1 file's stiffness at its INFLPRES
  const double pressure = p.operating.inflation_pressure;
  return WithInflationPressure(std::move(p), pressure);
}

bool IsMf61(const MagicFormulaParams& params) noexcept {
  return params.model.fittyp == 61 || params.model.fittyp == 62;
}

MagicFormulaParams WithInflationPressure(MagicFormulaParams params, double pressure) {
  params.operating.inflation_pressure = pressure;
  const double dpi = IsMf61(params) ? PressureIncrement(params.operating) : 0.0;
  params.vertical.vertical_stiffness =
      dpi == 0.0 ? params.vertical.file_vertical_stiffness
                 : params.vertical.file_vertical_stiffness * (1.0 + params.vertical.pfz1 * dpi);
  return params;
}

MagicFormulaParams LoadMagicFormulaParams(const std::string& path, Diagnostics* warnings) {
  return ReadMagicFormulaParams(TirFile::FromFile(path), warnings);
}

std::optional<double> TirUnitFactor(std::string_view quantity, std::string_view name) {
  for (const UnitName& unit : UnitsOf(quantity)) {
    if (EqualsIgnoreCase(unit.name, name)) return unit.si;
  }
  return std::nullopt;
}

std::string TirUnitNames(std::string_view quantity) {
  std::string names;
  for (const UnitName& unit : UnitsOf(quantity)) {
    names += (names.empty() ? "'" : ", '") + std::string(unit.name) + "'";
  }
  return names + " (any case)";
}

}  // namespace omnisteer::plant
