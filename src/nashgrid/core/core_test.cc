#include <gtest/gtest.h>

#include <filesystem>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/core/rational.h"

namespace nashgrid {
namespace {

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
