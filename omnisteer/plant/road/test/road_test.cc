#include "omnisteer/plant/road/road.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/test/allocation_counter.h"

// every heap allocation of this program is counted, to prove that queries allocate nothing

namespace omnisteer::plant {
namespace {

constexpr double kPiValue = 3.14159265358979323846;
constexpr double kN0 = 0.1;  // ISO 8608 reference spatial frequency [cycles/m]

RoadSpec RoughSpec(double length, double spacing, double min_n, double max_n,
                   std::uint64_t seed = 1) {
  RoadSpec spec;
  spec.rough = true;
  spec.roughness.road_class = RoadClass::kC;
  spec.roughness.seed = seed;
  spec.roughness.x_start = 0.0;
  spec.roughness.length = length;
  spec.roughness.sample_spacing = spacing;
  spec.roughness.min_wavenumber = min_n;
  spec.roughness.max_wavenumber = max_n;
  return spec;
}

// in-place radix-2 complex FFT (size a power of two), forward sign e^{−i…}
void Fft(std::vector<std::complex<double>>* data) {
  std::vector<std::complex<double>>& a = *data;
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double angle = -2.0 * kPiValue / static_cast<double>(len);
    for (std::size_t i = 0; i < n; i += len) {
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> w = std::polar(1.0, angle * static_cast<double>(k));
        const std::complex<double> u = a[i + k];
        const std::complex<double> v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
    }
  }
}

// one-sided Welch PSD [m^3] of z sampled at dx: Hann segments of `segment` samples, 50 % overlap;
// G_m = 2·dx·|Σ w_j z_j e^{−i2πmj/M}|² / Σ w_j² at n_m = m/(M·dx)
std::vector<double> WelchPsd(const std::vector<double>& z, double dx, std::size_t segment) {
  std::vector<double> window(segment);
  double window_power = 0.0;
  for (std::size_t j = 0; j < segment; ++j) {
    window[j] =
        0.5 *
        (1.0 - std::cos(2.0 * kPiValue * static_cast<double>(j) / static_cast<double>(segment)));
    window_power += window[j] * window[j];
  }
  std::vector<double> psd(segment / 2 + 1, 0.0);
  int count = 0;
  for (std::size_t start = 0; start + segment <= z.size(); start += segment / 2) {
    std::vector<std::complex<double>> buffer(segment);
    for (std::size_t j = 0; j < segment; ++j) buffer[j] = window[j] * z[start + j];
    Fft(&buffer);
    for (std::size_t m = 0; m < psd.size(); ++m) {
      psd[m] += 2.0 * dx * std::norm(buffer[m]) / window_power;
    }
    ++count;
  }
  for (double& g : psd) g /= count;
  return psd;
}

TEST(RoadIso8608Test, ClassGeometricMeansAreSixteenTimesPowersOfFour) {
  // ISO 8608:2016: Gd(n0) = 16·4^k × 1e-6 m^3 for class index k
  EXPECT_DOUBLE_EQ(Iso8608Gd0(RoadClass::kA), 16e-6);
  EXPECT_DOUBLE_EQ(Iso8608Gd0(RoadClass::kC), 256e-6);
  EXPECT_DOUBLE_EQ(Iso8608Gd0(RoadClass::kH), 262144e-6);
  EXPECT_DOUBLE_EQ(Iso8608Gd0(RoadClass::kB) / Iso8608Gd0(RoadClass::kA), 4.0);
}

TEST(RoadRoughnessTest, WelchPsdFollowsIso8608SlopeInOctaveBands) {
  // class C, 2000 m at 0.05 m, generated band [0.02, 4] cycles/m: wider than the tested
  // bands so the band edges and the Hann window's leakage do not reach them
  const double dx = 0.05;
  const std::size_t segment = 4096;  // 204.8 m: resolution 1/204.8 = 0.0049 cycles/m
  const double resolution = 1.0 / (static_cast<double>(segment) * dx);
  const double gd0 = Iso8608Gd0(RoadClass::kC);
  const std::vector<double> edges = {0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 2.0};
  std::vector<double> psd(segment / 2 + 1, 0.0);
  const int seeds = 3;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Road road(RoughSpec(2000.0, dx, 0.02, 4.0, static_cast<std::uint64_t>(seed)));
    for (const std::vector<double>* track : {&road.LeftProfile(), &road.RightProfile()}) {
      const std::vector<double> g = WelchPsd(*track, dx, segment);
      for (std::size_t m = 0; m < psd.size(); ++m) psd[m] += g[m] / (2 * seeds);
    }
  }
  for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
    // mean of the estimate over the bins with centre in [a, b); the bins span
    // [first − Δ/2, last + Δ/2], over which the mean of Gd(n0)·n0²/n² is Gd(n0)·n0²/(lo·hi)
    double sum = 0.0;
    std::size_t first = 0, last = 0, count = 0;
    for (std::size_t m = 1; m < psd.size(); ++m) {
      const double n = static_cast<double>(m) * resolution;
      if (n < edges[b] || n >= edges[b + 1]) continue;
      if (count == 0) first = m;
      last = m;
      sum += psd[m];
      ++count;
    }
    ASSERT_GE(count, 8u);
    const double lo = (static_cast<double>(first) - 0.5) * resolution;
    const double hi = (static_cast<double>(last) + 0.5) * resolution;
    const double expected = gd0 * kN0 * kN0 / (lo * hi);
    const double estimate = sum / static_cast<double>(count);
    std::printf("band [%.2f, %.2f) cycles/m: PSD %.4g m^3, ISO %.4g m^3, error %+.1f %%\n",
                edges[b], edges[b + 1], estimate, expected, 100.0 * (estimate / expected - 1.0));
    EXPECT_NEAR(estimate / expected, 1.0, 0.20) << "band " << edges[b] << " … " << edges[b + 1];
  }
}

