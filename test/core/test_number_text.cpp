// util/number_text: the GCC 9/10-safe replacement of floating-point to_chars/from_chars.
#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#if __has_include(<charconv>)
#include <charconv>
#endif

#include "sign_hand/util/number_text.h"

namespace sign_hand::core {
namespace {

double fromBits(std::uint64_t bits) {
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// Doubles that exercise every formatting branch: random bit patterns (all exponents,
// subnormals), short decimals (the common case in model files), powers of ten either side of
// the fixed/scientific switch, and the extremes.
std::vector<double> sampleDoubles() {
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.1,
                           0.5,
                           1e-4,
                           1e-5,
                           1e6,
                           1e7,
                           123456,
                           1234567,
                           1e21,
                           1e22,
                           1e-7,
                           3.14159,
                           100,
                           1000,
                           1e15,
                           1e16,
                           1e17,
                           9.5e-5,
                           2.5e+01,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::lowest(),
                           std::numeric_limits<double>::epsilon()};
  std::mt19937_64 rng(20261217);
  for (int i = 0; i < 30000; ++i) {
    const double x = fromBits(rng());
    if (std::isfinite(x)) v.push_back(x);
  }
  std::uniform_int_distribution<int> digits(1, 9), exponent(-12, 12);
  std::uniform_int_distribution<long long> mantissa(1, 999999999);
  for (int i = 0; i < 30000; ++i) {
    const long long m = mantissa(rng) % static_cast<long long>(std::pow(10, digits(rng)));
    v.push_back(static_cast<double>(m) * std::pow(10.0, exponent(rng)) * (i % 2 ? -1 : 1));
  }
  for (int e = -30; e <= 30; ++e) v.push_back(std::pow(10.0, e));
  return v;
}

TEST(NumberText, RoundTripsExactly) {
  for (double x : sampleDoubles()) {
    const std::string text = formatDouble(x);
    double back = 0.0;
    ASSERT_TRUE(parseDouble(text, &back)) << text;
    ASSERT_EQ(std::memcmp(&back, &x, sizeof x), 0) << text;  // bit for bit, -0 included
  }
}

#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
// Where the standard library has floating-point to_chars (libstdc++ 11+), the text is the
// same byte for byte, so model files written by either build are identical.
TEST(NumberText, MatchesStdToChars) {
  for (double x : sampleDoubles()) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    ASSERT_EQ(formatDouble(x), std::string(buf, r.ptr));
  }
}

TEST(NumberText, ParsesLikeStdFromChars) {
  for (const char* t : {"1", "-2.5", ".5", "5.", "1e10", "1E-3", "-0", "123456789012345678901",
                        "0.30000000000000004", "2.2250738585072014e-308", "4.9e-324"}) {
    double a = 0.0, b = 0.0;
    const auto r = std::from_chars(t, t + std::strlen(t), b);
    ASSERT_EQ(r.ec, std::errc()) << t;
    ASSERT_TRUE(parseDouble(t, &a)) << t;
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << t;
  }
}
#endif

TEST(NumberText, NonFiniteText) {
  EXPECT_EQ(formatDouble(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatDouble(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(formatDouble(std::numeric_limits<double>::quiet_NaN()), "nan");
  double v = 0.0;
  ASSERT_TRUE(parseDouble("inf", &v));
  EXPECT_TRUE(std::isinf(v));
  ASSERT_TRUE(parseDouble("nan", &v));
  EXPECT_TRUE(std::isnan(v));
}

TEST(NumberText, RefusesWhatFromCharsRefuses) {
  for (const char* t : {"", " 1", "1 ", "+1", "0x10", "-0x1p3", "1.5.2", "-", ".", "e5", "1e",
                        "1e400", "-1e400", "abc", "1,5"}) {
    double v = 42.0;
    EXPECT_FALSE(parseDouble(t, &v)) << "'" << t << "'";
    EXPECT_EQ(v, 42.0) << "left untouched on failure: '" << t << "'";
  }
  double v = 42.0;
  EXPECT_FALSE(parseDouble(std::string_view("1\0"
                                            "2",
                                            3),
                           &v))
      << "embedded NUL";
  const std::string long_number = "1." + std::string(200, '0') + "1";
  ASSERT_TRUE(parseDouble(long_number, &v));
  EXPECT_EQ(v, 1.0);
}

TEST(NumberText, PrintfFormsUseAPoint) {
  EXPECT_EQ(formatSignificant(0.123456789, 7), "0.1234568");
  EXPECT_EQ(formatSignificant(-1.5e-9, 7), "-1.5e-09");
  EXPECT_EQ(formatFixed(12.5, 6), "12.500000");
  EXPECT_EQ(formatFixed(1e300, 0).size(), 301u);
}

// A comma-decimal locale, as on a German lab PC: printf writes "0,5", the functions do not.
// Debian's minimal images install no such locale, so a one-category locale (LC_NUMERIC with a
// comma) is compiled with localedef into a temporary LOCPATH, which setlocale reads each call.
bool selectCommaLocale() {
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"})
    if (std::setlocale(LC_NUMERIC, name)) return true;
  char dir[] = "/tmp/sign_hand_locale_XXXXXX";
  if (!mkdtemp(dir)) return false;
  const std::string source = std::string(dir) + "/comma";
  if (FILE* f = std::fopen(source.c_str(), "w")) {
    std::fputs(
        "LC_NUMERIC\ndecimal_point \"<U002C>\"\nthousands_sep \"\"\ngrouping -1\n"
        "END LC_NUMERIC\n",
        f);
    std::fclose(f);
  }
  // -c: write the locale although the other categories are missing (exit status 1 then).
  const std::string cmd =
      "localedef -c -f ANSI_X3.4-1968 -i " + source + " " + dir + "/xx_XX > /dev/null 2>&1";
  (void)std::system(cmd.c_str());
  setenv("LOCPATH", dir, 1);
  return std::setlocale(LC_NUMERIC, "xx_XX") != nullptr;
}

TEST(NumberText, IndependentOfTheProcessLocale) {
  if (!selectCommaLocale()) GTEST_SKIP() << "no comma-decimal locale and no localedef";
  char probe[16];
  std::snprintf(probe, sizeof probe, "%.1f", 0.5);
  EXPECT_STREQ(probe, "0,5") << "the locale really uses a comma";
  EXPECT_EQ(formatDouble(0.5), "0.5");
  EXPECT_EQ(formatDouble(1.25e-7), "1.25e-07");
  EXPECT_EQ(formatSignificant(0.25, 7), "0.25");
  double v = 0.0;
  EXPECT_TRUE(parseDouble("0.5", &v));
  EXPECT_EQ(v, 0.5);
  EXPECT_FALSE(parseDouble("0,5", &v));
  std::setlocale(LC_NUMERIC, "C");
}

}  // namespace
}  // namespace sign_hand::core
