#include "omnisteer/plant/tyre/magic_formula_params.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>
#include <utility>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::plant {

namespace {

/// What a value must satisfy.
enum class Rule { kAny, kPositive, kNonNegative, kNegative };
enum class Need { kRequired, kOptional };

/// One numeric key: where it lives, whether it must be there, and where it goes.
struct KeySpec {
  std::string_view section;
  std::string_view key;
  Need need;
  Rule rule;
  double& (*field)(MagicFormulaParams&);
};

using P = MagicFormulaParams;

// clang-format off
constexpr KeySpec kKeys[] = {
    {"MODEL", "VXLOW", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.model.vxlow; }},
    {"MODEL", "LONGVL", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.model.longvl; }},

    {"OPERATING_CONDITIONS", "INFLPRES", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.operating.inflation_pressure; }},
    {"OPERATING_CONDITIONS", "NOMPRES", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.operating.nominal_pressure; }},

    {"DIMENSION", "UNLOADED_RADIUS", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.dimension.unloaded_radius; }},
    {"DIMENSION", "WIDTH", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.dimension.width; }},
    {"DIMENSION", "ASPECT_RATIO", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.dimension.aspect_ratio; }},
    {"DIMENSION", "RIM_RADIUS", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.dimension.rim_radius; }},
    {"DIMENSION", "RIM_WIDTH", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.dimension.rim_width; }},

    {"VERTICAL", "FNOMIN", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.vertical.fnomin; }},
    {"VERTICAL", "VERTICAL_STIFFNESS", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.vertical.vertical_stiffness; }},
    {"VERTICAL", "VERTICAL_DAMPING", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.vertical.vertical_damping; }},
    {"VERTICAL", "BREFF", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.vertical.breff; }},
    {"VERTICAL", "DREFF", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.vertical.dreff; }},
    {"VERTICAL", "FREFF", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.vertical.freff; }},
    {"VERTICAL", "PFZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.vertical.pfz1; }},

    {"LONG_SLIP_RANGE", "KPUMIN", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.kpumin; }},
    {"LONG_SLIP_RANGE", "KPUMAX", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.kpumax; }},
    {"SLIP_ANGLE_RANGE", "ALPMIN", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.alpmin; }},
    {"SLIP_ANGLE_RANGE", "ALPMAX", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.alpmax; }},
    {"INCLINATION_ANGLE_RANGE", "CAMMIN", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.cammin; }},
    {"INCLINATION_ANGLE_RANGE", "CAMMAX", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.ranges.cammax; }},
    {"VERTICAL_FORCE_RANGE", "FZMIN", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.ranges.fzmin; }},
    {"VERTICAL_FORCE_RANGE", "FZMAX", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.ranges.fzmax; }},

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
    {"LONGITUDINAL_COEFFICIENTS", "PDX3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.pdx3; }},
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
    {"LONGITUDINAL_COEFFICIENTS", "RBX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rbx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "RBX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rbx2; }},
    {"LONGITUDINAL_COEFFICIENTS", "RCX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rcx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "REX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rex1; }},
    {"LONGITUDINAL_COEFFICIENTS", "REX2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rex2; }},
    {"LONGITUDINAL_COEFFICIENTS", "RHX1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rhx1; }},
    {"LONGITUDINAL_COEFFICIENTS", "RBX3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.longitudinal.rbx3; }},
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
    {"LATERAL_COEFFICIENTS", "PDY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pdy3; }},
    {"LATERAL_COEFFICIENTS", "PEY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey1; }},
    {"LATERAL_COEFFICIENTS", "PEY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey2; }},
    {"LATERAL_COEFFICIENTS", "PEY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey3; }},
    {"LATERAL_COEFFICIENTS", "PEY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey4; }},
    {"LATERAL_COEFFICIENTS", "PKY1", Need::kRequired, Rule::kNegative, [](P& p) -> double& { return p.lateral.pky1; }},
    {"LATERAL_COEFFICIENTS", "PKY2", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.lateral.pky2; }},
    {"LATERAL_COEFFICIENTS", "PKY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pky3; }},
    {"LATERAL_COEFFICIENTS", "PKY4", Need::kOptional, Rule::kPositive, [](P& p) -> double& { return p.lateral.pky4; }},
    {"LATERAL_COEFFICIENTS", "PKY5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pky5; }},
    {"LATERAL_COEFFICIENTS", "PKY6", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pky6; }},
    {"LATERAL_COEFFICIENTS", "PKY7", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pky7; }},
    {"LATERAL_COEFFICIENTS", "PEY5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pey5; }},
    {"LATERAL_COEFFICIENTS", "PHY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.phy1; }},
    {"LATERAL_COEFFICIENTS", "PHY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.phy2; }},
    {"LATERAL_COEFFICIENTS", "PHY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.phy3; }},
    {"LATERAL_COEFFICIENTS", "PVY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pvy1; }},
    {"LATERAL_COEFFICIENTS", "PVY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pvy2; }},
    {"LATERAL_COEFFICIENTS", "PVY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pvy3; }},
    {"LATERAL_COEFFICIENTS", "PVY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.pvy4; }},
    {"LATERAL_COEFFICIENTS", "RBY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rby1; }},
    {"LATERAL_COEFFICIENTS", "RBY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rby2; }},
    {"LATERAL_COEFFICIENTS", "RBY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rby3; }},
    {"LATERAL_COEFFICIENTS", "RCY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rcy1; }},
    {"LATERAL_COEFFICIENTS", "REY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rey1; }},
    {"LATERAL_COEFFICIENTS", "REY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rey2; }},
    {"LATERAL_COEFFICIENTS", "RHY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rhy1; }},
    {"LATERAL_COEFFICIENTS", "RHY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rhy2; }},
    {"LATERAL_COEFFICIENTS", "RVY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy1; }},
    {"LATERAL_COEFFICIENTS", "RVY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy2; }},
    {"LATERAL_COEFFICIENTS", "RVY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy3; }},
    {"LATERAL_COEFFICIENTS", "RVY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy4; }},
    {"LATERAL_COEFFICIENTS", "RVY5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy5; }},
    {"LATERAL_COEFFICIENTS", "RVY6", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rvy6; }},
    {"LATERAL_COEFFICIENTS", "PTY1", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.lateral.pty1; }},
    {"LATERAL_COEFFICIENTS", "PTY2", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.lateral.pty2; }},
    {"LATERAL_COEFFICIENTS", "RBY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.rby4; }},
    {"LATERAL_COEFFICIENTS", "PPY1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy1; }},
    {"LATERAL_COEFFICIENTS", "PPY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy2; }},
    {"LATERAL_COEFFICIENTS", "PPY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy3; }},
    {"LATERAL_COEFFICIENTS", "PPY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy4; }},
    {"LATERAL_COEFFICIENTS", "PPY5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.lateral.ppy5; }},

    {"ROLLING_COEFFICIENTS", "QSY1", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.rolling.qsy1; }},
    {"ROLLING_COEFFICIENTS", "QSY2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.rolling.qsy2; }},
    {"ROLLING_COEFFICIENTS", "QSY3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.rolling.qsy3; }},
    {"ROLLING_COEFFICIENTS", "QSY4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.rolling.qsy4; }},

    {"ALIGNING_COEFFICIENTS", "QBZ1", Need::kRequired, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz1; }},
    {"ALIGNING_COEFFICIENTS", "QBZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz2; }},
    {"ALIGNING_COEFFICIENTS", "QBZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz3; }},
    {"ALIGNING_COEFFICIENTS", "QBZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz4; }},
    {"ALIGNING_COEFFICIENTS", "QBZ5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz5; }},
    {"ALIGNING_COEFFICIENTS", "QBZ6", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz6; }},
    {"ALIGNING_COEFFICIENTS", "QBZ9", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz9; }},
    {"ALIGNING_COEFFICIENTS", "QBZ10", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qbz10; }},
    {"ALIGNING_COEFFICIENTS", "QCZ1", Need::kRequired, Rule::kPositive, [](P& p) -> double& { return p.aligning.qcz1; }},
    {"ALIGNING_COEFFICIENTS", "QDZ1", Need::kRequired, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz1; }},
    {"ALIGNING_COEFFICIENTS", "QDZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz2; }},
    {"ALIGNING_COEFFICIENTS", "QDZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz3; }},
    {"ALIGNING_COEFFICIENTS", "QDZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz4; }},
    {"ALIGNING_COEFFICIENTS", "QDZ6", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz6; }},
    {"ALIGNING_COEFFICIENTS", "QDZ7", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz7; }},
    {"ALIGNING_COEFFICIENTS", "QDZ8", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz8; }},
    {"ALIGNING_COEFFICIENTS", "QDZ9", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz9; }},
    {"ALIGNING_COEFFICIENTS", "QDZ10", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz10; }},
    {"ALIGNING_COEFFICIENTS", "QDZ11", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qdz11; }},
    {"ALIGNING_COEFFICIENTS", "QEZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez1; }},
    {"ALIGNING_COEFFICIENTS", "QEZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez2; }},
    {"ALIGNING_COEFFICIENTS", "QEZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez3; }},
    {"ALIGNING_COEFFICIENTS", "QEZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez4; }},
    {"ALIGNING_COEFFICIENTS", "QEZ5", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qez5; }},
    {"ALIGNING_COEFFICIENTS", "QHZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qhz1; }},
    {"ALIGNING_COEFFICIENTS", "QHZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qhz2; }},
    {"ALIGNING_COEFFICIENTS", "QHZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qhz3; }},
    {"ALIGNING_COEFFICIENTS", "QHZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qhz4; }},
    {"ALIGNING_COEFFICIENTS", "SSZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ssz1; }},
    {"ALIGNING_COEFFICIENTS", "SSZ2", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ssz2; }},
    {"ALIGNING_COEFFICIENTS", "SSZ3", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ssz3; }},
    {"ALIGNING_COEFFICIENTS", "SSZ4", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.ssz4; }},
    {"ALIGNING_COEFFICIENTS", "QTZ1", Need::kOptional, Rule::kAny, [](P& p) -> double& { return p.aligning.qtz1; }},
    {"ALIGNING_COEFFICIENTS", "MBELT", Need::kOptional, Rule::kNonNegative, [](P& p) -> double& { return p.aligning.mbelt; }},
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
    const int code = v ? static_cast<int>(*v) : -1;
    if (!v || static_cast<double>(code) != *v ||
        (code != 6 && code != 21 && code != 61 && code != 62)) {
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
    const std::optional<double> v = TirFile::ParseNumber(e->value);
    if (!v) {
      d.Add(Problem{tir.file(), e->line, 0, KeyPath(model->name, e->key),
                    "found `" + e->value + "`, expected an integer"});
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

}  // namespace

MagicFormulaParams ReadMagicFormulaParams(const TirFile& tir) {
  Diagnostics d;
  for (const Problem& problem : tir.problems()) d.Add(problem);

  MagicFormulaParams p;
  p.source = tir.file();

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
    const std::optional<double> value = TirFile::ParseNumber(entry->value);
    if (!value || entry->quoted) {
      const std::string found =
          entry->quoted ? "the quoted string '" + entry->value + "'" : "`" + entry->value + "`";
      d.Add(Problem{tir.file(), entry->line, 0, path,
                    "found " + found + ", expected " + RuleText(spec.rule)});
      continue;
    }
    if (!Satisfies(*value, spec.rule)) {
      std::string why;
      if (spec.key == "PKY1") {
        why =
            " (ISO / TYDEX W-axis files have a negative cornering stiffness; a positive PKY1 "
            "is a file in another sign convention)";
      }
      d.Add(
          Problem{tir.file(), entry->line, 0, path,
                  "found " + FormatSixDigits(*value) + ", expected " + RuleText(spec.rule) + why});
      continue;
    }
    spec.field(p) = *value;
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

MagicFormulaParams LoadMagicFormulaParams(const std::string& path) {
  return ReadMagicFormulaParams(TirFile::FromFile(path));
}

}  // namespace omnisteer::plant