TEST(RoadRoughnessTest, MeanSquareOverOnePeriodIsTheIntegralOfThePsd) {
  // σ² = ∫ Gd dn = Gd(n0)·n0²·(1/n_min − 1/n_max) for w = 2. Over one whole period of the
  // profile the cosines are orthogonal on the grid, so the sample mean square equals Σ A_k²/2,
  // and the bins tile the band exactly: the identity holds to rounding, not just statistically
  const double n_min = 0.02, n_max = 4.0;
  const Road road(RoughSpec(2000.0, 0.05, n_min, n_max));
  const double sigma2 = Iso8608Gd0(RoadClass::kC) * kN0 * kN0 * (1.0 / n_min - 1.0 / n_max);
  for (const std::vector<double>* track : {&road.LeftProfile(), &road.RightProfile()}) {
    ASSERT_EQ(track->size(), 40001u);  // 2000 m / 0.05 m intervals, both ends
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t j = 0; j + 1 < track->size(); ++j) {
      sum += (*track)[j];
      sum2 += (*track)[j] * (*track)[j];
    }
    const double n = static_cast<double>(track->size() - 1);
    EXPECT_NEAR(sum2 / n / sigma2, 1.0, 1e-9);
    EXPECT_NEAR(sum / n, 0.0, 1e-12);                 // no mean: the band excludes n = 0
    EXPECT_DOUBLE_EQ(track->back(), track->front());  // periodic
  }
  std::printf("class C, band [0.02, 4]: analytic RMS %.4f mm\n", 1e3 * std::sqrt(sigma2));
}

TEST(RoadRoughnessTest, LengthOffTheGridRoundsThePeriodUp) {
  // 100.005 m at 0.01 m: N = 10001 intervals, period 100.01 m ≥ length, Δn = 1/100.01; the
  // identity of the previous test holds on that period, for an N that is no power of two
  const double n_min = 0.05, n_max = 10.0;
  RoadSpec spec = RoughSpec(100.005, 0.01, n_min, n_max);
  spec.roughness.road_class = RoadClass::kE;
  const Road road(spec);
  const std::vector<double>& z = road.LeftProfile();
  ASSERT_EQ(z.size(), 10002u);
  double sum2 = 0.0;
  for (std::size_t j = 0; j + 1 < z.size(); ++j) sum2 += z[j] * z[j];
  const double sigma2 = Iso8608Gd0(RoadClass::kE) * kN0 * kN0 * (1.0 / n_min - 1.0 / n_max);
  EXPECT_NEAR(sum2 / 10001.0 / sigma2, 1.0, 1e-9);
}

