#pragma once

// Summary statistics of the service benches' samples (bench_services, bench_security): latencies
// in ms, but any unit works. Both take the samples by value (they sort a copy); an empty sample
// gives NaN, which printf shows as "nan" in a table row rather than failing the bench.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace gbc_test {

/// The median of `v` (the mean of the middle two for an even count); NaN when `v` is empty.
inline double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The nearest-rank percentile `p` (in (0, 100], e.g. 99 for p99) of `v`: the smallest sample
/// with at least p % of the samples at or below it; NaN when `v` is empty.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace gbc_test
