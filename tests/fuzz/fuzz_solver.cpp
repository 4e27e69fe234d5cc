// Fuzz target: arbitrary bytes as a parameter set and a gyricity, through validate() and the
// three models' solvers. A set validate() rejects must be rejected by every solver's
// constructor too (ParameterError, nothing else); an accepted one must solve without a crash,
// and every root must be usable with a finite, positive value, in ascending order, or carry
// a status that flags it; the spectrum's status is the worst of its roots'.
//
// Input: byte 0 picks the encoding of each number: even = raw IEEE doubles (NaN, inf,
// subnormals, anything), odd = a signed decade exponent per number from two bytes (10^-40 ..
// 10^40), which reaches the physically meaningful sets far more often. Byte 1 picks the base
// and whether I_z is set. Then 16 parameters and Ω; missing bytes leave the defaults.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/model/parallel.hpp>
#include <perpgyro/solve/model_solver.hpp>

namespace {

using P = perpgyro::Parameters<double>;

[[noreturn]] void fail(const char* what, double gyricity) {
  std::fprintf(stderr, "fuzz_solver: %s (Omega = %.17g)\n", what, gyricity);
  std::abort();
}

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size, bool raw)
      : data_(data), size_(size), raw_(raw) {}
  // The next number, or `fallback` when the input is used up.
  double next(double fallback) {
    if (raw_) {
      if (at_ + 8 > size_) return fallback;
      double x;
      std::memcpy(&x, data_ + at_, 8);
      at_ += 8;
      return x;
    }
    if (at_ + 2 > size_) return fallback;
    const int v = data_[at_] << 8 | data_[at_ + 1];
    at_ += 2;
    const double decade = ((v & 0x7fff) - 16384) / 400.0;  // -40.96 .. 40.96
    return (v & 0x8000 ? -1 : 1) * fallback * std::pow(10.0, decade / 10.0 * (v % 7 == 0 ? 10 : 1));
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
  bool raw_;
};

template <class Solver>
void check(const P& p, double gyricity, bool valid) {
  try {
    const Solver solver(p);
    if (!valid) fail("a solver accepted parameters that validate() rejects", gyricity);
    const auto s = solver.solve(gyricity);
    perpgyro::Status worst = perpgyro::Status::ok;
    double previous = 0;
    for (const auto& r : s.roots) {
      worst = perpgyro::worst(worst, r.status);
      if (!perpgyro::usable(r.status)) continue;
      if (!std::isfinite(r.omega) || !(r.omega > 0)) fail("a usable root is not finite and > 0", gyricity);
      if (r.omega < previous) fail("usable roots out of order", gyricity);
      previous = r.omega;
    }
    if (s.status != worst) fail("the spectrum's status is not the worst of its roots'", gyricity);
  } catch (const perpgyro::ParameterError&) {
    if (valid) fail("a solver rejected parameters that validate() accepts", gyricity);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  Reader in(data + 2, size - 2, data[0] % 2 == 0);
  P p;
  p.base = static_cast<perpgyro::BaseKind>(data[1] % 3);
  for (double* x : {&p.H, &p.a_x, &p.E_x, &p.G_x, &p.L, &p.a_z, &p.E_z, &p.G_z, &p.m, &p.I0,
                    &p.I1, &p.R, &p.h, &p.E_p})
    *x = in.next(*x);
  p.nu_p = in.next(p.nu_p);
  if (data[1] & 0x10) p.I_z = in.next(p.I1);
  const double gyricity = in.next(100.0);
  bool valid = true;
  try {
    p.validate();
  } catch (const perpgyro::ParameterError& e) {
    valid = false;
    if (e.parameter().empty()) fail("a ParameterError without a parameter name", gyricity);
  }
  check<perpgyro::Solver<double>>(p, gyricity, valid);
  check<perpgyro::ExCtbcSolver<double>>(p, gyricity, valid);
  check<perpgyro::ParallelSolver<double>>(p, gyricity, valid);
  return 0;
}
