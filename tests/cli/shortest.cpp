// The CSV's numbers (docs/output.md §1): write_shortest against the standard library's own
// shortest form, std::to_chars, an independent implementation, byte for byte; and the text
// read back with std::from_chars.
#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "shortest.hpp"

namespace {

std::string ours(double x) {
  char buf[32];
  return {buf, perpgyro::cli::write_shortest(buf, x)};
}

std::string standard(double x) {
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof buf, x).ptr};
}

double from_bits(std::uint64_t bits) {
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

// counts the x whose text differs from to_chars' or does not read back to x
struct Tally {
  long checked = 0, differ = 0, not_read_back = 0;
  std::string first;
  void operator()(double x) {
    ++checked;
    const std::string a = ours(x), b = standard(x);
    if (a != b && differ++ == 0) first = a + " vs to_chars " + b;
    if (!std::isfinite(x)) return;
    double back = 0;
    const auto r = std::from_chars(a.data(), a.data() + a.size(), back);
    if (r.ec != std::errc() || r.ptr != a.data() + a.size() || std::memcmp(&back, &x, sizeof x) != 0)
      ++not_read_back;
  }
};

}  // namespace

TEST_CASE("write_shortest writes what std::to_chars writes, at random and at the edges") {
  Tally t;
  std::mt19937_64 rng(20261224);
  // random bit patterns over binary exponents -14 .. 55 (the exact route covers -10 .. 52),
  // every third with a run of trailing zero bits (short decimals), both signs
  for (int i = 0; i < 600000; ++i) {
    const auto e = static_cast<std::uint64_t>(1023 - 14 + static_cast<int>(rng() % 70));
    std::uint64_t fraction = rng() & ((std::uint64_t{1} << 52) - 1);
    if (i % 3 == 0) fraction &= ~((std::uint64_t{1} << (rng() % 53)) - 1);
    const double x = from_bits(e << 52 | fraction);
    t(x);
    t(-x);
  }
  // what sweeps write: integers, decimal grids, ratios
  for (int i = 0; i <= 200000; ++i) {
    t(i);
    t(i * 0.001);
    t(i * 0.1);
    t(i / 7.0);
    t(1e6 + i * 1e-3);
  }
  // integers of every length up to 2^53 (their own route), with 0 .. 15 trailing zeros
  for (int i = 0; i < 100000; ++i) {
    std::uint64_t p = 1;
    for (int k = static_cast<int>(rng() % 16); k > 0; --k) p *= 10;
    const std::uint64_t u = (rng() >> (rng() % 64)) & ((std::uint64_t{1} << 53) - 1);
    t(static_cast<double>(u / p * p));
    t(-static_cast<double>(u / p * p));
  }
  // powers of two (the rounding interval halves below them) and of ten, with neighbours
  for (int e = -14; e <= 56; ++e)
    for (double x = std::ldexp(1.0, e), k = 0; k < 8; ++k, x = std::nextafter(x, 1e300)) {
      t(x);
      t(std::nextafter(x, 0.0));
    }
  for (int e = -6; e <= 17; ++e) {
    double up = std::pow(10.0, e), down = up;
    for (int k = 0; k < 20; ++k, up = std::nextafter(up, 1e300), down = std::nextafter(down, 0.0)) {
      t(up);
      t(down);
    }
  }
  // outside the exact route: zeros, tiny, huge, subnormal, infinite
  for (const double x : {0.0, -0.0, 1e-300, 5e-324, 2.2250738585072014e-308, 1e300, 1.7976931348623157e308,
                         9007199254740993.0, 1e22, HUGE_VAL, -HUGE_VAL})
    t(x);
  INFO("first difference: " << t.first);
  CHECK(t.checked > 2'000'000);
  CHECK(t.differ == 0);
  CHECK(t.not_read_back == 0);
}

TEST_CASE("write_shortest picks fixed or scientific notation as the standard says") {
  // the shorter of %f and %e, %f on a tie (C++17 [charconv.to.chars])
  CHECK(ours(123.456) == "123.456");
  CHECK(ours(1000) == "1000");        // 4 characters against 1e+03's 5
  CHECK(ours(1e6) == "1e+06");        // 5 against 1000000's 7
  CHECK(ours(1200000) == "1200000");  // 7 against 1.2e+06's 7: the tie goes to %f
  CHECK(ours(12000000) == "1.2e+07");
  CHECK(ours(0.001) == "0.001");
  CHECK(ours(0.0009) == "9e-04");     // 5 against 0.0009's 6
  CHECK(ours(0.1 + 0.2) == "0.30000000000000004");
  CHECK(ours(-2.5) == "-2.5");
  CHECK(ours(123450000) == "123450000");    // 9 against 1.2345e+08's 10
  CHECK(ours(1234500000) == "1234500000");   // 10 against 10: %f
  CHECK(ours(12345000000) == "1.2345e+10");  // 11 against 10
}