TEST(RoadRoughnessTest, RmsOverAWindowMatchesTheAnalyticValueStatistically) {
  // over a window that is not a period the cross terms do not cancel. For a Gaussian profile
  // with G = c/n² on [a, b ≫ a] the sample variance over a length T has a relative standard
  // deviation of sqrt(∫G² dn / (T·(∫G dn)²)) ≈ sqrt(1/(3·a·T)): 5.8 % for a = 0.1 cycles/m and
  // T = 1000 m, so 2.9 % on the RMS; the mean of four seeds has 1.4 %, and 6 % is > 4 sigma
  const double n_min = 0.1, n_max = 5.0;
  const double sigma =
      std::sqrt(Iso8608Gd0(RoadClass::kC) * kN0 * kN0 * (1.0 / n_min - 1.0 / n_max));
  double mean_rms = 0.0;
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    const Road road(RoughSpec(2000.0, 0.05, n_min, n_max, seed));
    const std::vector<double>& z = road.LeftProfile();
    const std::size_t window = 20000;  // the first 1000 m
    double sum2 = 0.0;
    for (std::size_t j = 0; j < window; ++j) sum2 += z[j] * z[j];
    mean_rms += std::sqrt(sum2 / static_cast<double>(window)) / 4.0;
  }
  std::printf("window RMS %.4f mm, analytic %.4f mm, error %+.2f %%\n", 1e3 * mean_rms, 1e3 * sigma,
              100.0 * (mean_rms / sigma - 1.0));
  EXPECT_NEAR(mean_rms / sigma, 1.0, 0.06);
}

TEST(RoadRoughnessTest, SameSeedIsBitIdenticalAndAnotherSeedDiffers) {
  const Road a(RoughSpec(100.0, 0.02, 0.05, 10.0, 42));
  const Road b(RoughSpec(100.0, 0.02, 0.05, 10.0, 42));
  const Road c(RoughSpec(100.0, 0.02, 0.05, 10.0, 43));
  ASSERT_EQ(a.LeftProfile().size(), b.LeftProfile().size());
  const std::size_t bytes = a.LeftProfile().size() * sizeof(double);
  EXPECT_EQ(std::memcmp(a.LeftProfile().data(), b.LeftProfile().data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a.RightProfile().data(), b.RightProfile().data(), bytes), 0);
  EXPECT_NE(std::memcmp(a.LeftProfile().data(), c.LeftProfile().data(), bytes), 0);
  EXPECT_EQ(a.At(12.345, 0.1).height, b.At(12.345, 0.1).height);
}

TEST(RoadRoughnessTest, TracksAreIndependentAtZeroAndIdenticalAtFullCorrelation) {
  RoadSpec spec = RoughSpec(100.0, 0.02, 0.05, 10.0);
  spec.roughness.track_correlation = 0.0;
  const Road independent(spec);
  EXPECT_NE(independent.LeftProfile(), independent.RightProfile());
  // independent phases: the sample correlation over the period is small
  double lr = 0.0, ll = 0.0, rr = 0.0;
  for (std::size_t j = 0; j < independent.LeftProfile().size(); ++j) {
    lr += independent.LeftProfile()[j] * independent.RightProfile()[j];
    ll += independent.LeftProfile()[j] * independent.LeftProfile()[j];
    rr += independent.RightProfile()[j] * independent.RightProfile()[j];
  }
  EXPECT_LT(std::abs(lr / std::sqrt(ll * rr)), 0.9);
  spec.roughness.track_correlation = 1.0;
  const Road identical(spec);
  EXPECT_EQ(identical.LeftProfile(), identical.RightProfile());
  EXPECT_EQ(identical.LeftProfile(), independent.LeftProfile());  // the left stream is shared
  EXPECT_EQ(identical.At(30.0, 2.0).height, identical.At(30.0, -2.0).height);
}

TEST(RoadRoughnessTest, PartialCorrelationMixesTheTracks) {
  // right = ρ·left + sqrt(1 − ρ²)·independent, with the independent track the ρ = 0 right track
  RoadSpec spec = RoughSpec(100.0, 0.02, 0.05, 10.0);
  const Road independent(spec);
  spec.roughness.track_correlation = 0.6;
  const Road mixed(spec);
  for (std::size_t j = 0; j < mixed.RightProfile().size(); j += 97) {
    EXPECT_NEAR(mixed.RightProfile()[j],
                0.6 * independent.LeftProfile()[j] + 0.8 * independent.RightProfile()[j], 1e-15);
  }
}

