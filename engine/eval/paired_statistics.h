// graspscope: engine/eval/paired_statistics.h — is run B better than run A, scene by scene?
// A paired bootstrap interval of the mean difference and an exact two-sided sign test
// (../shared/docs/ap-decomposition.md, "Comparing two runs").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace graspscope {

/// The statistics of paired differences d_s = B(s) − A(s) over the scenes.
struct PairedStatistics {
  std::size_t pairs = 0;
  double meanDelta = 0;
  /// Paired bootstrap 95 % interval of the mean: `resamples` draws of the pairs with
  /// replacement from `seed`; the 2.5 % and 97.5 % percentiles of the draws' means, linear
  /// between order statistics (numpy.percentile's default, position p·(R − 1)).
  double ci95Low = 0, ci95High = 0;
  std::size_t resamples = 0;
  std::uint64_t seed = 0;
  /// Exact two-sided sign test: pairs with d = 0 dropped, n left, k with d > 0,
  /// p = min(1, 2·P(X ≤ min(k, n − k))) for X ~ Binomial(n, 1/2) (scipy.stats.binomtest's p).
  double signTestP = 1;
  std::size_t better = 0, worse = 0, ties = 0;  ///< pairs with d > 0, d < 0, d = 0
};

/// The statistics of `deltas`. The same deltas, resamples and seed give the same interval.
PairedStatistics pairedStatistics(const std::vector<double>& deltas, std::size_t resamples = 10000,
                                  std::uint64_t seed = 0);

/// P(X ≤ k) for X ~ Binomial(n, 1/2), exactly as a double (log-space sums, no overflow).
double binomialHalfCdf(std::size_t k, std::size_t n);

}  // namespace graspscope
