#pragma once
/// @file
/// Roads: height profile and friction, queried at each contact patch (docs/road_model.md: flat,
/// ISO 8608 random roughness, friction zones).
///
/// A `Road` is built once from a `RoadSpec` (it allocates its profile tables then) and is
/// immutable afterwards; its queries are `noexcept`, allocation-free and deterministic.
///
/// Frames: world W, x/y in the ground plane, z up. The rough profile is a function of the
/// world x coordinate (the direction of travel of the design studies), one profile for the
/// left track (at y = track_left_y) and one for the right track (at y = track_right_y); between
/// the two tracks the height is interpolated linearly in y and beyond them the nearer track is
/// held, so every (x, y) has a height. The method and its equations: docs/road_model.md.

#include <cstdint>
#include <string>
#include <vector>

#include "omnisteer/geometry/pose.h"

namespace omnisteer::plant {

/// ISO 8608:2016 road roughness classes A (very good) … H (very poor).
enum class RoadClass { kA, kB, kC, kD, kE, kF, kG, kH };

/// Geometric mean of Gd(n0) [m^3] of an ISO 8608 class at n0 = 0.1 cycles/m:
/// A 16e-6, B 64e-6, C 256e-6, D 1024e-6, E 4096e-6, F 16384e-6, G 65536e-6, H 262144e-6.
[[nodiscard]] double Iso8608Gd0(RoadClass road_class) noexcept;

/// Random roughness per ISO 8608: displacement PSD Gd(n) = Gd(n0)·(n/n0)^(−w), w = 2,
/// n0 = 0.1 cycles/m, synthesised as a sum of cosines with seeded random phases over the band
/// [min_wavenumber, max_wavenumber] (cycles/m) on a grid of `sample_spacing`:
///   z(x) = Σ_k A_k·cos(2π·n_k·(x − x_start) + φ_k),  n_k = k/P,  A_k² = 2·∫_bin_k Gd(n) dn,
/// with the period P = N·sample_spacing the first grid point at or beyond `length` (Δn = 1/P ≤
/// 1/length) and bin k = [n_k − Δn/2, n_k + Δn/2] clipped to the band (ISO 8608:2016;
/// Cebon 1999 §2). Its variance is σ² = ∫_band Gd dn = Gd(n0)·n0²·(1/n_min − 1/n_max) for w = 2.
/// The height ramps in and out with a cosine over the first and last metre (min(1 m, length/2)).
struct RoughnessSpec {
  RoadClass road_class = RoadClass::kC;
  std::uint64_t seed = 1;          ///< left and right tracks use independent streams of it
  double length = 500.0;           ///< profile length along x [m], starting at x_start
  double x_start = -10.0;          ///< [m]; outside [x_start, x_start + length] the road is flat
  double sample_spacing = 0.02;    ///< profile grid [m] (heights linearly interpolated)
  double min_wavenumber = 0.01;    ///< lower band limit [cycles/m] (wavelength 100 m)
  double max_wavenumber = 10.0;    ///< upper band limit [cycles/m] (wavelength 0.1 m)
  double waviness = 2.0;           ///< w, the PSD exponent
  double track_left_y = 0.5;       ///< y of the left track [m]
  double track_right_y = -0.5;     ///< y of the right track [m]
  double track_correlation = 0.0;  ///< 0: independent tracks, 1: identical tracks
};

/// A rectangle of the ground with its own friction (a wet patch, ice, a μ-split half). A point
/// is inside when x_min ≤ x < x_max and y_min ≤ y < y_max, so adjacent patches tile.
struct FrictionPatch {
  double x_min = 0.0, x_max = 0.0;  ///< [m], world
  double y_min = 0.0, y_max = 0.0;  ///< [m], world
  double mu = 1.0;                  ///< friction coefficient inside (the last patch wins)
};

/// Friction: a base μ, optionally different left/right of a line y = split_y (μ-split), then
/// patches on top: the last patch that holds the point decides, else the split, else `mu`.
struct FrictionSpec {
  double mu = 1.0;     ///< friction where nothing else applies
  bool split = false;  ///< μ-split: mu_left for y > split_y, mu_right for y ≤ split_y
  double mu_left = 1.0;
  double mu_right = 1.0;
  double split_y = 0.0;           ///< [m]
  double split_x_start = -1e300;  ///< the split applies for x ≥ this [m]
  std::vector<FrictionPatch> patches;
};

/// What the vehicle model gets from the road at one point.
struct RoadSample {
  double height = 0.0;  ///< road surface z [m]
  double mu = 1.0;      ///< friction coefficient (scales the tyre's μ: friction_scale = mu)
};

struct RoadSpec {
  bool rough = false;       ///< false: flat at z = 0
  RoughnessSpec roughness;  ///< used when rough
  FrictionSpec friction;
};

/// Problems of a spec, "key: found …, expected …" (key names as in the scenario file:
/// `road.roughness.length`, …). Empty when valid.
[[nodiscard]] std::vector<std::string> ValidateRoadSpec(const RoadSpec& spec);

/// The immutable road.
class Road {
 public:
  /// Builds the profiles; throws InputError for an invalid spec (see ValidateRoadSpec).
  explicit Road(const RoadSpec& spec);
  /// A flat road with μ = 1.
  Road();

  /// Height and friction at world point (x, y).
  [[nodiscard]] RoadSample At(double x, double y) const noexcept;
  /// Height of the surface at (x, y) [m]: profile, lateral blend and end ramps.
  [[nodiscard]] double Height(double x, double y) const noexcept;
  /// Friction at (x, y): the last patch holding the point, else the μ-split, else the base μ.
  [[nodiscard]] double Friction(double x, double y) const noexcept;
  /// Whether the road is flat (height 0) with the base μ everywhere: no roughness, no μ-split,
  /// no friction patch.
  [[nodiscard]] bool IsUniform() const noexcept {
    return left_.empty() && !spec_.friction.split && spec_.friction.patches.empty();
  }
  /// On a uniform road (IsUniform), what At(x, y) gives at every (x, y): height 0, the base μ.
  [[nodiscard]] RoadSample UniformSample() const noexcept {
    return RoadSample{0.0, spec_.friction.mu};
  }
  /// Height averaged over a contact length centred at (x, y) along the unit direction (dx, dy):
  /// the mean of `samples` (≥ 1) heights spaced evenly over [−length/2, +length/2]. This is the
  /// enveloping that keeps a tyre from jumping on short wavelengths.
  [[nodiscard]] double EnvelopedHeight(double x, double y, double dx, double dy, double length,
                                       int samples) const noexcept;

  /// The generated profile of one track (for tests and plots): heights on the grid
  /// x_start + i·sample_spacing. Empty for a flat road.
  [[nodiscard]] const std::vector<double>& LeftProfile() const { return left_; }
  [[nodiscard]] const std::vector<double>& RightProfile() const { return right_; }
  [[nodiscard]] const RoadSpec& spec() const { return spec_; }

 private:
  RoadSpec spec_;
  std::vector<double> left_;
  std::vector<double> right_;
};

}  // namespace omnisteer::plant
