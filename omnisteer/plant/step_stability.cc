#include "omnisteer/plant/step_stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/relaxation.h"

namespace omnisteer::plant {
namespace {

std::string Text(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
  return buffer;
}

std::string WheelKey(int i, const char* key) {
  return "vehicle.wheels[" + std::to_string(i) + "]." + key;
}

// the slope of a tyre output at κ = α = 0 and load fz (central difference)
struct SlipStiffness {
  double longitudinal = 0.0;  // ∂Fx/∂κ [N]
  double lateral = 0.0;       // |∂Fy/∂α| [N/rad]
  double aligning = 0.0;      // |∂Mz/∂α| [N m/rad]
};

SlipStiffness SlipStiffnessAt(const TyreModel& tyre, double fz) {
  constexpr double h = 1e-4;
  MagicFormulaInput in{fz, 0.0, 0.0, 0.0, 0.0, 1.0};
  SlipStiffness s;
  in.kappa = h;
  const double fx_plus = EvaluateMagicFormula(tyre, in).fx;
  in.kappa = -h;
  s.longitudinal = std::abs(fx_plus - EvaluateMagicFormula(tyre, in).fx) / (2.0 * h);
  in.kappa = 0.0;
  in.alpha = h;
  const MagicFormulaOutput plus = EvaluateMagicFormula(tyre, in);
  in.alpha = -h;
  const MagicFormulaOutput minus = EvaluateMagicFormula(tyre, in);
  s.lateral = std::abs(plus.fy - minus.fy) / (2.0 * h);
  s.aligning = std::abs(plus.mz - minus.mz) / (2.0 * h);
  return s;
}

PlantMode Mode(std::string name, std::string keys, int wheel, double stiffness, double mass,
               double damping, std::string detail) {
  PlantMode m;
  m.name = std::move(name);
  m.keys = std::move(keys);
  m.wheel = wheel;
  m.omega = std::sqrt(stiffness / mass);
  m.damping_ratio = damping / (2.0 * std::sqrt(stiffness * mass));
  m.max_stable_step = MaxStableStep(m.omega, m.damping_ratio);
  m.detail = std::move(detail);
  return m;
}

}  // namespace

double MaxStableStep(double omega, double damping_ratio) noexcept {
  if (!(omega > 0.0)) return HUGE_VAL;
  return 2.0 * (std::sqrt(1.0 + damping_ratio * damping_ratio) - damping_ratio) / omega;
}

std::vector<PlantMode> PlantModes(const VehicleModel& model) {
  const VehicleParams& params = model.params();
  const VehicleDerived& d = model.derived();
  std::vector<PlantMode> modes;
  const int n = static_cast<int>(params.wheels.size());
  const double min_length = params.relaxation.min_length;
  double kz_sum = 0.0;
  double cz_sum = 0.0;
  double kz_xx = 0.0;
  double kz_yy = 0.0;
  for (int i = 0; i < n; ++i) {
    const double fz = d.static_load[i];
    if (!(fz > 0.0)) continue;
    const double corner_mass = fz / params.gravity;
    const SlipStiffness c = SlipStiffnessAt(d.tyre, fz);
    const RelaxationLengths lengths = ComputeRelaxationLengths(params.tyre, fz, 0.0);
    const double sigma_kappa = std::max(lengths.sigma_kappa, min_length);
    const double sigma_alpha = std::max(lengths.sigma_alpha, min_length);
    const double re = EffectiveRollingRadius(params, d.static_deflection[i]);
    const double spin_inertia = d.spin_inertia[i];
    const double steer_inertia = params.wheels[i].steer_inertia;

    // the patch spring between the reflected wheel inertia and the corner mass in series
    const double reduced_mass = 1.0 / (re * re / spin_inertia + 1.0 / corner_mass);
    modes.push_back(Mode("wheel spin on the longitudinal tyre patch",
                         WheelKey(i, "spin_inertia") + " (with the motor's rotor inertia), " +
                             "the tyre's longitudinal slip stiffness and relaxation length",
                         i, c.longitudinal / sigma_kappa, reduced_mass, d.patch_damping_x,
                         Text("J = %.4g kg m^2, Re = %.4g m, C_kappa = %.4g N, sigma_kappa = "
                              "%.4g m",
                              spin_inertia, re, c.longitudinal, sigma_kappa)));
    modes.push_back(Mode("chassis on the lateral tyre patch",
                         "vehicle.mass, the tyre's cornering stiffness and relaxation length", i,
                         c.lateral / sigma_alpha, corner_mass, d.patch_damping_y,
                         Text("corner mass %.4g kg, C_alpha = %.4g N/rad, sigma_alpha = %.4g m",
                              corner_mass, c.lateral, sigma_alpha)));
    modes.push_back(Mode("steering joint on the tyre patch's twist (bore torque)",
                         WheelKey(i, "steer_inertia") + ", vehicle.bore_stiffness", i,
                         d.bore_stiffness, steer_inertia, d.bore_damping,
                         Text("J_s = %.4g kg m^2, k_bore = %.4g N m/rad", steer_inertia,
                              d.bore_stiffness)));
    if (c.aligning > 0.0) {
      modes.push_back(Mode("steering joint on the aligning moment",
                           WheelKey(i, "steer_inertia") + ", the tyre's aligning stiffness", i,
                           c.aligning, steer_inertia, 0.0,
                           Text("J_s = %.4g kg m^2, dMz/dalpha = %.4g N m/rad", steer_inertia,
                                c.aligning)));
    }
    kz_sum += d.vertical_stiffness;
    cz_sum += d.vertical_damping;
    const Vector2& r = params.wheels[i].position_B;
    kz_xx += d.vertical_stiffness * r.x() * r.x();
    kz_yy += d.vertical_stiffness * r.y() * r.y();
  }
  if (kz_sum > 0.0) {
    const std::string keys = "the tyre's VERTICAL_STIFFNESS, vehicle.mass, vehicle.inertia";
    const double cz_per_kz = cz_sum / kz_sum;  // the same tyre on every wheel
    modes.push_back(Mode("chassis heave on the tyres", keys, -1, kz_sum, params.mass,
                         cz_sum, Text("mass %.4g kg, sum kz = %.4g N/m", params.mass, kz_sum)));
    const double iyy = params.inertia_B(1, 1);
    const double ixx = params.inertia_B(0, 0);
    if (kz_xx > 0.0) {
      modes.push_back(Mode("chassis pitch on the tyres", keys, -1, kz_xx, iyy, cz_per_kz * kz_xx,
                           Text("Iyy = %.4g kg m^2, sum kz x^2 = %.4g N m", iyy, kz_xx)));
    }
    if (kz_yy > 0.0) {
      modes.push_back(Mode("chassis roll on the tyres", keys, -1, kz_yy, ixx, cz_per_kz * kz_yy,
                           Text("Ixx = %.4g kg m^2, sum kz y^2 = %.4g N m", ixx, kz_yy)));
    }
  }
  std::stable_sort(modes.begin(), modes.end(), [](const PlantMode& a, const PlantMode& b) {
    return a.max_stable_step < b.max_stable_step;
  });
  return modes;
}

}  // namespace omnisteer::plant
