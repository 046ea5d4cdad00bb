#include "omnisteer/plant/road/road.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <utility>

#include <unsupported/Eigen/FFT>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/random.h"
#include "omnisteer/core/units.h"

namespace omnisteer::plant {

namespace {

/// ISO 8608 reference spatial frequency n0 [cycles/m].
constexpr double kReferenceWavenumber = 0.1;
/// Length of the cosine ramp at each end of the rough section [m].
constexpr double kFadeLength = 1.0;
/// Largest profile a spec may ask for (samples per track).
constexpr double kMaxSamples = 1e8;

std::string Format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

// the number of grid intervals N of a profile: the period N·spacing is the first grid point at
// or beyond the length (the tolerance keeps 500 / 0.02 from becoming 25001)
std::size_t IntervalCount(const RoughnessSpec& r) {
  return static_cast<std::size_t>(std::ceil(r.length / r.sample_spacing - 1e-9));
}

std::vector<Problem> CollectProblems(const RoadSpec& spec) {
  std::vector<Problem> problems;
  const auto add = [&problems](std::string key, std::string message) {
    problems.push_back(Problem{{}, 0, 0, std::move(key), std::move(message)});
  };
  const auto found = [](double v) { return "found " + Format(v) + ", expected "; };

  if (spec.rough) {
    const RoughnessSpec& r = spec.roughness;
    const std::string k = "road.roughness.";
    const int road_class = static_cast<int>(r.road_class);
    if (road_class < static_cast<int>(RoadClass::kA) ||
        road_class > static_cast<int>(RoadClass::kH)) {
      add(k + "road_class",
          "found class index " + std::to_string(road_class) + ", expected one of A … H");
    }
    const bool length_ok = std::isfinite(r.length) && r.length > 0.0;
    if (!length_ok) add(k + "length", found(r.length) + "a finite length > 0 m");
    if (!std::isfinite(r.x_start)) add(k + "x_start", found(r.x_start) + "a finite position");
    bool spacing_ok = std::isfinite(r.sample_spacing) && r.sample_spacing > 0.0;
    if (!spacing_ok) {
      add(k + "sample_spacing", found(r.sample_spacing) + "a finite spacing > 0 m");
    } else if (length_ok && r.sample_spacing > r.length) {
      add(k + "sample_spacing",
          found(r.sample_spacing) + "at most the length " + Format(r.length) + " m");
      spacing_ok = false;
    } else if (length_ok && r.length / r.sample_spacing + 1.0 > kMaxSamples) {
      add(k + "sample_spacing", found(r.sample_spacing) + "a grid of at most 1e8 samples (" +
                                    Format(r.length / r.sample_spacing + 1.0) +
                                    " asked for); coarsen the grid or shorten the road");
      spacing_ok = false;
    }
    const bool min_ok = std::isfinite(r.min_wavenumber) && r.min_wavenumber > 0.0;
    const bool max_ok = std::isfinite(r.max_wavenumber) && r.max_wavenumber > 0.0;
    if (!min_ok) add(k + "min_wavenumber", found(r.min_wavenumber) + "a finite value > 0 cycles/m");
    if (!max_ok) add(k + "max_wavenumber", found(r.max_wavenumber) + "a finite value > 0 cycles/m");
    if (min_ok && max_ok && r.min_wavenumber >= r.max_wavenumber) {
      add(k + "max_wavenumber", found(r.max_wavenumber) + "more than min_wavenumber " +
                                    Format(r.min_wavenumber) + " cycles/m");
    }
    if (min_ok && length_ok && r.min_wavenumber * r.length < 1.0) {
      add(k + "min_wavenumber",
          found(r.min_wavenumber) + "at least 1/length = " + Format(1.0 / r.length) +
              " cycles/m (a profile cannot hold a wavelength longer than itself)");
    }
    if (max_ok && spacing_ok && r.max_wavenumber > 0.5 / r.sample_spacing) {
      add(k + "max_wavenumber", found(r.max_wavenumber) + "at most the Nyquist wavenumber " +
                                    Format(0.5 / r.sample_spacing) +
                                    " cycles/m of the grid (1/(2·sample_spacing))");
    }
    if (!std::isfinite(r.waviness) || r.waviness <= 0.0) {
      add(k + "waviness", found(r.waviness) + "a finite exponent > 0 (ISO 8608: 2)");
    }
    const bool left_ok = std::isfinite(r.track_left_y);
    const bool right_ok = std::isfinite(r.track_right_y);
    if (!left_ok) add(k + "track_left_y", found(r.track_left_y) + "a finite position");
    if (!right_ok) add(k + "track_right_y", found(r.track_right_y) + "a finite position");
    if (left_ok && right_ok && r.track_left_y <= r.track_right_y) {
      add(k + "track_left_y", found(r.track_left_y) + "more than track_right_y " +
                                  Format(r.track_right_y) + " m (y points left)");
    }
    if (!(r.track_correlation >= 0.0 && r.track_correlation <= 1.0)) {
      add(k + "track_correlation", found(r.track_correlation) + "a value in [0, 1]");
    }
  }

  const FrictionSpec& f = spec.friction;
  const auto check_mu = [&](const std::string& key, double mu) {
    if (!std::isfinite(mu) || mu < 0.0) add(key, found(mu) + "a finite friction coefficient ≥ 0");
  };
  check_mu("road.friction.mu", f.mu);
  if (f.split) {
    check_mu("road.friction.mu_left", f.mu_left);
    check_mu("road.friction.mu_right", f.mu_right);
    if (!std::isfinite(f.split_y)) add("road.friction.split_y", found(f.split_y) + "a finite y");
    if (std::isnan(f.split_x_start)) {
      add("road.friction.split_x_start", found(f.split_x_start) + "a position");
    }
  }
  for (std::size_t i = 0; i < f.patches.size(); ++i) {
    const FrictionPatch& p = f.patches[i];
    const std::string key = "road.friction.patches[" + std::to_string(i) + "].";
    if (!(p.x_min < p.x_max)) {
      add(key + "x_max", found(p.x_max) + "more than x_min " + Format(p.x_min) + " m");
    }
    if (!(p.y_min < p.y_max)) {
      add(key + "y_max", found(p.y_max) + "more than y_min " + Format(p.y_min) + " m");
    }
    check_mu(key + "mu", p.mu);
  }
  return problems;
}

/// ∫_a^b Gd(n0)·(n/n0)^(−w) dn.
double PsdIntegral(double gd0, double w, double a, double b) {
  const double n0 = kReferenceWavenumber;
  if (std::abs(w - 1.0) < 1e-12) return gd0 * n0 * std::log(b / a);
  return gd0 * std::pow(n0, w) * (std::pow(b, 1.0 - w) - std::pow(a, 1.0 - w)) / (1.0 - w);
}

/// The complex product without the C99 Annex G special-casing of infinities that makes
/// `std::complex` multiplication a library call (all values here are finite).
std::complex<double> Mul(std::complex<double> a, std::complex<double> b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

/// The inverse DFT of any length N, X_j = Σ_k c_k·e^{+2πi·j·k/N}, by Bluestein's chirp-z
/// identity j·k = (j² + k² − (j − k)²)/2: X_j = w_j·Σ_k (c_k·w_k)·conj(w_{j−k}) with
/// w_k = e^{iπ·k²/N}, a circular convolution of length M ≥ 2N − 1, M a power of two, done with
/// Eigen's FFT (kissfft). A length with a large prime factor costs O(M·log M) so, where
/// Eigen's FFT alone takes O(N·p) for a prime factor p.
std::vector<std::complex<double>> InverseDft(const std::vector<std::complex<double>>& c) {
  const std::size_t n = c.size();
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  // chirp with its argument reduced exactly: k² mod 2N
  std::vector<std::complex<double>> chirp(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto k2 = static_cast<double>((static_cast<std::uint64_t>(k) * k) % (2 * n));
    chirp[k] = std::polar(1.0, kPi * k2 / static_cast<double>(n));
  }
  std::vector<std::complex<double>> a(m), b(m);
  for (std::size_t k = 0; k < n; ++k) a[k] = Mul(c[k], chirp[k]);
  b[0] = std::conj(chirp[0]);
  for (std::size_t k = 1; k < n; ++k) b[k] = b[m - k] = std::conj(chirp[k]);
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> fa, fb, convolution;
  fft.fwd(fa, a);
  fft.fwd(fb, b);
  for (std::size_t i = 0; i < m; ++i) fa[i] = Mul(fa[i], fb[i]);
  fft.inv(convolution, fa);  // scaled by 1/M
  std::vector<std::complex<double>> x(n);
  for (std::size_t j = 0; j < n; ++j) x[j] = Mul(chirp[j], convolution[j]);
  return x;
}

/// One track of the profile on the grid j = 0 … N of the period P = N·Δx:
///   z_j = Σ_k A_k·cos(2π·k·j/N + φ_k) = Re Σ_k A_k·e^{iφ_k}·e^{2πi·k·j/N},
///   A_k = sqrt(2·∫_bin_k Gd(n) dn),
/// with bin k = [(k − ½)/P, (k + ½)/P] ∩ [n_min, n_max] (so A_k² = 2·Gd(n_k)·Δn in the
/// interior, Δn = 1/P) and φ_k uniform in [0, 2π) from stream `stream` of the seed. The phases
/// are drawn for k = 1, 2, … in order, so a bin keeps its phase when the band changes.
std::vector<double> SynthesiseTrack(const RoughnessSpec& r, std::uint64_t stream) {
  const std::size_t n = IntervalCount(r);
  const double period = static_cast<double>(n) * r.sample_spacing;
  const double gd0 = Iso8608Gd0(r.road_class);
  const auto k_lo =
      static_cast<std::size_t>(std::max(1.0, std::ceil(r.min_wavenumber * period - 0.5)));
  const auto k_hi =
      std::min(static_cast<std::size_t>(std::floor(r.max_wavenumber * period + 0.5)), n / 2);

  std::mt19937_64 generator(SplitMix64(r.seed ^ SplitMix64(stream)));
  std::vector<std::complex<double>> spectrum(n, 0.0);
  for (std::size_t k = 1; k <= k_hi; ++k) {
    const double phi = 2.0 * kPi * UnitInterval(generator());
    if (k < k_lo) continue;
    const double lo = std::max(r.min_wavenumber, (static_cast<double>(k) - 0.5) / period);
    const double hi = std::min(r.max_wavenumber, (static_cast<double>(k) + 0.5) / period);
    if (hi - lo <= 1e-9 / period) continue;  // no slivers from rounding at the band edges
    spectrum[k] = std::polar(std::sqrt(2.0 * PsdIntegral(gd0, r.waviness, lo, hi)), phi);
  }
  const std::vector<std::complex<double>> x = InverseDft(spectrum);
  std::vector<double> z(n + 1);
  for (std::size_t j = 0; j < n; ++j) z[j] = x[j].real();
  z[n] = z[0];  // periodic
  return z;
}

}  // namespace

double Iso8608Gd0(RoadClass road_class) noexcept {
  // 16e-6 · 4^k for class index k (A = 0 … H = 7), ISO 8608:2016 Tab. 1 geometric means
  const int k = std::clamp(static_cast<int>(road_class), 0, 7);
  return 16e-6 * std::ldexp(1.0, 2 * k);
}

std::vector<std::string> ValidateRoadSpec(const RoadSpec& spec) {
  std::vector<std::string> out;
  for (const Problem& p : CollectProblems(spec)) out.push_back(p.ToString());
  return out;
}

Road::Road() = default;

Road::Road(const RoadSpec& spec) : spec_(spec) {
  std::vector<Problem> problems = CollectProblems(spec);
  if (!problems.empty()) throw InputError(std::move(problems));
  if (!spec.rough) return;
  const RoughnessSpec& r = spec_.roughness;
  left_ = SynthesiseTrack(r, 0);
  const double rho = r.track_correlation;
  if (rho == 1.0) {
    right_ = left_;
    return;
  }
  right_ = SynthesiseTrack(r, 1);
  if (rho > 0.0) {
    // simple coherence model: right = ρ·left + sqrt(1 − ρ²)·independent (same variance)
    const double other = std::sqrt(1.0 - rho * rho);
    for (std::size_t j = 0; j < right_.size(); ++j) right_[j] = rho * left_[j] + other * right_[j];
  }
}

double Road::Height(double x, double y) const noexcept {
  if (left_.empty()) return 0.0;
  const RoughnessSpec& r = spec_.roughness;
  const double s = x - r.x_start;
  // outside the rough section (and NaN) the road is flat
  if (!(s >= 0.0 && s <= r.length)) return 0.0;
  const double u = s / r.sample_spacing;
  std::size_t i = static_cast<std::size_t>(u);
  if (i + 1 >= left_.size()) i = left_.size() - 2;
  const double t = u - static_cast<double>(i);
  // lateral weight of the left track: 1 at and beyond it, 0 at and beyond the right track
  double w_left = (y - r.track_right_y) / (r.track_left_y - r.track_right_y);
  w_left = std::clamp(w_left, 0.0, 1.0);
  double h = 0.0;
  if (w_left > 0.0) h += w_left * (left_[i] + t * (left_[i + 1] - left_[i]));
  if (w_left < 1.0) h += (1.0 - w_left) * (right_[i] + t * (right_[i + 1] - right_[i]));
  // cosine ramps over the first and last metre: C1 at both ends of the section
  const double fade = std::min(kFadeLength, 0.5 * r.length);
  const double d = std::min(s, r.length - s);
  if (d < fade) h *= 0.5 * (1.0 - std::cos(kPi * d / fade));
  return h;
}

double Road::Friction(double x, double y) const noexcept {
  const FrictionSpec& f = spec_.friction;
  // the last patch that holds the point wins
  for (auto it = f.patches.rbegin(); it != f.patches.rend(); ++it) {
    if (x >= it->x_min && x < it->x_max && y >= it->y_min && y < it->y_max) return it->mu;
  }
  if (f.split && x >= f.split_x_start) return y > f.split_y ? f.mu_left : f.mu_right;
  return f.mu;
}

RoadSample Road::At(double x, double y) const noexcept {
  return RoadSample{Height(x, y), Friction(x, y)};
}

double Road::EnvelopedHeight(double x, double y, double dx, double dy, double length,
                             int samples) const noexcept {
  if (samples <= 1) return Height(x, y);
  const double step = length / static_cast<double>(samples - 1);
  double sum = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double s = -0.5 * length + static_cast<double>(i) * step;
    sum += Height(x + s * dx, y + s * dy);
  }
  return sum / static_cast<double>(samples);
}

}  // namespace omnisteer::plant
