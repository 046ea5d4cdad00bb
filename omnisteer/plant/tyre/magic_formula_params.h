#pragma once
/// @file
/// Typed Magic Formula tyre parameters (PAC2002 / MF-Tyre 5.2, with the MF 6.1
/// keys that extend it where a file has them), read from a `.tir` property file.
///
/// Field names are the property-file key names in lower case (`pky1` is the file's
/// `PKY1`): they are the names every tyre engineer and every Magic Formula
/// reference uses, so they are kept instead of invented long names. Each field's
/// doc line says what the coefficient is. All values are SI (N, m, rad, kg, s): the
/// reader converts every key with a dimension from the units of the file's `[UNITS]`
/// section (LENGTH, FORCE, ANGLE, MASS, TIME; SI when the section or a key is absent), by
/// the key's dimension (UNLOADED_RADIUS a length, VERTICAL_STIFFNESS a force per length,
/// PKY1 per angle, PHY1 an angle, …; the table is in docs/tyre_model.md, "Units"). A
/// file in SI is read without any arithmetic, so its numbers are the file's.
///
/// `ReadMagicFormulaParams` checks the whole file and reports every problem at once
/// (file, line, `[SECTION].KEY`, found and expected): a missing section or required
/// key, a non-numeric value, an unknown FITTYP / PROPERTY_FILE_FORMAT, a unit it does
/// not convert, a non-physical value (e.g. negative vertical stiffness, non-negative
/// PKY1, which would be a file in another sign convention) and an implausible one (a
/// radius, load, stiffness, width or pressure outside what any tyre from a small robot
/// wheel to a mining-truck tyre has, e.g. UNLOADED_RADIUS = 215 in a file in metres).
/// Optional coefficients default to the values that switch their effect off (0 for
/// shifts and variations, 1 for scaling factors), documented per field.
///
/// A key the reader does not know (a typo such as PDXX3) is a warning naming the nearest
/// known key, not an error; keys that real files carry and this model does not use
/// (MF 6.2 vertical, structural and turn-slip keys, Adams solver switches) and the
/// free-form sections ([MDI_HEADER], [SHAPE], [INERTIA], …) are known and pass silently.

#include <optional>
#include <string>
#include <string_view>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/plant/tyre/tir_file.h"