TEST(RoadFlatTest, HeightIsZeroAndFrictionIsTheBaseValue) {
  const Road flat;
  EXPECT_TRUE(flat.LeftProfile().empty());
  for (double x : {-1e6, -3.0, 0.0, 7.5, 1e6}) {
    for (double y : {-10.0, 0.0, 0.4}) {
      EXPECT_EQ(flat.At(x, y).height, 0.0);
      EXPECT_EQ(flat.At(x, y).mu, 1.0);
      EXPECT_EQ(flat.EnvelopedHeight(x, y, 1.0, 0.0, 0.1, 5), 0.0);
    }
  }
  RoadSpec spec;
  spec.friction.mu = 0.8;
  const Road wet(spec);
  EXPECT_EQ(wet.At(3.0, 1.0).height, 0.0);
  EXPECT_EQ(wet.At(3.0, 1.0).mu, 0.8);
  // both are uniform, and their uniform sample is what every query gives
  for (const Road* road : {&flat, &wet}) {
    ASSERT_TRUE(road->IsUniform());
    for (double x : {-1e6, 0.0, 7.5}) {
      EXPECT_EQ(road->UniformSample().height, road->At(x, -2.0).height);
      EXPECT_EQ(road->UniformSample().mu, road->At(x, -2.0).mu);
    }
  }
}

TEST(RoadFrictionTest, MuSplitAndPatchesWithTheLastPatchWinning) {
  RoadSpec spec;
  spec.friction.mu = 0.9;
  spec.friction.split = true;
  spec.friction.mu_left = 0.2;
  spec.friction.mu_right = 0.7;
  spec.friction.split_y = 0.5;
  spec.friction.split_x_start = 10.0;
  spec.friction.patches.push_back({20.0, 30.0, -2.0, 2.0, 0.3});
  spec.friction.patches.push_back({25.0, 35.0, 0.0, 2.0, 0.1});
  const Road road(spec);
  // before the split starts: the base value on both sides
  EXPECT_EQ(road.At(5.0, 1.0).mu, 0.9);
  EXPECT_EQ(road.At(5.0, -1.0).mu, 0.9);
  // split: y > split_y is left, the line itself is right
  EXPECT_EQ(road.At(10.0, 1.0).mu, 0.2);
  EXPECT_EQ(road.At(15.0, 0.6).mu, 0.2);
  EXPECT_EQ(road.At(15.0, 0.5).mu, 0.7);
  EXPECT_EQ(road.At(15.0, -1.0).mu, 0.7);
  // inside the first patch only
  EXPECT_EQ(road.At(22.0, 0.5).mu, 0.3);
  EXPECT_EQ(road.At(27.0, -0.5).mu, 0.3);
  // inside both: the last one wins
  EXPECT_EQ(road.At(27.0, 0.5).mu, 0.1);
  // half-open bounds: x = 30 is past the first patch, still in the second
  EXPECT_EQ(road.At(30.0, 1.0).mu, 0.1);
  EXPECT_EQ(road.At(30.0, -1.0).mu, 0.7);
  // past both patches, or beside them: the split again
  EXPECT_EQ(road.At(35.0, 1.0).mu, 0.2);
  EXPECT_EQ(road.At(27.0, 2.0).mu, 0.2);
  EXPECT_EQ(road.At(27.0, -2.5).mu, 0.7);
}

// A road whose band holds one bin only: z = A·cos(2π·n·x + φ) with A² = 2·∫_band Gd dn.
struct SingleWave {
  Road road;
  double amplitude;
  double phase;
};

