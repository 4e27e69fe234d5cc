// The CSV written by the perpgyro binary holds exactly the library's values: every number,
// read back, is the same double that Solver::solve returns.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/model/parallel.hpp>
#include <perpgyro/solve/sweep.hpp>
#include <perpgyro/analysis/tip_modes.hpp>
#include <sstream>
#include <string>
#include <vector>

using namespace perpgyro;

namespace {

using Table = std::vector<std::vector<std::string>>;

// Runs `perpgyro ARGS`, returning its exit code and its stdout split into CSV cells.
int run(const std::string& args, Table& rows) {
  const std::string command = std::string("'") + PERPGYRO_CLI + "' " + args;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string out;
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = ::pclose(pipe);
  std::istringstream lines(out);
  rows.clear();
  for (std::string line; std::getline(lines, line);) {
    std::istringstream cells(line);
    rows.emplace_back();
    for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double number(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// Exact equality, NaN equal to NaN.
bool same(double a, double b) { return a == b || (a != a && b != b); }

struct Case {
  std::string args;
  Parameters<double> params;
  Grid<double> grid;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"--omax 400 --step 0.5", {}, {0, 400, 0.5}});
  Parameters<double> log_plate;
  log_plate.base = BaseKind::log_plate;
  log_plate.L = 0.1;
  c.push_back(
      {"--base log-plate --L 0.1 --omin -50 --omax 50 --step 0.25", log_plate, {-50, 50, 0.25}});
  Parameters<double> plate;
  plate.base = BaseKind::circular_plate;
  plate.I_z = 0.5;
  plate.a_x = 0.03;
  plate.nu_p = 0.25;
  plate.E_z = 2e11;
  c.push_back({"--base circular-plate --Iz 0.5 --ax 0.03 --nu 0.25 --Ez 2e11 --omax 3000 --step 3",
               plate,
               {0, 3000, 3}});
  return c;
}

}  // namespace

TEST_CASE("wide CSV values are the library's, bit for bit") {
  for (const Case& c : cases()) {
    INFO("perpgyro sweep " << c.args);
    Table rows;
    REQUIRE(run("sweep " + c.args, rows) == 0);
    REQUIRE(rows.size() == c.grid.size() + 1);
    const Solver<double> solver(c.params);
    const auto swept = sweep(solver, c.grid, 1);  // the library's sweep of the same grid
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < c.grid.size(); ++i) {
      const std::vector<std::string>& row = rows[i + 1];
      REQUIRE(row.size() == 8);
      const Spectrum<double>& s = swept[i];
      bool ok = number(row[0]) == c.grid.at(i) && row[7] == to_string(s.status);
      for (int k = 0; k < Solver<double>::branches; ++k)
        ok = ok && same(number(row[k + 1]), s.roots[k].omega);
      if (!ok && mismatches++ == 0) FAIL_CHECK("first mismatch at Omega = " << row[0]);
    }
    CHECK(mismatches == 0);
  }
}

TEST_CASE("long CSV values are the library's, one row per branch") {
  const Case c = cases()[1];
  Table rows;
  REQUIRE(run("sweep --format long " + c.args, rows) == 0);
  REQUIRE(rows.size() == 6 * c.grid.size() + 1);
  const Solver<double> solver(c.params);
  const auto swept = sweep(solver, c.grid, 1);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < c.grid.size(); ++i) {
    const Spectrum<double>& s = swept[i];
    for (int k = 0; k < Solver<double>::branches; ++k) {
      const std::vector<std::string>& row = rows[1 + 6 * i + k];
      REQUIRE(row.size() == 4);
      mismatches +=
          !(number(row[0]) == c.grid.at(i) && row[1] == std::to_string(k + 1) &&
            same(number(row[2]), s.roots[k].omega) && row[3] == to_string(s.roots[k].status));
    }
  }
  CHECK(mismatches == 0);
}

namespace {

// Mismatches between a table's cells [first, first + N) plus its status cell and the solver.
template <class SolverT>
std::size_t mismatches(const Table& rows, const SolverT& solver, const Grid<double>& grid,
                       std::size_t first, std::size_t status) {
  std::size_t bad = 0;
  const auto swept = sweep(solver, grid, 1);  // the library's sweep of the same grid
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::vector<std::string>& row = rows[i + 1];
    const auto& s = swept[i];
    bool ok = number(row[0]) == grid.at(i) && row[status] == to_string(s.status);
    for (int k = 0; k < SolverT::branches; ++k)
      ok = ok && same(number(row[first + k]), s.roots[k].omega);
    bad += !ok;
  }
  return bad;
}

}  // namespace

