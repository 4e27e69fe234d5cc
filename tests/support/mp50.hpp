// 50-digit floats (Boost.Multiprecision) usable in Eigen's dense decompositions: the reference
// arithmetic of the tests that check the library against a high-precision evaluation.
#pragma once

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>

using mp50 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<50>,
                                           boost::multiprecision::et_off>;

// Eigen 3.4's hypot needs NumTraits<T>::infinity(), which Boost 1.74's Eigen traits lack.
// Included before any decomposition runs on mp50, so that its instantiation sees this.
namespace Eigen::internal {
template <>
struct hypot_impl<mp50> {
  using RealScalar = mp50;
  static mp50 run(const mp50& x, const mp50& y) {
    return boost::multiprecision::sqrt(x * x + y * y);
  }
};
}  // namespace Eigen::internal
