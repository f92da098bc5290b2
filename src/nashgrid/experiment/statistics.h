// Small statistics for experiment summaries: mean with a Student-t 95% interval over
// independent runs, a percentile-bootstrap interval of the mean for quantities with a bounded
// range (NashConv >= 0), a Wilson interval for shares, and the maximum-likelihood geometric
// fit of path lengths (the paper's Fig. 7 says they are geometric).
#pragma once

#include <cstdint>
#include <span>

namespace nashgrid {

struct MeanInterval {
  double mean = 0, low = 0, high = 0;  // low = high = mean for one sample; all NaN for none
  double sd = 0;                       // sample standard deviation (n - 1)
  std::size_t n = 0;
};
// mean +- t_{0.975, n-1} sd / sqrt(n).
MeanInterval mean_interval95(std::span<const double> x);

// Percentile bootstrap interval of the mean (Efron & Tibshirani 1993, Sec. 13.3): the 2.5% and
// 97.5% quantiles of the means of `resamples` resamples drawn with replacement. Unlike mean +-
// t sd it never leaves [min x, max x], so a quantity that cannot be negative keeps a lower end
// >= 0 however skewed the sample. Deterministic: the resampling stream is seeded by `seed`.
// NaN entries are dropped; `sd` and `n` are those of the remaining sample.
MeanInterval bootstrap_mean_interval95(std::span<const double> x, std::uint64_t seed = 0,
                                       int resamples = 4000);

// Quantile of Student's t distribution with `df` degrees of freedom (df >= 1), 0 < p < 1.
double student_t_quantile(double p, double df);
// Regularised incomplete beta function I_x(a, b).
double incomplete_beta(double a, double b, double x);

// Wilson score interval for k successes in n trials at 95%.
struct ShareInterval {
  double share = 0, low = 0, high = 0;
};
ShareInterval wilson_interval95(std::int64_t k, std::int64_t n);

// Geometric distribution on {1, 2, ...}: P(L = k) = (1 - p)^(k-1) p; the MLE is p = 1/mean.
double geometric_mle(double mean_length);
double geometric_pmf(double p, std::int64_t k);

}  // namespace nashgrid