SingleWave MakeSingleWave(double length, double spacing, double n, double half_width) {
  const Road road(RoughSpec(length, spacing, n - half_width, n + half_width));
  const double a2 = 2.0 * Iso8608Gd0(RoadClass::kC) * kN0 * kN0 *
                    (1.0 / (n - half_width) - 1.0 / (n + half_width));
  // phase from the profile's DFT at n
  const std::vector<double>& z = road.LeftProfile();
  std::complex<double> c = 0.0;
  for (std::size_t j = 0; j + 1 < z.size(); ++j) {
    c += z[j] * std::polar(1.0, -2.0 * kPiValue * n * static_cast<double>(j) * spacing);
  }
  c *= 2.0 / static_cast<double>(z.size() - 1);
  EXPECT_NEAR(std::abs(c), std::sqrt(a2), 1e-9 * std::sqrt(a2));
  return SingleWave{road, std::sqrt(a2), std::arg(c)};
}

TEST(RoadEnvelopeTest, FiveSamplesOnAOneMetreWaveAverageToTheDirichletKernel) {
  // n = 1 cycle/m, contact length 0.2 m, 5 samples 0.05 m apart, all on grid nodes: the mean of
  // cos(2πn(x + s_i)) over s_i = −l/2 + i·h is cos(2πnx)·sin(Nπnh)/(N·sin(πnh))
  const double n = 1.0, spacing = 0.01;
  const SingleWave wave = MakeSingleWave(100.0, spacing, n, 0.004);
  const int samples = 5;
  const double l = 0.2, h = l / (samples - 1);
  const double kernel =
      std::sin(samples * kPiValue * n * h) / (samples * std::sin(kPiValue * n * h));
  for (int j = 1000; j < 1200; j += 7) {
    const double x = j * spacing;
    const double point = wave.amplitude * std::cos(2.0 * kPiValue * n * x + wave.phase);
    EXPECT_NEAR(wave.road.At(x, 0.5).height, point, 1e-9 * wave.amplitude);
    EXPECT_NEAR(wave.road.EnvelopedHeight(x, 0.5, 1.0, 0.0, l, samples), kernel * point,
                1e-9 * wave.amplitude);
  }
  // one sample is the point height
  EXPECT_EQ(wave.road.EnvelopedHeight(10.123, 0.5, 1.0, 0.0, l, 1),
            wave.road.At(10.123, 0.5).height);
}

TEST(RoadEnvelopeTest, AWavelengthShorterThanTheContactLengthIsFilteredOut) {
  // wavelength 0.1 m under a 0.35 m contact: the continuous average is sinc(πnl) =
  // sin(3.5π)/(3.5π) = −0.091 of the point amplitude; the Dirichlet kernel of 101 samples is
  // within 0.002 of that (its end samples weigh 1/N, the integral's ends 1/(2·(N − 1))). The linear
  // interpolation between 5 mm nodes of a 0.1 m wave costs sinc²(πnΔx) ≈ 0.992 of it, hence the
  // tolerance of 1 % of the amplitude.
  const double n = 10.0, spacing = 0.005;
  const SingleWave wave = MakeSingleWave(50.0, spacing, n, 0.008);
  const int samples = 101;
  const double l = 0.35, h = l / (samples - 1);
  const double kernel =
      std::sin(samples * kPiValue * n * h) / (samples * std::sin(kPiValue * n * h));
  EXPECT_NEAR(kernel, std::sin(3.5 * kPiValue) / (3.5 * kPiValue), 2e-3);
  double largest = 0.0;
  for (int i = 0; i < 400; ++i) {
    const double x = 10.0 + 0.00123 * i;
    const double point = wave.amplitude * std::cos(2.0 * kPiValue * n * x + wave.phase);
    const double enveloped = wave.road.EnvelopedHeight(x, 0.5, 1.0, 0.0, l, samples);
    EXPECT_NEAR(enveloped, kernel * point, 0.01 * wave.amplitude);
    largest = std::max(largest, std::abs(enveloped));
  }
  EXPECT_LT(largest, 0.12 * wave.amplitude);
}

TEST(RoadEnvelopeTest, DirectionRotatesTheSampleLine) {
  // along y the samples cross the tracks: the mean of the laterally interpolated heights
  RoadSpec spec = RoughSpec(100.0, 0.02, 0.05, 10.0);
  spec.roughness.x_start = -10.0;
  const Road road(spec);
  const double x = 20.0;
  const double expected =
      (road.At(x, -0.2).height + road.At(x, 0.0).height + road.At(x, 0.2).height) / 3.0;
  EXPECT_NEAR(road.EnvelopedHeight(x, 0.0, 0.0, 1.0, 0.4, 3), expected, 1e-15);
}

