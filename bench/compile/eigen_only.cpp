// The yardstick of bench/compile_time.sh: a file that includes only <Eigen/Dense> and runs a
// 6x6 eigensolver.
#include <cstdio>

#include <Eigen/Dense>

int main() {
  const Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Random();
  const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> es(a);
  std::printf("%g\n", es.eigenvalues().cwiseAbs().maxCoeff());
  return 0;
}