namespace omnisteer::plant {

/// The side of the vehicle the tyre was measured on (`[MODEL] TYRESIDE`).
enum class TyreSide { kLeft, kRight };

/// [MODEL]
struct TyreModelParams {
  int fittyp = 6;        ///< 6 or 21 = PAC2002 / MF 5.2, 61 or 62 = MF 6.1 (docs/tyre_model.md)
  int use_mode = 4;      ///< USE_MODE as written (informative; the caller picks pure/combined)
  double vxlow = 1.0;    ///< VXLOW [m/s]: speed below which low-speed handling applies
  double longvl = 16.7;  ///< LONGVL [m/s]: measurement speed (reference for QSY3, QSY4)
  TyreSide tyre_side = TyreSide::kLeft;  ///< TYRESIDE
};

/// [OPERATING_CONDITIONS] (MF 6.1): the inflation pressure the pressure terms act on. Without
/// NOMPRES (PAC2002 files) dpi = 0 and the pressure terms have no effect.
struct TyreOperatingParams {
  double inflation_pressure = 0.0;  ///< INFLPRES p_i [Pa] (0 when absent: NOMPRES is used)
  double nominal_pressure = 0.0;    ///< NOMPRES p_i0 [Pa] (0 when absent: no pressure terms)
};

/// The MF 6.1 pressure increment dpi = (p_i − p_i0)/p_i0; 0 without NOMPRES or INFLPRES.
[[nodiscard]] inline double PressureIncrement(const TyreOperatingParams& o) noexcept {
  return o.nominal_pressure > 0.0 && o.inflation_pressure > 0.0
             ? (o.inflation_pressure - o.nominal_pressure) / o.nominal_pressure
             : 0.0;
}

/// [DIMENSION]
struct TyreDimensionParams {
  double unloaded_radius = 0.0;  ///< UNLOADED_RADIUS R0 [m]
  double width = 0.0;            ///< WIDTH: nominal section width [m]
  double aspect_ratio = 0.0;     ///< ASPECT_RATIO [-] (0 when absent)
  double rim_radius = 0.0;       ///< RIM_RADIUS [m] (0 when absent)
  double rim_width = 0.0;        ///< RIM_WIDTH [m] (0 when absent)
};

/// [VERTICAL]
struct TyreVerticalParams {
  double fnomin = 0.0;              ///< FNOMIN Fz0: nominal wheel load [N]
  double vertical_stiffness =
      0.0;  ///< radial stiffness Cz at INFLPRES [N/m] (MF 6.1: ·(1 + PFZ1·dpi))
  double file_vertical_stiffness = 0.0;  ///< VERTICAL_STIFFNESS as the file gives it (at NOMPRES)
  double vertical_damping = 0.0;    ///< VERTICAL_DAMPING [N s/m] (0 when absent)
  double breff = 0.0;               ///< BREFF: low-load stiffness of the effective rolling radius
  double dreff = 0.0;               ///< DREFF: peak value of the effective rolling radius
  double freff = 0.0;               ///< FREFF: high-load stiffness of the effective rolling radius
  double pfz1 = 0.0;                ///< PFZ1 (MF 6.1): vertical stiffness ·(1 + PFZ1·dpi)
};

/// [LONG_SLIP_RANGE], [SLIP_ANGLE_RANGE], [INCLINATION_ANGLE_RANGE], [VERTICAL_FORCE_RANGE]:
/// inputs are clamped to these ranges before evaluation (as ADAMS does).
struct TyreRangeParams {
  double kpumin = -1.5;     ///< KPUMIN: minimum slip ratio [-]
  double kpumax = 1.5;      ///< KPUMAX: maximum slip ratio [-]
  double alpmin = -1.5708;  ///< ALPMIN: minimum slip angle [rad]
  double alpmax = 1.5708;   ///< ALPMAX: maximum slip angle [rad]
  double cammin = -1.5708;  ///< CAMMIN: minimum inclination angle [rad]
  double cammax = 1.5708;   ///< CAMMAX: maximum inclination angle [rad]
  double fzmin = 0.0;       ///< FZMIN [N] (informative; forces are evaluated down to Fz = 0)
  double fzmax = 1.0e300;   ///< FZMAX [N]: Fz is clamped to at most this
};

/// [SCALING_COEFFICIENTS]: every factor defaults to 1.
struct TyreScalingParams {
  double lfzo = 1.0;   ///< LFZO: nominal load
  double lcx = 1.0;    ///< LCX: Fx shape factor
  double lmux = 1.0;   ///< LMUX: Fx peak friction
  double lex = 1.0;    ///< LEX: Fx curvature
  double lkx = 1.0;    ///< LKX: Fx slip stiffness
  double lhx = 1.0;    ///< LHX: Fx horizontal shift
  double lvx = 1.0;    ///< LVX: Fx vertical shift
  double lgax = 1.0;   ///< LGAX: camber for Fx
  double lcy = 1.0;    ///< LCY: Fy shape factor
  double lmuy = 1.0;   ///< LMUY: Fy peak friction
  double ley = 1.0;    ///< LEY: Fy curvature
  double lky = 1.0;    ///< LKY: cornering stiffness
  double lhy = 1.0;    ///< LHY: Fy horizontal shift
  double lvy = 1.0;    ///< LVY: Fy vertical shift
  double lgay = 1.0;   ///< LGAY: camber for Fy
  double ltr = 1.0;    ///< LTR: peak of pneumatic trail
  double lres = 1.0;   ///< LRES: offset of residual torque
  double lgaz = 1.0;   ///< LGAZ: camber for Mz
  double lxal = 1.0;   ///< LXAL: alpha influence on Fx
  double lyka = 1.0;   ///< LYKA: kappa influence on Fy
  double lvyka = 1.0;  ///< LVYKA: kappa-induced Fy
  double ls = 1.0;     ///< LS: moment arm of Fx
  double lsgkp = 1.0;  ///< LSGKP: relaxation length of Fx
  double lsgal = 1.0;  ///< LSGAL: relaxation length of Fy
  double lgyr = 1.0;   ///< LGYR: gyroscopic torque
  double lmx = 1.0;    ///< LMX: overturning couple
  double lvmx = 1.0;   ///< LVMX: Mx vertical shift
  double lmy = 1.0;    ///< LMY: rolling resistance torque
  double lkyc = 1.0;   ///< LKYC (MF 6.1): camber stiffness Kyγ0 and the camber force SVyγ
  double lkzc = 1.0;   ///< LKZC (MF 6.1): camber part of the residual torque Mzr
};

/// [LONGITUDINAL_COEFFICIENTS]: PCX1, PDX1, PKX1 required; the others default to 0.
struct TyreLongitudinalParams {
  double pcx1 = 0.0;  ///< shape factor Cfx
  double pdx1 = 0.0;  ///< friction Mux at Fz0
  double pdx2 = 0.0;  ///< variation of Mux with load
  double pdx3 = 0.0;  ///< variation of Mux with camber squared
  double pex1 = 0.0;  ///< curvature Efx at Fz0
  double pex2 = 0.0;  ///< variation of Efx with load
  double pex3 = 0.0;  ///< variation of Efx with load squared
  double pex4 = 0.0;  ///< factor in Efx while driving (sign of slip)
  double pkx1 = 0.0;  ///< slip stiffness Kfx/Fz at Fz0
  double pkx2 = 0.0;  ///< variation of Kfx/Fz with load
  double pkx3 = 0.0;  ///< exponent in Kfx/Fz with load
  double phx1 = 0.0;  ///< horizontal shift SHx at Fz0
  double phx2 = 0.0;  ///< variation of SHx with load
  double pvx1 = 0.0;  ///< vertical shift SVx/Fz at Fz0
  double pvx2 = 0.0;  ///< variation of SVx/Fz with load
  double rbx1 = 0.0;  ///< combined slip: slope factor of the Fx reduction
  double rbx2 = 0.0;  ///< combined slip: variation of that slope with kappa
  double rcx1 = 0.0;  ///< combined slip: shape factor of the Fx reduction
  double rex1 = 0.0;  ///< combined slip: curvature of the Fx reduction
  double rex2 = 0.0;  ///< combined slip: variation of that curvature with load
  double rhx1 = 0.0;  ///< combined slip: shift of the Fx reduction
  double rbx3 = 0.0;  ///< MF 6.1 combined slip: variation of the Fx reduction slope with camber²
  double ptx1 = 0.0;  ///< relaxation length SigKap0/R0 at Fz0 (sigma_kappa = Fz·(...)·R0/Fz0)
  double ptx2 = 0.0;  ///< variation of SigKap0/Fz with load
  double ptx3 = 0.0;  ///< variation of SigKap0/Fz with exponent of load
  double ppx1 = 0.0;  ///< MF 6.1: linear pressure effect on the slip stiffness Kxκ
  double ppx2 = 0.0;  ///< MF 6.1: quadratic pressure effect on Kxκ
  double ppx3 = 0.0;  ///< MF 6.1: linear pressure effect on the friction μx
  double ppx4 = 0.0;  ///< MF 6.1: quadratic pressure effect on μx
};

/// [LATERAL_COEFFICIENTS]: PCY1, PDY1, PKY1, PKY2 required; PKY4 (MF 6.1) defaults to 2,
/// the others to 0.
struct TyreLateralParams {
  double pcy1 = 0.0;  ///< shape factor Cfy
  double pdy1 = 0.0;  ///< friction Muy at Fz0
  double pdy2 = 0.0;  ///< variation of Muy with load
  double pdy3 = 0.0;  ///< variation of Muy with camber squared
  double pey1 = 0.0;  ///< curvature Efy at Fz0
  double pey2 = 0.0;  ///< variation of Efy with load
  double pey3 = 0.0;  ///< zero-order camber dependency of Efy (multiplies sign of slip)
  double pey4 = 0.0;  ///< variation of Efy with camber
  double pky1 = 0.0;  ///< maximum of the cornering stiffness Kfy/Fz0 (negative: ISO convention)
  double pky2 = 0.0;  ///< load at which Kfy reaches its maximum, per Fz0
  double pky3 = 0.0;  ///< variation of Kfy/Fz0 with camber
  double pky4 = 2.0;  ///< MF 6.1 curvature of the stiffness–load curve (PAC2002 fixes it at 2)
  double pky5 = 0.0;  ///< MF 6.1: load at the stiffness peak, variation with camber²
  double pky6 = 0.0;  ///< MF 6.1: camber stiffness Kyγ0/Fz at Fz0
  double pky7 = 0.0;  ///< MF 6.1: variation of Kyγ0/Fz with load
  double pey5 = 0.0;  ///< MF 6.1: variation of Efy with camber²
  double phy1 = 0.0;  ///< horizontal shift SHy at Fz0
  double phy2 = 0.0;  ///< variation of SHy with load
  double phy3 = 0.0;  ///< variation of SHy with camber
  double pvy1 = 0.0;  ///< vertical shift SVy/Fz at Fz0
  double pvy2 = 0.0;  ///< variation of SVy/Fz with load
  double pvy3 = 0.0;  ///< variation of SVy/Fz with camber
  double pvy4 = 0.0;  ///< variation of SVy/Fz with camber and load
  double rby1 = 0.0;  ///< combined slip: slope factor of the Fy reduction
  double rby2 = 0.0;  ///< combined slip: variation of that slope with alpha
  double rby3 = 0.0;  ///< combined slip: shift of alpha in that slope
  double rcy1 = 0.0;  ///< combined slip: shape factor of the Fy reduction
  double rey1 = 0.0;  ///< combined slip: curvature of the Fy reduction
  double rey2 = 0.0;  ///< combined slip: variation of that curvature with load
  double rhy1 = 0.0;  ///< combined slip: shift of the Fy reduction
  double rhy2 = 0.0;  ///< combined slip: variation of that shift with load
  double rvy1 = 0.0;  ///< kappa-induced side force SVyk/(Muy·Fz) at Fz0
  double rvy2 = 0.0;  ///< variation of SVyk/(Muy·Fz) with load
  double rvy3 = 0.0;  ///< variation of SVyk/(Muy·Fz) with camber
  double rvy4 = 0.0;  ///< variation of SVyk/(Muy·Fz) with alpha
  double rvy5 = 0.0;  ///< variation of SVyk/(Muy·Fz) with kappa
  double rvy6 = 0.0;  ///< variation of SVyk/(Muy·Fz) with atan(kappa)
  double pty1 = 0.0;  ///< peak of the relaxation length SigAlp0/R0
  double pty2 = 0.0;  ///< Fz/Fz0 at which SigAlp0 is extreme
  double rby4 = 0.0;  ///< MF 6.1 combined slip: variation of the Fy reduction slope with camber²
  double ppy1 = 0.0;  ///< MF 6.1: pressure effect on the cornering stiffness peak
  double ppy2 = 0.0;  ///< MF 6.1: pressure effect on the load at the stiffness peak
  double ppy3 = 0.0;  ///< MF 6.1: linear pressure effect on the friction μy
  double ppy4 = 0.0;  ///< MF 6.1: quadratic pressure effect on μy
  double ppy5 = 0.0;  ///< MF 6.1: pressure effect on the camber stiffness Kyγ0
};

/// [ROLLING_COEFFICIENTS]: optional; rolling resistance My is zero without it.
struct TyreRollingParams {
  bool present = false;  ///< true when the file has the section with at least QSY1
  double qsy1 = 0.0;     ///< rolling resistance torque coefficient
  double qsy2 = 0.0;     ///< rolling resistance depending on Fx
  double qsy3 = 0.0;     ///< rolling resistance depending on speed
  double qsy4 = 0.0;     ///< rolling resistance depending on speed^4
};

/// [ALIGNING_COEFFICIENTS]: QBZ1, QCZ1, QDZ1 required; the others default to 0.
struct TyreAligningParams {
  double qbz1 = 0.0;   ///< trail slope factor Bpt at Fz0
  double qbz2 = 0.0;   ///< variation of Bpt with load
  double qbz3 = 0.0;   ///< variation of Bpt with load squared
  double qbz4 = 0.0;   ///< variation of Bpt with camber
  double qbz5 = 0.0;   ///< variation of Bpt with absolute camber
  double qbz6 = 0.0;   ///< MF 6.1: variation of Bpt with camber squared
  double qbz9 = 0.0;   ///< slope factor Br of the residual torque Mzr
  double qbz10 = 0.0;  ///< slope factor Br of Mzr relative to By·Cy
  double qcz1 = 0.0;   ///< shape factor Cpt of the pneumatic trail
  double qdz1 = 0.0;   ///< peak trail Dpt/R0·Fz0/Fz
  double qdz2 = 0.0;   ///< variation of the peak trail with load
  double qdz3 = 0.0;   ///< variation of the peak trail with camber
  double qdz4 = 0.0;   ///< variation of the peak trail with camber squared
  double qdz6 = 0.0;   ///< peak residual torque Dmr/(Fz·R0)
  double qdz7 = 0.0;   ///< variation of Dmr/(Fz·R0) with load
  double qdz8 = 0.0;   ///< variation of Dmr/(Fz·R0) with camber
  double qdz9 = 0.0;   ///< variation of Dmr/(Fz·R0) with camber and load
  double qdz10 = 0.0;  ///< MF 6.1: variation of Dmr/(Fz·R0) with camber·|camber|
  double qdz11 = 0.0;  ///< MF 6.1: variation of that with load
  double qez1 = 0.0;   ///< trail curvature Ept at Fz0
  double qez2 = 0.0;   ///< variation of Ept with load
  double qez3 = 0.0;   ///< variation of Ept with load squared
  double qez4 = 0.0;   ///< variation of Ept with sign of alpha_t
  double qez5 = 0.0;   ///< variation of Ept with camber and sign of alpha_t
  double qhz1 = 0.0;   ///< trail horizontal shift SHt at Fz0
  double qhz2 = 0.0;   ///< variation of SHt with load
  double qhz3 = 0.0;   ///< variation of SHt with camber
  double qhz4 = 0.0;   ///< variation of SHt with camber and load
  double ssz1 = 0.0;   ///< combined slip: moment arm s/R0 of Fx
  double ssz2 = 0.0;   ///< variation of s/R0 with Fy/Fz0
  double ssz3 = 0.0;   ///< variation of s/R0 with camber
  double ssz4 = 0.0;   ///< variation of s/R0 with load and camber
  double qtz1 = 0.0;   ///< gyroscopic torque constant (informative)
  double mbelt = 0.0;  ///< belt mass [kg] (informative)
  double ppz1 = 0.0;   ///< MF 6.1: pressure effect on the pneumatic trail
  double ppz2 = 0.0;   ///< MF 6.1: pressure effect on the camber part of the residual torque
};

/// All Magic Formula parameters of one tyre.
struct MagicFormulaParams {
  std::string source;  ///< the file they were read from (for messages)
  TyreModelParams model;
  TyreOperatingParams operating;
  TyreDimensionParams dimension;
  TyreVerticalParams vertical;
  TyreRangeParams ranges;
  TyreScalingParams scaling;
  TyreLongitudinalParams longitudinal;
  TyreLateralParams lateral;
  TyreRollingParams rolling;
  TyreAligningParams aligning;
};

/// Interprets a parsed property file. Throws `InputError` listing every problem of the
/// file (the parser's and the interpretation's) when there is any. Unknown keys and
/// sections are added to `warnings` (file, line, `[SECTION].KEY`, the nearest known key)
/// when it is given, and do not stop the reading.
[[nodiscard]] MagicFormulaParams ReadMagicFormulaParams(const TirFile& tir,
                                                        Diagnostics* warnings = nullptr);

/// Whether `params` are evaluated with the MF 6.1 equations (FITTYP 61 or 62, or
/// PROPERTY_FILE_FORMAT 'MF_61'/'MF_62'); PAC2002 / MF 5.2 otherwise.
[[nodiscard]] bool IsMf61(const MagicFormulaParams& params) noexcept;

/// Whether the inflation pressure acts on `params`: an MF 6.1 file with NOMPRES.
[[nodiscard]] inline bool HasPressureTerms(const MagicFormulaParams& params) noexcept {
  return IsMf61(params) && params.operating.nominal_pressure > 0.0;
}

/// `params` at the inflation pressure `pressure` [Pa] (INFLPRES): the vertical stiffness
/// follows PFZ1; the force terms follow through the TyreModel's constants. A PAC2002 file has
/// no pressure terms: only INFLPRES changes.
[[nodiscard]] MagicFormulaParams WithInflationPressure(MagicFormulaParams params, double pressure);

/// `TirFile::FromFile(path)` then `ReadMagicFormulaParams`.
[[nodiscard]] MagicFormulaParams LoadMagicFormulaParams(const std::string& path,
                                                        Diagnostics* warnings = nullptr);

/// The SI value of one unit a `.tir` file's [UNITS] section may name for `quantity`
/// ("LENGTH", "FORCE", "ANGLE", "MASS" or "TIME"; any case): 'mm' is 0.001 (m), 'kN' 1000
/// (N), 'degree' π/180 (rad). Names are matched in any case, without quotes; nullopt for a
/// name (or quantity) the reader does not convert. The accepted names are listed by
/// `TirUnitNames`.
[[nodiscard]] std::optional<double> TirUnitFactor(std::string_view quantity, std::string_view name);

/// The unit names `TirUnitFactor` accepts for `quantity`, for a message ("'meter', 'mm', …").
[[nodiscard]] std::string TirUnitNames(std::string_view quantity);

}  // namespace omnisteer::plant
