#include "shortest.hpp"

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace perpgyro::cli {
namespace {

using u64 = std::uint64_t;
__extension__ typedef unsigned __int128 u128;  // GCC and Clang; -Wpedantic knows no 128 bits

constexpr u128 power_of_ten(int q) {
  u128 p = 1;
  for (int i = 0; i < q; ++i) p *= 10;
  return p;
}

// 10^q for the q the fast route uses (2 .. 21; 10^21 needs more than 64 bits)
struct Powers {
  u128 p[22];
  constexpr Powers() : p{} {
    for (int q = 0; q < 22; ++q) p[q] = power_of_ten(q);
  }
};
constexpr Powers powers;

constexpr u64 ten_to(int n) { return static_cast<u64>(powers.p[n]); }  // n <= 19

constexpr char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// the two digits of v < 100 at out
void two_digits(char* out, std::uint32_t v) {
  std::memcpy(out, digit_pairs + 2 * std::size_t{v}, 2);
}

// four digits of v < 10^4 at out
void four_digits(char* out, std::uint32_t v) {
  two_digits(out, v / 100);
  two_digits(out + 2, v % 100);
}

// the n decimal digits of d (d < 10^n) at out .. out + n: eight at a time from the right,
// each eight as independent fours, straight into out (a scratch buffer read back in wider
// loads than it was written in stalls the load)
void write_digits(char* out, u64 d, int n) {
  char* p = out + n;
  for (; n >= 8; n -= 8) {
    const auto eight = static_cast<std::uint32_t>(d % 100'000'000);
    d /= 100'000'000;
    p -= 8;
    four_digits(p, eight / 10000);
    four_digits(p + 4, eight % 10000);
  }
  auto r = static_cast<std::uint32_t>(d);
  for (; n >= 2; n -= 2) {
    p -= 2;
    two_digits(p, r % 100);
    r /= 100;
  }
  if (n == 1) *--p = static_cast<char>('0' + r);
}

// The exact route for a positive x (docs/output.md §1.2), or nullptr when it does not apply.
char* fast_shortest(char* out, double x) {
  u64 bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>(bits >> 52);
  const u64 fraction = bits & ((u64{1} << 52) - 1);
  const int b = biased - 1023;  // 2^b <= x < 2^(b+1)
  if (b < -10 || b > 52) return nullptr;
  if (b >= 0) {  // 1 <= x < 2^53: an integer is its own digits (a sweep's Omega column)
    const auto u = static_cast<u64>(x);
    // x is exact, its neighbours at most 1 away: no shorter text reads back to it, and with
    // at most four trailing zeros the fixed form is no longer than the scientific
    if (static_cast<double>(u) == x && u % 100000 != 0) {
      int n = ((64 - __builtin_clzll(u)) * 1233) >> 12;  // floor(log10 2^bits)
      n += int{u >= ten_to(n)};                         // u's digit count
      write_digits(out, u, n);
      return out + n;
    }
  }
  const u64 m = fraction | (u64{1} << 52);  // x = m 2^(b-52)
  // in units of 2^(b-54): x = 4m, the rounding interval [4m - lower, 4m + 2]; below a power
  // of two the spacing halves
  const u64 lower = fraction == 0 ? 1 : 2;
  const int s = 54 - b;  // 2 .. 64
  // scale by 10^q so that x 10^q lies in [10^16, 2 10^17): 17 or 18 digits, the interval
  // at least 0.83 wide (when it holds no integer, to_chars decides)
  const int q = 16 - ((b * 78913) >> 18);  // floor(b log10 2), exact for |b| < 1650
  const u128 p10 = powers.p[q];
  const u128 v = static_cast<u128>(4 * m) * p10;
  const u128 lo = v - lower * p10, hi = v + 2 * p10;
  const bool closed = (m & 1) == 0;  // ties round to even: the ends read back to x
  const u128 mask = (static_cast<u128>(1) << s) - 1;  // s <= 64: no overflow
  u64 a = static_cast<u64>(lo >> s), z = static_cast<u64>(hi >> s);
  if ((lo & mask) != 0 || !closed) ++a;    // smallest integer in the interval
  if ((hi & mask) == 0 && !closed) --z;    // largest
  if (a > z) return nullptr;
  // the candidate with the most trailing zeros: fewest digits after the point. Alongside,
  // c = floor(x 10^(q-p)) and what was cut off it, to round x to that level (ties to even)
  u64 c = static_cast<u64>(v >> s);
  const u128 tenths = (v & mask) * 10;                    // x 10^q's first digit after the point ..
  int cut = static_cast<int>(tenths >> s);                 // .. the last digit cut off c
  bool rest = (tenths & mask) != 0;                        // anything below it
  int p = 0;
  for (;;) {
    const u64 a1 = (a + 9) / 10, z1 = z / 10;
    if (a1 > z1) break;
    a = a1;
    z = z1;
    rest = rest || cut != 0;
    cut = static_cast<int>(c % 10);
    c /= 10;
    ++p;
  }
  // the nearest candidate to x; the interval holds x, so a clamp to it is exact
  u64 d = c + ((cut > 5 || (cut == 5 && (rest || (c & 1) != 0))) ? 1 : 0);
  if (d < a) d = a;
  if (d > z) d = z;
  // d has 17 - p or 18 - p digits
  const int n = (d >= ten_to(17 - p) ? 18 : 17) - p, fractional = q - p;
  const int integer = n - fractional;  // digits before the point, <= 0 below 1
  const int fixed = integer > 0 ? (fractional > 0 ? n + 1 : integer) : 2 - integer + n;
  const int scientific = n + (n > 1 ? 1 : 0) + 4;  // e+XX: the exponent is -4 .. 15
  if (scientific < fixed) return nullptr;
  if (fractional < 0) {  // an integer ending in zeros
    write_digits(out, d, n);
    std::memset(out + n, '0', static_cast<std::size_t>(-fractional));
    return out + integer;
  }
  if (integer > 0) {
    write_digits(out + 1, d, n);
    std::memmove(out, out + 1, static_cast<std::size_t>(integer));
    if (fractional == 0) return out + integer;
    out[integer] = '.';
    return out + fixed;
  }
  out[0] = '0';
  out[1] = '.';
  std::memset(out + 2, '0', static_cast<std::size_t>(-integer));
  write_digits(out + 2 - integer, d, n);
  return out + fixed;
}

}  // namespace

char* write_shortest(char* out, double x) {
  if (x > 0 || x < 0) {  // not zero, not NaN
    char* start = out;
    double a = x;
    if (x < 0) {
      *start++ = '-';
      a = -x;
    }
    if (char* end = fast_shortest(start, a)) return end;
  }
  return std::to_chars(out, out + 32, x).ptr;
}

}  // namespace perpgyro::cli