TEST(RoadProfileTest, HeightRampsInAndOutContinuouslyOverOneMetre) {
  RoadSpec spec = RoughSpec(100.0, 0.02, 0.05, 10.0);
  spec.roughness.x_start = -10.0;
  const Road road(spec);
  const std::vector<double>& z = road.LeftProfile();
  const double y = spec.roughness.track_left_y;
  // flat outside, zero at both ends
  EXPECT_EQ(road.At(-10.0 - 1e-9, y).height, 0.0);
  EXPECT_NEAR(road.At(-10.0 + 1e-9, y).height, 0.0, 1e-12);
  EXPECT_NEAR(road.At(90.0 - 1e-9, y).height, 0.0, 1e-12);
  EXPECT_EQ(road.At(90.0 + 1e-9, y).height, 0.0);
  // ramp 0.5·(1 − cos(π·d/1 m)) at a node 0.5 m in (index 25) and 0.24 m before the end
  EXPECT_NEAR(road.At(-9.5, y).height, 0.5 * z[25], 1e-12);
  EXPECT_NEAR(road.At(89.76, y).height, 0.5 * (1.0 - std::cos(kPiValue * 0.24)) * z[4988], 1e-12);
  // past the ramp: the profile itself
  EXPECT_NEAR(road.At(-8.0, y).height, z[100], 1e-12);
  // continuous: no step larger than the profile's slope allows, across the start
  double previous = road.At(-10.01, y).height;
  for (int i = 1; i <= 200; ++i) {
    const double x = -10.01 + 1e-4 * i;
    const double height = road.At(x, y).height;
    EXPECT_LT(std::abs(height - previous), 5e-5);
    previous = height;
  }
}

TEST(RoadProfileTest, HeightBetweenTracksIsInterpolatedAndHeldBeyond) {
  RoadSpec spec = RoughSpec(100.0, 0.02, 0.05, 10.0);
  spec.roughness.track_left_y = 0.6;
  spec.roughness.track_right_y = -0.4;
  const Road road(spec);
  const std::size_t j = 2000;  // x = 40 m, a node
  const double left = road.LeftProfile()[j], right = road.RightProfile()[j];
  EXPECT_NEAR(road.At(40.0, 0.6).height, left, 1e-12);
  EXPECT_NEAR(road.At(40.0, 3.0).height, left, 1e-12);
  EXPECT_NEAR(road.At(40.0, -0.4).height, right, 1e-12);
  EXPECT_NEAR(road.At(40.0, -7.0).height, right, 1e-12);
  EXPECT_NEAR(road.At(40.0, 0.1).height, 0.5 * (left + right), 1e-12);
  EXPECT_NEAR(road.At(40.0, 0.35).height, 0.75 * left + 0.25 * right, 1e-12);
  // along x: linear between nodes
  EXPECT_NEAR(road.At(40.005, 0.6).height, 0.75 * left + 0.25 * road.LeftProfile()[j + 1], 1e-12);
}

