// graspscope: engine/eval/paired_statistics.cpp
#include "engine/eval/paired_statistics.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace graspscope {

double binomialHalfCdf(std::size_t k, std::size_t n) {
  if (k >= n) return 1.0;
  // Σ_{i ≤ k} C(n, i) / 2^n, each term from lgamma, summed largest-last for accuracy.
  double sum = 0;
  for (std::size_t i = 0; i <= k; ++i)
    sum += std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(i) + 1) -
                    std::lgamma(double(n - i) + 1) - double(n) * std::log(2.0));
  return std::min(1.0, sum);
}

namespace {

// numpy.percentile(values, q) with the default 'linear' method on sorted values.
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double pos = q / 100 * double(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - double(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

PairedStatistics pairedStatistics(const std::vector<double>& deltas, std::size_t resamples,
                                  std::uint64_t seed) {
  PairedStatistics s;
  s.pairs = deltas.size();
  s.resamples = resamples;
  s.seed = seed;
  if (deltas.empty()) return s;
  double sum = 0;
  for (double d : deltas) {
    sum += d;
    if (d > 0)
      ++s.better;
    else if (d < 0)
      ++s.worse;
    else
      ++s.ties;
  }
  const double n = double(deltas.size());
  s.meanDelta = sum / n;
  // The draws: std::mt19937_64 from the seed, an index as the high 64 bits of r · n (no modulo
  // bias worth naming, and the same on every platform, unlike uniform_int_distribution).
  std::mt19937_64 rng(seed);
  std::vector<double> means(resamples);
  for (double& m : means) {
    double t = 0;
    for (std::size_t i = 0; i < deltas.size(); ++i) {
      const auto pick =
          static_cast<std::size_t>((static_cast<unsigned __int128>(rng()) * deltas.size()) >> 64);
      t += deltas[pick];
    }
    m = t / n;
  }
  std::sort(means.begin(), means.end());
  s.ci95Low = percentile(means, 2.5);
  s.ci95High = percentile(means, 97.5);
  const std::size_t used = s.better + s.worse;
  s.signTestP =
      used == 0 ? 1.0 : std::min(1.0, 2 * binomialHalfCdf(std::min(s.better, s.worse), used));
  return s;
}

}  // namespace graspscope