TEST_CASE("sweep with the parallel and ex-ctbc models writes their solvers' values") {
  Parameters<double> p;
  p.base = BaseKind::circular_plate;
  p.L = 0.2;
  const Grid<double> grid{-100, 500, 0.5};
  const std::string args = " --base circular-plate --L 0.2 --omin -100 --omax 500 --step 0.5";
  Table rows;
  REQUIRE(run("sweep --model parallel" + args, rows) == 0);
  REQUIRE(rows.size() == grid.size() + 1);
  REQUIRE(rows[0].size() == 7);
  CHECK(mismatches(rows, ParallelSolver<double>(p), grid, 1, 6) == 0);
  REQUIRE(run("sweep --model ex-ctbc" + args, rows) == 0);
  REQUIRE(rows.size() == grid.size() + 1);
  REQUIRE(rows[0].size() == 8);
  CHECK(mismatches(rows, ExCtbcSolver<double>(p), grid, 1, 7) == 0);
}

TEST_CASE("compare writes both models' values in one table") {
  Parameters<double> p;
  p.base = BaseKind::log_plate;
  p.L = 0.1;
  const Grid<double> grid{0, 1600, 2};
  Table rows;
  REQUIRE(run("compare --base log-plate --L 0.1 --step 2", rows) == 0);
  REQUIRE(rows.size() == grid.size() + 1);
  REQUIRE(rows[0].size() == 14);
  CHECK(rows[0][1] == "perpendicular_omega_1");
  CHECK(rows[0][7] == "parallel_omega_1");
  CHECK(rows[0][12] == "perpendicular_status");
  CHECK(rows[0][13] == "parallel_status");
  CHECK(mismatches(rows, Solver<double>(p), grid, 1, 12) == 0);
  CHECK(mismatches(rows, ParallelSolver<double>(p), grid, 7, 13) == 0);
}

namespace {

// The whirl label the library gives a branch, or "undetermined" where its mode is not ok
// (the rule sweep --whirl documents).
template <class ModeT>
std::string library_whirl(const ModeT& m) {
  return m.status == Status::ok ? to_string(m.whirl) : "undetermined";
}

// Checks the whirl_1..whirl_N columns of a wide sweep against `expected(Omega)`.
template <class Expected>
void check_whirl_columns(const Table& rows, int branches, Expected expected) {
  REQUIRE(rows.size() > 1);
  const std::size_t first = rows[0].size() - static_cast<std::size_t>(branches);
  for (int k = 0; k < branches; ++k) REQUIRE(rows[0][first + k] == "whirl_" + std::to_string(k + 1));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double Om = number(rows[i][0]);
    const std::vector<std::string> want = expected(Om);
    for (int k = 0; k < branches; ++k) {
      INFO("Omega " << Om << " branch " << k + 1);
      REQUIRE(rows[i][first + k] == want[k]);
    }
  }
}

}  // namespace

TEST_CASE("sweep --whirl: each label is the library's mode at that Omega") {
  // the library's own route: one solve and one mode per point, no sweep
  Parameters<double> p;
  p.base = BaseKind::circular_plate;
  Table rows;
  REQUIRE(run("sweep --whirl --base circular-plate --omin -200 --omax 200 --step 2.5", rows) == 0);
  REQUIRE(rows.size() == 162);
  const Solver<double> solver(p);
  const ModeShapes<double> shapes(p);
  check_whirl_columns(rows, 6, [&](double Om) {
    std::vector<std::string> out;
    for (const Mode<double>& m : shapes.modes(solver.solve(Om))) out.push_back(library_whirl(m));
    return out;
  });

  Parameters<double> q;
  REQUIRE(run("sweep --whirl --model ex-ctbc --omax 1600 --step 20", rows) == 0);
  const ExCtbcSolver<double> ex_solver(q);
  const auto ex = ex_ctbc_tip_modes(q);
  check_whirl_columns(rows, 6, [&](double Om) {
    std::vector<std::string> out;
    for (const auto& m : ex.modes(ex_solver.solve(Om))) out.push_back(library_whirl(m));
    return out;
  });

  REQUIRE(run("sweep --whirl --model parallel --base log-plate --omax 1600 --step 20", rows) == 0);
  Parameters<double> r;
  r.base = BaseKind::log_plate;
  const ParallelSolver<double> par_solver(r);
  const auto par = parallel_tip_modes(r);
  check_whirl_columns(rows, 5, [&](double Om) {
    std::vector<std::string> out;
    for (const auto& m : par.modes(par_solver.solve(Om))) out.push_back(library_whirl(m));
    return out;
  });
}