bool HasProblem(const std::vector<std::string>& problems, const std::string& key,
                const std::string& text) {
  for (const std::string& p : problems) {
    if (p.rfind(key + ": ", 0) == 0 && p.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(RoadValidateTest, DefaultsAreValid) {
  RoadSpec spec;
  EXPECT_TRUE(ValidateRoadSpec(spec).empty());
  spec.rough = true;
  EXPECT_TRUE(ValidateRoadSpec(spec).empty());
}

TEST(RoadValidateTest, ReportsEveryProblemAtOnce) {
  RoadSpec spec;
  spec.rough = true;
  RoughnessSpec& r = spec.roughness;
  r.length = -5.0;
  r.sample_spacing = 0.0;
  r.min_wavenumber = 2.0;
  r.max_wavenumber = 1.0;
  r.waviness = 0.0;
  r.track_left_y = -1.0;
  r.track_correlation = 1.5;
  spec.friction.mu = -0.1;
  spec.friction.split = true;
  spec.friction.mu_left = std::nan("");
  spec.friction.patches.push_back({0.0, 1.0, 0.0, 1.0, 0.5});
  spec.friction.patches.push_back({5.0, 5.0, 0.0, 1.0, -1.0});
  const std::vector<std::string> problems = ValidateRoadSpec(spec);
  EXPECT_TRUE(HasProblem(problems, "road.roughness.length", "found -5"));
  EXPECT_TRUE(HasProblem(problems, "road.roughness.sample_spacing", "found 0, expected"));
  EXPECT_TRUE(HasProblem(problems, "road.roughness.max_wavenumber", "more than min_wavenumber"));
  EXPECT_TRUE(HasProblem(problems, "road.roughness.waviness", "found 0"));
  EXPECT_TRUE(HasProblem(problems, "road.roughness.track_left_y", "more than track_right_y"));
  EXPECT_TRUE(HasProblem(problems, "road.roughness.track_correlation", "[0, 1]"));
  EXPECT_TRUE(HasProblem(problems, "road.friction.mu", "found -0.1"));
  EXPECT_TRUE(HasProblem(problems, "road.friction.mu_left", "found nan"));
  EXPECT_TRUE(HasProblem(problems, "road.friction.patches[1].x_max", "more than x_min 5"));
  EXPECT_TRUE(HasProblem(problems, "road.friction.patches[1].mu", "found -1"));
  EXPECT_FALSE(HasProblem(problems, "road.friction.patches[0].mu", ""));
  EXPECT_EQ(problems.size(), 10u) << ::testing::PrintToString(problems);

  // the constructor throws them all
  try {
    const Road road(spec);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), problems.size());
    EXPECT_NE(std::string(e.what()).find("road.friction.patches[1].mu"), std::string::npos);
  }
}

TEST(RoadValidateTest, GridAndBandLimits) {
  RoadSpec spec = RoughSpec(100.0, 0.1, 0.05, 6.0);
  // Nyquist of a 0.1 m grid is 5 cycles/m
  EXPECT_TRUE(
      HasProblem(ValidateRoadSpec(spec), "road.roughness.max_wavenumber", "Nyquist wavenumber 5"));
  spec = RoughSpec(100.0, 0.02, 0.005, 10.0);
  EXPECT_TRUE(HasProblem(ValidateRoadSpec(spec), "road.roughness.min_wavenumber", "1/length"));
  spec = RoughSpec(100.0, 200.0, 0.05, 10.0);
  EXPECT_TRUE(HasProblem(ValidateRoadSpec(spec), "road.roughness.sample_spacing",
                         "at most the length 100"));
  spec = RoughSpec(10000.0, 1e-5, 0.05, 10.0);
  EXPECT_TRUE(HasProblem(ValidateRoadSpec(spec), "road.roughness.sample_spacing", "1e8 samples"));
  spec = RoughSpec(100.0, 0.02, -1.0, 10.0);
  EXPECT_TRUE(HasProblem(ValidateRoadSpec(spec), "road.roughness.min_wavenumber", "found -1"));
  spec = RoughSpec(100.0, 0.02, 0.05, 10.0);
  spec.roughness.road_class = static_cast<RoadClass>(9);
  EXPECT_TRUE(HasProblem(ValidateRoadSpec(spec), "road.roughness.road_class", "A … H"));
  // a flat road does not look at its roughness
  spec.rough = false;
  spec.roughness.length = -1.0;
  EXPECT_TRUE(ValidateRoadSpec(spec).empty());
}

TEST(RoadQueryTest, QueriesAllocateNothing) {
  RoadSpec spec = RoughSpec(100.0, 0.02, 0.05, 10.0);
  spec.friction.split = true;
  spec.friction.patches.push_back({20.0, 30.0, -2.0, 2.0, 0.3});
  const Road road(spec);
  double sink = 0.0;
  const long before = omnisteer::test_support::g_allocation_calls.load();
  for (int i = 0; i < 1000; ++i) {
    const double x = -5.0 + 0.11 * i;
    const RoadSample s = road.At(x, 0.3);
    sink += s.height + s.mu + road.EnvelopedHeight(x, -0.2, 0.8, 0.6, 0.12, 5);
  }
  EXPECT_EQ(omnisteer::test_support::g_allocation_calls.load(), before);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace omnisteer::plant
