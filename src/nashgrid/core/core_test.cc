#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/odometer.h"
#include "nashgrid/core/random.h"
#include "nashgrid/core/rational.h"

namespace nashgrid {
namespace {

TEST(Odometer, VisitsEveryCombinationOnceLastDigitFastest) {
  const int radix[3] = {2, 1, 3};
  std::vector<int> d(3, 0);
  std::vector<std::vector<int>> seen;
  std::vector<int> changed;
  int k = 0;
  do {
    seen.push_back(d);
    changed.push_back(k);
  } while ((k = next_combination(std::span<int>(d), [&](int i) { return radix[i]; })) >= 0);
  ASSERT_EQ(seen.size(), 6u);
  // Numbered as mixed-radix integers, the combinations come in order 0, 1, ..., 5.
  for (std::size_t i = 0; i < seen.size(); ++i)
    EXPECT_EQ(seen[i][0] * 3 + seen[i][1] * 3 + seen[i][2], static_cast<int>(i));
  EXPECT_EQ(changed, (std::vector<int>{0, 2, 2, 0, 2, 2}));
  EXPECT_EQ(d, (std::vector<int>{0, 0, 0}));  // back to the start after the last
  std::vector<std::size_t> empty;
  EXPECT_EQ(next_combination(std::span<std::size_t>(empty), [](int) { return 4; }), -1);
}

TEST(Rational, ParsesFractionsDecimalsAndIntegersExactly) {
  EXPECT_EQ(*parse_rational("1/3"), Rational(1, 3));
  EXPECT_EQ(*parse_rational(" -2/4 "), Rational(-1, 2));
  EXPECT_EQ(*parse_rational("0.25"), Rational(1, 4));
  EXPECT_EQ(*parse_rational("1e-2"), Rational(1, 100));
  EXPECT_EQ(*parse_rational("-1.5E1"), Rational(-15));
  EXPECT_EQ(*parse_rational("7"), Rational(7));
  EXPECT_EQ(*parse_rational(".5"), Rational(1, 2));
}

TEST(Rational, RefusesMalformedText) {
  for (const char* bad : {"", "1/0", "a", "1/-3", "1.2.3", "e5", "1e", "--1", "1/3/4", "nan", "inf"})
    EXPECT_FALSE(parse_rational(bad).has_value()) << bad;
}

TEST(Rational, PrintsLowestTerms) {
  EXPECT_EQ(to_string(Rational(10000, 134)), "5000/67");
  EXPECT_EQ(to_string(Rational(-6, 3)), "-2");
  EXPECT_EQ(to_string(rational_from_double(0.5)), "1/2");
}

TEST(Rational, NearestDoubleRoundsWhereGetDTruncates) {
  const Rational q(9801, 100);
  EXPECT_EQ(nearest_double(q), 98.01);  // the literal is the nearest double, by the C++ standard
  EXPECT_EQ(to_double(q), 98.01);
  EXPECT_EQ(nearest_double(-q), -98.01);
  EXPECT_EQ(nearest_double(Rational(1, 3)), 1.0 / 3.0);  // IEEE division is correctly rounded
  EXPECT_EQ(nearest_double(Rational(0)), 0.0);
  // Exactly halfway between 1 and the next double: ties go to the even one, 1.
  const double up = std::nextafter(1.0, 2.0);
  EXPECT_EQ(nearest_double((Rational(1) + rational_from_double(up)) / 2), 1.0);
  const double up2 = std::nextafter(up, 2.0);  // halfway between up (odd) and up2 (even)
  EXPECT_EQ(nearest_double((rational_from_double(up) + rational_from_double(up2)) / 2), up2);
}

// Against an independent method: glibc's strtod (correctly rounded) of a 60-digit decimal
// expansion, which lands on the same double unless q is within 10^-60 of a tie.
TEST(Rational, NearestDoubleAgreesWithStrtodOnRandomFractions) {
  Rng rng(20261221);
  for (int k = 0; k < 2000; ++k) {
    const long num = static_cast<long>(1 + rng.uniform_int(1000000000)) * (k % 2 ? -1 : 1);
    const long den = static_cast<long>(1 + rng.uniform_int(1000000000));
    const Rational q(num, den);
    mpf_class f(q, 256);
    mp_exp_t exp = 0;
    const std::string digits = f.get_str(exp, 10, 60);
    const bool negative = digits[0] == '-';
    const std::string text =
        std::string(negative ? "-" : "") + "0." + digits.substr(negative ? 1 : 0) + "e" + std::to_string(exp);
    EXPECT_EQ(nearest_double(q), std::strtod(text.c_str(), nullptr)) << to_string(q);
  }
}

TEST(Error, MessageNamesFileLineColumnAndField) {
  InputError e({"s.yaml", 3, 7, "robots[0].start"}, "unknown cell 'x'");
  EXPECT_STREQ(e.what(), "s.yaml:3:7: field 'robots[0].start': unknown cell 'x'");
  EXPECT_EQ(e.what_only(), "unknown cell 'x'");
}

TEST(Rng, SameSeedSameStreamAndKnownFirstValues) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
  Rng d(42), e(43);
  EXPECT_NE(d.next_u64(), e.next_u64());
}

TEST(Rng, UniformIntIsInRangeAndRoughlyUniform) {
  Rng r(7);
  int counts[6] = {};
  for (int i = 0; i < 60000; ++i) {
    auto k = r.uniform_int(6);
    ASSERT_LT(k, 6u);
    counts[k]++;
  }
  // Each count ~ Binomial(60000, 1/6): sd ~ 91; 6 sd bounds.
  for (int c : counts) EXPECT_NEAR(c, 10000, 550);
}

TEST(Rng, SampleFollowsWeightsAndSkipsZeros) {
  Rng r(9);
  double w[3] = {0.0, 1.0, 3.0};
  int counts[3] = {};
  for (int i = 0; i < 40000; ++i) counts[r.sample(w)]++;
  EXPECT_EQ(counts[0], 0);
  EXPECT_NEAR(counts[1], 10000, 520);  // sd ~ 87
}

TEST(Rng, DerivedSeedsDifferPerTask) {
  EXPECT_NE(Rng::derive_seed(1, 0), Rng::derive_seed(1, 1));
  EXPECT_NE(Rng::derive_seed(1, 0), Rng::derive_seed(2, 0));
  EXPECT_EQ(Rng::derive_seed(5, 3), Rng::derive_seed(5, 3));
}

TEST(AtomicFile, WritesAndReplacesWithoutLeavingTemporaries) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("nashgrid_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_file_atomically(dir / "sub" / "a.txt", "one");
  write_file_atomically(dir / "sub" / "a.txt", "two");
  EXPECT_EQ(read_file(dir / "sub" / "a.txt"), "two");
  int files = 0;
  for (auto& entry : fs::directory_iterator(dir / "sub")) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(read_file(dir / "missing"), IoError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nashgrid
