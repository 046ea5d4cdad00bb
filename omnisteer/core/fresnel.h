#pragma once
/// @file
/// Fresnel integrals and the evaluation of a clothoid (Euler spiral) by them, for the
/// clothoid transitions of the reference trajectory (§4.4.5, "Klothoide").
///
/// Definitions: C(x) = ∫₀ˣ cos(π t²/2) dt, S(x) = ∫₀ˣ sin(π t²/2) dt; both are odd, tend to 1/2
/// for x → ∞ and are accurate to about 1e-15 absolute for every finite x.
///
/// Method: for |x| ≤ 1.5 the power series
///   C(x) = Σₙ (−1)ⁿ (π/2)²ⁿ x⁴ⁿ⁺¹ / ((2n)! (4n+1)),
///   S(x) = Σₙ (−1)ⁿ (π/2)²ⁿ⁺¹ x⁴ⁿ⁺³ / ((2n+1)! (4n+3));
/// beyond, C + iS = (1+i)/2 · (1 − erfc(z)) with z = (√π/2)(1−i)x, where erfc is evaluated by
/// its continued fraction erfc(z) = e^(−z²)/√π · 2z / (2z²+1 − 1·2/(2z²+5 − 3·4/(2z²+9 − …)))
/// (modified Lentz). Here 2z² = −iπx² and e^(−z²) = e^(iπx²/2); the phase πx²/2 is reduced
/// exactly (x² mod 4 with the rounding error of x² carried by an fma), so that large x keep
/// full accuracy.

namespace omnisteer {

/// Values of the Fresnel integrals at one argument.
struct FresnelValues {
  double c = 0.0;  ///< C(x) = ∫₀ˣ cos(π t²/2) dt
  double s = 0.0;  ///< S(x) = ∫₀ˣ sin(π t²/2) dt
};

/// C(x) and S(x) for any finite x (odd in x). Allocation-free, noexcept.
[[nodiscard]] FresnelValues Fresnel(double x) noexcept;

/// A point on a planar curve: position [m] and tangent direction [rad].
struct CurvePoint {
  double x = 0.0;        ///< position [m]
  double y = 0.0;        ///< position [m]
  double heading = 0.0;  ///< tangent direction θ from the x-axis [rad], not wrapped
};

/// Start of a clothoid: θ(s) = θ₀ + κ₀ s + c s²/2, curvature κ(s) = κ₀ + c s.
struct ClothoidStart {
  double x = 0.0;               ///< start position [m]
  double y = 0.0;               ///< start position [m]
  double heading = 0.0;         ///< θ₀ [rad], CCW positive
  double curvature = 0.0;       ///< κ₀ [1/m], positive turns left
  double curvature_rate = 0.0;  ///< c = dκ/ds [1/m²]
};

/// Position and heading at arc length `s` (s may be negative) of the clothoid starting at `start`:
/// p(s) = p₀ + ∫₀ˢ (cos θ(u), sin θ(u)) du.
///
/// Completing the square, θ(u) = θ₀ − κ₀²/(2c) + sign(c)·(π/2)·τ(u)² with
/// τ(u) = √(|c|/π)·(u + κ₀/c), so that ∫ e^(iθ) du = e^(i(θ₀ − κ₀²/(2c))) / √(|c|/π) ·
/// [ΔC + i·sign(c)·ΔS] between τ(0) and τ(s). When |c|·s² is negligible (≤ 1e-13 rad) the
/// exact arc or line formula is used. When the Fresnel form would lose accuracy (the start is far
/// from the clothoid's inflection point, |κ₀/c| ≫ s, or |c| is tiny but not negligible) a
/// composite 8-point Gauss–Legendre quadrature with at most 0.25 rad of heading change per panel
/// is used instead; every branch is accurate to about 1e-12 m on paths of a few km.
[[nodiscard]] CurvePoint EvaluateClothoid(const ClothoidStart& start, double s) noexcept;

}  // namespace omnisteer
