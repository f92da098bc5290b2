#include "nashgrid/experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "nashgrid/core/random.h"

namespace nashgrid {

double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  // Continued fraction (Lentz's method) on the side where it converges fast.
  if (x > (a + 1) / (a + b + 2)) return 1 - incomplete_beta(b, a, 1 - x);
  const double lbeta = std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b);
  const double front = std::exp(a * std::log(x) + b * std::log1p(-x) - lbeta) / a;
  const double tiny = 1e-300;
  double f = 1, c = 1, d = 0;
  for (int i = 0; i <= 400; ++i) {
    int m = i / 2;
    double num;
    if (i == 0)
      num = 1;
    else if (i % 2 == 0)
      num = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
    else
      num = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
    d = 1 + num * d;
    if (std::abs(d) < tiny) d = tiny;
    d = 1 / d;
    c = 1 + num / c;
    if (std::abs(c) < tiny) c = tiny;
    double cd = c * d;
    f *= cd;
    if (std::abs(1 - cd) < 1e-15) break;
  }
  return front * (f - 1);
}

namespace {
double student_t_cdf(double t, double df) {
  double x = df / (df + t * t);
  double tail = 0.5 * incomplete_beta(df / 2, 0.5, x);
  return t >= 0 ? 1 - tail : tail;
}
}  // namespace

double student_t_quantile(double p, double df) {
  // Bisection on the monotone CDF: slow but exact to double precision, and only called a
  // few times per summary.
  double lo = -1e4, hi = 1e4;
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanInterval mean_interval95(std::span<const double> x) {
  MeanInterval r;
  r.n = x.size();
  if (x.empty()) {
    r.mean = r.low = r.high = r.sd = std::nan("");  // no data: no number, not 0
    return r;
  }
  double sum = 0;
  for (double v : x) sum += v;
  r.mean = sum / static_cast<double>(x.size());
  r.low = r.high = r.mean;
  if (x.size() < 2) return r;
  double ss = 0;
  for (double v : x) ss += (v - r.mean) * (v - r.mean);
  r.sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
  double half = student_t_quantile(0.975, static_cast<double>(x.size() - 1)) * r.sd /
                std::sqrt(static_cast<double>(x.size()));
  r.low = r.mean - half;
  r.high = r.mean + half;
  return r;
}

MeanInterval bootstrap_mean_interval95(std::span<const double> x, std::uint64_t seed, int resamples) {
  std::vector<double> v;
  for (double d : x)
    if (!std::isnan(d)) v.push_back(d);
  MeanInterval r = mean_interval95(v);  // mean, sd, n; the ends are replaced below
  if (v.size() < 2) return r;
  Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(std::max(resamples, 1)));
  for (double& m : means) {
    double sum = 0;
    for (std::size_t k = 0; k < v.size(); ++k) sum += v[rng.uniform_int(v.size())];
    m = sum / static_cast<double>(v.size());
  }
  std::sort(means.begin(), means.end());
  // The order statistics at 2.5% and 97.5% (nearest rank).
  auto at = [&](double q) {
    auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(means.size())));
    return means[std::min(means.size() - 1, k == 0 ? 0 : k - 1)];
  };
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  r.low = std::clamp(at(0.025), *lo, *hi);
  r.high = std::clamp(at(0.975), *lo, *hi);
  return r;
}

ShareInterval wilson_interval95(std::int64_t k, std::int64_t n) {
  ShareInterval r;
  if (n <= 0) return r;
  const double z = 1.959963984540054;
  double nn = static_cast<double>(n), ph = static_cast<double>(k) / nn;
  double denom = 1 + z * z / nn;
  double centre = (ph + z * z / (2 * nn)) / denom;
  double half = z * std::sqrt(ph * (1 - ph) / nn + z * z / (4 * nn * nn)) / denom;
  r.share = ph;
  r.low = std::max(0.0, centre - half);
  r.high = std::min(1.0, centre + half);
  return r;
}

double geometric_mle(double mean_length) { return mean_length >= 1 ? 1 / mean_length : 1; }

double geometric_pmf(double p, std::int64_t k) {
  if (k < 1) return 0;
  return std::pow(1 - p, static_cast<double>(k - 1)) * p;
}

}  // namespace nashgrid
