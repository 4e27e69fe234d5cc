// perpgyro._core, the Python extension: the library's solvers over NumPy arrays. It converts
// and checks the arguments, releases the GIL and calls the library; the documented API is the
// pure-Python layer over it (perpgyro/__init__.py). Keywords are the parameter table's options
// with '-' as '_', so that a row added to the table is a keyword here too.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/analysis/massive_asymptotes.hpp>
#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/analysis/crossings.hpp>
#include <perpgyro/analysis/massive_sensitivity.hpp>
#include <perpgyro/analysis/sensitivity.hpp>
#include <perpgyro/analysis/massive_critical.hpp>
#include <perpgyro/analysis/massive_fields.hpp>
#include <perpgyro/analysis/massive_modes.hpp>
#include <perpgyro/analysis/tip_modes.hpp>
#include <perpgyro/sweep.hpp>
#include <perpgyro/version.hpp>
#include <string>
#include <utility>
#include <vector>

#include "csv.hpp"
#include "options.hpp"

namespace py = pybind11;

namespace perpgyro::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Grid points per block of a sweep: whole continuation runs, so that a block's first point
// starts a run exactly as in solve_range, and the buffer of spectra stays small.
constexpr std::size_t block = 64 * detail::continuation_run;

std::string keyword(const char* option) {
  std::string k(option);
  std::replace(k.begin(), k.end(), '-', '_');
  return k;
}

// The table's keywords, in its order, formed once: a study parses every set's keywords, and
// their strings would otherwise be rebuilt for every one.
const std::vector<std::string>& table_keywords() {
  static const std::vector<std::string> table = [] {
    std::vector<std::string> k;
    k.reserve(parameter_table<double>.size());
    for (const ParameterSpec<double>& s : parameter_table<double>) k.push_back(keyword(s.option));
    return k;
  }();
  return table;
}

std::vector<std::string> keywords() {
  std::vector<std::string> k = {"model", "base", "side"};
  k.insert(k.end(), table_keywords().begin(), table_keywords().end());
  return k;
}

// The table's row of a keyword, or nullptr.
const ParameterSpec<double>* keyword_row(const std::string& key) {
  const std::vector<std::string>& table = table_keywords();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (key == table[i]) return &parameter_row<double>(static_cast<int>(i));
  return nullptr;
}

// The library's message with every parameter named by its keyword.
std::string keyword_message(const ParameterError& e) {
  return e.message([](const std::string& member) {
    const ParameterSpec<double>* s = find_parameter(member);
    return s ? keyword(s->option) : member;
  });
}

std::string type_name(py::handle v) { return py::str(py::type::handle_of(v).attr("__name__")); }

// A number, finite: as the tool's parsing of an option, "<key> (<what>) must be a finite
// number, got inf". A float (NumPy's float64 is one) is taken at once; anything else is
// converted as Python does, except booleans: bool is an int to Python, never a length or a
// modulus to a user.
template <class What>
double real(const std::string& key, What&& what, py::handle v) {
  double x = 0;
  if (PyFloat_Check(v.ptr())) {
    x = PyFloat_AS_DOUBLE(v.ptr());
  } else {
    const bool boolean =
        py::isinstance<py::bool_>(v) ||
        (py::hasattr(v, "dtype") && py::str(v.attr("dtype").attr("kind")).cast<std::string>() == "b");
    x = boolean ? -1 : PyFloat_AsDouble(v.ptr());
    if (boolean || (x == -1 && PyErr_Occurred())) {
      PyErr_Clear();
      throw py::type_error(key + " must be a real number, got " + type_name(v));
    }
  }
  if (!std::isfinite(x))
    throw py::value_error(key + " (" + what() + ") must be a finite number, got " + cli::shortest(x));
  return x;
}

std::string text(const std::string& key, py::handle v) {
  if (!py::isinstance<py::str>(v)) throw py::type_error(key + " must be a str, got " + type_name(v));
  return v.cast<std::string>();
}

std::string choices(const std::vector<std::string>& names, const char* separator = "|") {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : separator) + n;
  return s;
}

// One parameter set: the model and its Parameters.
struct Setup {
  Model model = Model::perpendicular;
  Parameters<double> params;
};

// The set given by keywords. Unknown keywords and wrong types raise TypeError; values out of
// range raise ValueError (ParameterError) with the tool's check (check_parameters).
Setup setup_from(const py::dict& kw) {
  Setup s;
  std::optional<double> side;
  bool sides = false;
  for (const auto& item : kw) {
    if (!py::isinstance<py::str>(item.first)) throw py::type_error("parameter names must be str");
    const std::string key = item.first.cast<std::string>();
    if (item.second.is_none()) continue;  // the default
    if (key == "model") {
      const std::string name = text(key, item.second);
      const std::optional<Model> m = parse_model(name);
      const std::vector<std::string>& names = cli::model_names();
      if (!m)
        throw py::value_error("model must be " + choices(names) + ", got '" + name + "'" +
                              cli::suggestion(name, names));
      s.model = *m;
    } else if (key == "base") {
      const std::string name = text(key, item.second);
      const std::optional<BaseKind> b = parse_base(name);
      const std::vector<std::string>& names = cli::base_names();
      if (!b)
        throw py::value_error("base must be " + choices(names) + ", got '" + name + "'" +
                              cli::suggestion(name, names));
      s.params.base = *b;
    } else if (key == "side") {
      side = real(key, [] { return std::string("plate side [m]"); }, item.second);
    } else {
      const ParameterSpec<double>* spec = keyword_row(key);
      if (!spec)
        throw py::type_error("unexpected keyword argument '" + key + "'" +
                             cli::suggestion(key, keywords()));
      spec->set(s.params, real(key, [spec] { return spec->described(); }, item.second));
      sides = sides || key == "side_y" || key == "side_z";
    }
  }
  if (side) {
    if (sides) throw py::value_error("side sets both side_y and side_z; give either side or those");
    s.params.side_y = s.params.side_z = *side;
  }
  return s;
}

void check(const Setup& s) {
  try {
    cli::check_parameters(s.params);
  } catch (const ParameterError& e) {
    throw py::value_error(keyword_message(e));
  }
}

// A 1-D array of finite gyricities.
Array gyricities(const Array& omega, const char* name = "Omega") {
  if (omega.ndim() != 1)
    throw py::value_error(std::string(name) + " must be 1-D, got " + std::to_string(omega.ndim()) +
                          " dimensions");
  const double* p = omega.data();
  for (py::ssize_t i = 0; i < omega.size(); ++i)
    if (!std::isfinite(p[i]))
      throw py::value_error(std::string(name) + " must be finite, got " + cli::shortest(p[i]) +
                            " at index " + std::to_string(i));
  return omega;
}

#if defined(_OPENMP)
// The threads of a parallel region: `threads`, or all cores for 0 (as solve_points counts).
int thread_count(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }
#endif

int branches(Model m) {
  return visit_model(m, [](auto model) { return ModelTraits<decltype(model)::value>::dofs; });
}

// The N lowest branches of the spectra of gyricity[0 .. n) copied out: ω (NaN where unusable,
// as in the CSV), the roots' and the points' status codes (the point's: its N roots' worst, as
// the tool's --n-branches). Blocks of whole runs: solve_points' results, bit for bit.
template <class SolverT>
void sweep_into(const SolverT& solver, const double* gyricity, std::size_t n, int N,
                double* omega, std::int8_t* root_status, std::int8_t* status, int threads,
                std::vector<typename SolverT::spectrum_type>& buf) {
  const auto columns = static_cast<std::size_t>(N);
  buf.resize(std::min(block, n));
  for (std::size_t first = 0; first < n; first += block) {
    const std::size_t count = std::min(block, n - first);
    solve_points(solver, gyricity + first, count, buf.data(), threads);
    for (std::size_t i = 0; i < count; ++i) {
      const cli::RootsView v = cli::first_branches(cli::view(buf[i]), N);
      const std::size_t row = first + i;
      status[row] = static_cast<std::int8_t>(v.status);
      for (std::size_t k = 0; k < columns; ++k) {
        omega[row * columns + k] = usable(v.roots[k].status) ? v.roots[k].omega : nan;
        root_status[row * columns + k] = static_cast<std::int8_t>(v.roots[k].status);
      }
    }
  }
}

// Beams with mass are solved for the perpendicular and parallel models (docs/equations.md
// §26.11).
void check_model_with_mass(const Setup& s) {
  if (s.model == Model::parallel && s.params.rho_z != 0)
    throw py::value_error("rho_z = " + cli::shortest(s.params.rho_z) +
                          ": the parallel gyroscope has no Z-beam, so rho_z must be 0");
  if (s.params.massless_beams() || s.model == Model::perpendicular || s.model == Model::parallel)
    return;
  throw py::value_error("beams with mass (rho_x, rho_z) are solved for model='perpendicular' and 'parallel'"
                          " (the Ex-CTBC model's tip conditions carry the spinner along a massless "
                          "Z-beam), got '" + std::string(to_string(s.model)) + "'");
}

// critical and modes with beams with mass: n_branches (0: the default six) only with a
// density. Whether the beams have mass.
bool check_branches_with_mass(const Setup& s, int n_branches, const char* massless_gives) {
  const bool massive = !s.params.massless_beams();
  if (n_branches != 0 && !massive)
    throw py::value_error(std::string("n_branches is for beams with mass (rho_x, rho_z); "
                                      "massless beams give ") + massless_gives);
  check_model_with_mass(s);
  if (n_branches < 0 || n_branches > max_massive_branches)
    throw py::value_error("n_branches must be an integer in [1, 200], got " +
                          std::to_string(n_branches));
  return massive;
}

using Status8 = py::array_t<std::int8_t>;

// n_branches: the tool's --n-branches (0: its default, every branch of a massless model, six
// with mass).
py::tuple sweep(const Array& omega_in, const py::dict& kw, int threads, int n_branches) {
  const Setup s = setup_from(kw);
  check(s);
  const Array omega = gyricities(omega_in);
  const auto n = static_cast<std::size_t>(omega.size());
  const bool massive = !s.params.massless_beams();
  const int all = branches(s.model);
  if (n_branches < 0 || n_branches > max_massive_branches)
    throw py::value_error("n_branches must be an integer in [1, 200], got " +
                          std::to_string(n_branches));
  check_model_with_mass(s);
  if (!massive && n_branches > all)
    throw py::value_error("n_branches = " + std::to_string(n_branches) + ": massless beams have " +
                          std::to_string(all) + " branches (model '" + to_string(s.model) +
                          "'), so it must be in [1, " + std::to_string(all) +
                          "]; more need beams with mass (rho_x, rho_z)");
  const int N = n_branches > 0 ? n_branches : massive ? default_massive_branches_of(s.model) : all;
  py::array_t<double> out({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(N)});
  Status8 roots({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(N)});
  Status8 status(static_cast<py::ssize_t>(n));
  double* o = out.mutable_data();
  std::int8_t* r = roots.mutable_data();
  std::int8_t* st = status.mutable_data();
  const double* g = omega.data();
  {
    py::gil_scoped_release free;  // the plate solve and the sweep touch no Python object
    if (massive) {
      const MassiveBranches<double> solver(s.params, N, SolverOptions{}, s.model);
      std::vector<MassiveSpectrum<double>> buf;
      sweep_into(solver, g, n, N, o, r, st, threads, buf);
    } else {
      visit_model(s.model, [&](auto model) {
        const ModelSolver<double, decltype(model)::value> solver(s.params);
        std::vector<typename decltype(solver)::spectrum_type> buf;
        sweep_into(solver, g, n, N, o, r, st, threads, buf);
      });
    }
  }
  return py::make_tuple(out, roots, status);
}

// Many parameter sets on one gyricity grid: every set's sweep on one thread (the sets are the
// parallel work), results as sweep() gives them set by set, the N lowest branches (n_branches,
// 0: the model's count). A set out of range gets NaN rows, status failed, and its message;
// unknown keywords and wrong types raise at once. Sets with beams with mass are solved as
// sweep() solves them (MassiveBranches), the massless ones by the model's solver.
py::tuple study(const Array& omega_in, const py::list& sets, const py::dict& common, int threads,
                int n_branches) {
  const Array omega = gyricities(omega_in);
  const auto n = static_cast<std::size_t>(omega.size());
  const auto count = static_cast<std::size_t>(sets.size());
  const Setup base = setup_from(common);
  if (n_branches < 0 || n_branches > max_massive_branches)
    throw py::value_error("n_branches must be an integer in [1, 200], got " +
                          std::to_string(n_branches));
  const int all = branches(base.model);
  const int N = n_branches > 0 ? n_branches : all;
  std::vector<std::optional<Setup>> setups(count);
  std::vector<std::string> errors(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (!py::isinstance<py::dict>(sets[i]))
      throw py::type_error("study: set " + std::to_string(i) + " must be a dict, got " +
                           type_name(sets[i]));
    py::dict kw;
    for (const auto& item : common) kw[item.first] = item.second;
    for (const auto& item : sets[i].cast<py::dict>()) kw[item.first] = item.second;
    Setup s = setup_from(kw);
    if (s.model != base.model)
      throw py::value_error("study: set " + std::to_string(i) + " has model " +
                            to_string(s.model) + ", the others " + to_string(base.model) +
                            "; one model per study (its branch count shapes the arrays)");
    try {
      cli::check_parameters(s.params);
      check_model_with_mass(s);
      if (s.params.massless_beams() && N > all)
        throw py::value_error("n_branches = " + std::to_string(N) + ": massless beams have " +
                              std::to_string(all) + " branches (model '" + to_string(s.model) +
                              "'); more need beams with mass (rho_x, rho_z)");
      setups[i] = s;
    } catch (const ParameterError& e) {
      errors[i] = keyword_message(e);
    } catch (const py::value_error& e) {
      errors[i] = e.what();
    }
  }
  const auto sn = static_cast<py::ssize_t>(count), pn = static_cast<py::ssize_t>(n);
  py::array_t<double> out({sn, pn, static_cast<py::ssize_t>(N)});
  Status8 roots({sn, pn, static_cast<py::ssize_t>(N)});
  Status8 status({sn, pn});
  double* o = out.mutable_data();
  std::int8_t* r = roots.mutable_data();
  std::int8_t* st = status.mutable_data();
  const double* g = omega.data();
  {
    py::gil_scoped_release free;
    visit_model(base.model, [&](auto model) {
      using SolverT = ModelSolver<double, decltype(model)::value>;
      const long long sets_n = static_cast<long long>(count);
#if defined(_OPENMP)
#pragma omp parallel num_threads(thread_count(threads))
#endif
      {
        std::vector<typename SolverT::spectrum_type> buf;
        std::vector<MassiveSpectrum<double>> massive_buf;
#if defined(_OPENMP)
#pragma omp for schedule(dynamic)
#endif
        for (long long i = 0; i < sets_n; ++i) {
          const auto k = static_cast<std::size_t>(i);
          double* oi = o + k * n * N;
          std::int8_t* ri = r + k * n * N;
          std::int8_t* si = st + k * n;
          if (setups[k] && n > 0) {  // no points: the sets are only checked
            try {
              const Parameters<double>& q = setups[k]->params;
              if (q.massless_beams()) {
                const SolverT solver(q);
                sweep_into(solver, g, n, N, oi, ri, si, 1, buf);
              } else {
                const MassiveBranches<double> solver(q, N, SolverOptions{}, base.model);
                sweep_into(solver, g, n, N, oi, ri, si, 1, massive_buf);
              }
              continue;
            } catch (const std::exception& e) {  // validated: only an internal failure lands here
              errors[k] = e.what();
            }
          }
          std::fill(oi, oi + n * N, nan);
          std::fill(ri, ri + n * N, static_cast<std::int8_t>(Status::failed));
          std::fill(si, si + n, static_cast<std::int8_t>(Status::failed));
        }
      }
    });
  }
  py::list messages;
  for (const std::string& e : errors) messages.append(e.empty() ? py::object(py::none()) : py::str(e));
  return py::make_tuple(out, roots, status, messages);
}

// dω_k/dp at every point of a sweep, (n, N, names): NaN where the root is multiple or unusable.
py::array_t<double> sensitivity(const Array& omega_in, const std::vector<std::string>& names,
                                const py::dict& kw, int threads, int n_branches) {
  const Setup s = setup_from(kw);
  check(s);
  // with mass: docs/equations.md §26.12
  const bool massive = check_branches_with_mass(s, n_branches, "every branch");
  if (is_polygon_plate(s.params.base))
    throw py::value_error(std::string("sensitivity is available on the clamped, log-plate and "
                                      "circular-plate bases, not on ") + to_string(s.params.base));
  // each differentiable parameter by its keyword, and the gyricity as Omega
  std::vector<std::string> known;
  std::vector<Sensitivity> all;
  for (int i = 0; i < sensitivity_count; ++i) {
    const auto x = static_cast<Sensitivity>(i);
    const ParameterSpec<double>* p = sensitivity_parameter(x);
    if (!(massive ? has_massive_sensitivity(x) : has_sensitivity(x))) continue;
    if (!in_model(x, s.model)) continue;  // the parallel gyroscope has no Z-beam
    known.push_back(p ? keyword(p->option) : "Omega");
    all.push_back(x);
  }
  std::vector<Sensitivity> list;
  for (const std::string& name : names) {
    const auto at = std::find(known.begin(), known.end(), name);
    bool absent = false;  // a parameter of the perpendicular model only
    for (int i = 0; i < sensitivity_count; ++i) {
      const auto x = static_cast<Sensitivity>(i);
      absent = absent || (!in_model(x, s.model) && name == keyword(sensitivity_parameter(x)->option));
    }
    if (absent)
      throw py::value_error("sensitivity: '" + name + "' is not a parameter of the parallel "
                            "gyroscope (it has no Z-beam and no junction); one of " +
                            choices(known, ", "));
    if (at == known.end())
      throw py::value_error("sensitivity: unknown parameter '" + name + "'; one of " +
                            choices(known, ", ") + cli::suggestion(name, known));
    list.push_back(all[static_cast<std::size_t>(at - known.begin())]);
  }
  const Array omega = gyricities(omega_in);
  const auto n = static_cast<std::size_t>(omega.size());
  const int N = massive ? (n_branches > 0 ? n_branches : default_massive_branches_of(s.model))
                        : branches(s.model);
  py::array_t<double> out({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(N),
                           static_cast<py::ssize_t>(list.size())});
  double* o = out.mutable_data();
  const double* g = omega.data();
  if (massive) {
    py::gil_scoped_release free;
    const MassiveBranches<double> solver(s.params, N, SolverOptions{}, s.model);
    std::vector<MassiveSpectrum<double>> sp(n);
    solve_points(solver, g, n, sp.data(), threads);
    const long long nn = static_cast<long long>(n);
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic) num_threads(thread_count(threads))
#endif
    for (long long i = 0; i < nn; ++i) {
      const MassiveSpectrum<double>& x = sp[static_cast<std::size_t>(i)];
      for (int k = 0; k < N; ++k) {
        const Root<double>& r = x.roots[static_cast<std::size_t>(k)];
        const RootSensitivity<double> d =
            massive_sensitivity(solver.solver(), r.omega, x.gyricity, r.status, r.multiplicity);
        for (std::size_t p = 0; p < list.size(); ++p)
          o[(static_cast<std::size_t>(i) * N + k) * list.size() + p] =
              usable(d.status) ? d[list[p]] : nan;
      }
    }
    return out;
  }
  {
    py::gil_scoped_release free;
    visit_model(s.model, [&](auto model) {
      using SolverT = ModelSolver<double, decltype(model)::value>;
      constexpr int NB = SolverT::branches;
      const SolverT solver(s.params);
      const SensitivitySolver<SolverT> sens(solver);
      std::vector<typename SolverT::spectrum_type> sp(n);
      solve_points(solver, g, n, sp.data(), threads);
      const long long nn = static_cast<long long>(n);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) num_threads(thread_count(threads))
#endif
      for (long long i = 0; i < nn; ++i) {
        const auto d = sens.at(sp[static_cast<std::size_t>(i)]);
        for (int k = 0; k < NB; ++k)
          for (std::size_t p = 0; p < list.size(); ++p)
            o[(static_cast<std::size_t>(i) * NB + k) * list.size() + p] =
                usable(d[k].status) ? d[k][list[p]] : nan;
      }
    });
  }
  return out;
}

// Every crossing of each order: rows (order, branch, Omega, omega, status).
py::dict critical(const std::vector<double>& orders, const py::dict& kw, int n_branches) {
  const Setup s = setup_from(kw);
  check(s);
  for (double k : orders)
    if (!(k > 0) || !std::isfinite(k))
      throw py::value_error("orders must be finite and > 0, got " + cli::shortest(k));
  const bool massive = check_branches_with_mass(s, n_branches, "the crossings of every branch");
  std::vector<double> order, gyricity, omega;
  std::vector<int> branch, status;
  std::vector<std::string> missing;
  {
    py::gil_scoped_release free;
    if (massive) {  // docs/equations.md §26.7: the count on each line
      const MassiveSolver<double> solver(s.params, SolverOptions{}, s.model);
      const int n = n_branches > 0 ? n_branches : default_massive_branches_of(s.model);
      for (double k : orders) {
        const MassiveCriticalSpeeds<double> cs = massive_critical_speeds(solver, k, n);
        for (const CriticalSpeed<double>& c : cs.crossings) {
          order.push_back(k);
          branch.push_back(c.branch);
          gyricity.push_back(usable(c.status) ? c.gyricity : nan);
          omega.push_back(usable(c.status) ? c.omega : nan);
          status.push_back(static_cast<int>(c.status));
        }
        // a branch left above the line: the tool's note, as one word per order
        missing.emplace_back(cs.above.empty() ? "none" : "above_line");
      }
    } else visit_model(s.model, [&](auto model) {
      const ModelSolver<double, decltype(model)::value> solver(s.params);
      for (double k : orders) {
        const auto cs = critical_speeds(solver, k);
        for (int i = 0; i < cs.count; ++i) {
          const auto& c = cs.crossings[i];
          order.push_back(k);
          branch.push_back(c.branch);
          gyricity.push_back(usable(c.status) ? c.gyricity : nan);
          omega.push_back(usable(c.status) ? c.omega : nan);
          status.push_back(static_cast<int>(c.status));
        }
        missing.emplace_back(to_string(cs.missing));
      }
    });
  }
  py::dict d;
  d["order"] = py::array_t<double>(static_cast<py::ssize_t>(order.size()), order.data());
  d["branch"] = py::array_t<int>(static_cast<py::ssize_t>(branch.size()), branch.data());
  d["Omega"] = py::array_t<double>(static_cast<py::ssize_t>(gyricity.size()), gyricity.data());
  d["omega"] = py::array_t<double>(static_cast<py::ssize_t>(omega.size()), omega.data());
  d["status"] = py::array_t<int>(static_cast<py::ssize_t>(status.size()), status.data());
  d["missing"] = missing;
  return d;
}

// The high-spin asymptotes as the `asymptotes` command gives them, per row: with beams with
// mass branches 1..N, then the nutation, branch 0 (it has no one branch, docs/equations.md
// §26.10), its correction NaN.
py::dict asymptotes_of(const py::dict& kw, int n_branches) {
  const Setup s = setup_from(kw);
  check(s);
  const bool massive = check_branches_with_mass(s, n_branches, "the asymptotes of every branch");
  py::dict d;
  std::vector<std::string> kind;
  std::vector<int> branch;
  std::vector<double> coefficient, correction;
  if (massive) {
    const int n = n_branches > 0 ? n_branches : default_massive_branches_of(s.model);
    std::optional<MassiveAsymptotes<double>> a;
    {
      py::gil_scoped_release free;
      a.emplace(massive_asymptotes(MassiveSolver<double>(s.params, s.model), n));
    }
    for (int k = 0; k < n; ++k) {
      const bool good = usable(a->status[k]);
      kind.emplace_back(k == 0 ? "precession" : "locked");
      branch.push_back(k + 1);
      coefficient.push_back(!good ? nan : k == 0 ? a->precession : a->locked[k - 1]);
      correction.push_back(good ? a->correction[k] : nan);
    }
    kind.emplace_back("nutation");
    branch.push_back(0);
    coefficient.push_back(a->nutation_slope);
    correction.push_back(a->nutation_correction);
    d["nutation_offset"] = nan;
  } else {
    visit_model(s.model, [&](auto model) {
      using SolverT = ModelSolver<double, decltype(model)::value>;
      constexpr int N = SolverT::branches;
      std::optional<SolverT> solver;
      {
        py::gil_scoped_release free;
        solver.emplace(s.params);
      }
      const auto a = asymptotes(*solver);
      for (int k = 0; k < N; ++k) {
        kind.emplace_back(k == 0 ? "precession" : k == N - 1 ? "nutation" : "locked");
        branch.push_back(k + 1);
        coefficient.push_back(k == 0 ? a.precession : k == N - 1 ? a.nutation_slope : a.locked[k - 1]);
        correction.push_back(a.correction[k]);
      }
      d["nutation_offset"] = a.nutation_offset;
    });
  }
  const auto rows = static_cast<py::ssize_t>(kind.size());
  d["kind"] = kind;
  d["branch"] = py::array_t<int>(rows, branch.data());
  d["coefficient"] = py::array_t<double>(rows, coefficient.data());
  d["correction"] = py::array_t<double>(rows, correction.data());
  return d;
}

py::dict springs(const py::dict& kw) {
  const Setup s = setup_from(kw);
  check(s);
  BaseSprings<long double> b;
  {
    py::gil_scoped_release free;
    b = base_springs(detail::cast_parameters<long double>(s.params));
  }
  py::dict d;
  d["clamped"] = b.clamped;
  d["k_axial"] = static_cast<double>(b.k_axial);
  d["k_tilt_y"] = static_cast<double>(b.k_tilt_y);
  d["k_tilt_z"] = static_cast<double>(b.k_tilt_z);
  d["error_axial"] = static_cast<double>(b.error_axial);
  d["error_tilt_y"] = static_cast<double>(b.error_tilt_y);
  d["error_tilt_z"] = static_cast<double>(b.error_tilt_z);
  d["status"] = static_cast<int>(b.status);
  return d;
}

// The columns of `perpgyro modes` that every model has, by the tool's rules: a mode without a
// vector (a root not usable, or multiple) has NaN and undetermined where the tool writes them.
struct ModeColumns {
  std::vector<int> branch, status, sense;
  std::vector<double> omega, ellipticity, residual, axis_ellipticity;
  std::vector<std::string> whirl, axis_whirl;
  std::vector<std::complex<double>> tip;  // branch-major, dofs per branch

  template <class M>
  void add(const M& m, bool has, int dofs) {
    branch.push_back(m.branch);
    omega.push_back(usable(m.status) ? m.omega : nan);
    whirl.emplace_back(to_string(has ? m.whirl : Whirl::undetermined));
    ellipticity.push_back(has ? m.tip_orbit.ellipticity : nan);
    residual.push_back(m.residual);
    status.push_back(static_cast<int>(m.status));
    sense.push_back(m.tip_orbit.sense);
    axis_whirl.emplace_back(to_string(has ? m.axis_whirl : Whirl::undetermined));
    axis_ellipticity.push_back(has ? m.axis_orbit.ellipticity : nan);
    for (int i = 0; i < dofs; ++i) tip.push_back(m.tip(i));
  }
  void into(py::dict& d, int dofs) const {
    const auto n = static_cast<py::ssize_t>(branch.size());
    d["branch"] = py::array_t<int>(n, branch.data());
    d["omega"] = py::array_t<double>(n, omega.data());
    d["whirl"] = whirl;
    d["ellipticity"] = py::array_t<double>(n, ellipticity.data());
    d["residual"] = py::array_t<double>(n, residual.data());
    d["status"] = py::array_t<int>(n, status.data());
    d["sense"] = py::array_t<int>(n, sense.data());
    d["axis_whirl"] = axis_whirl;
    d["axis_ellipticity"] = py::array_t<double>(n, axis_ellipticity.data());
    d["tip"] = py::array_t<std::complex<double>>({n, static_cast<py::ssize_t>(dofs)}, tip.data());
  }
};

// The modes at one gyricity, as `perpgyro modes` computes them: on the perpendicular model at
// every angle the junction and the base too (docs/equations.md §23.7), else the tip pencil's.
py::dict modes(double gyricity, const py::dict& kw, int n_branches) {
  const Setup s = setup_from(kw);
  check(s);
  const bool massive = check_branches_with_mass(s, n_branches, "every mode");
  if (!std::isfinite(gyricity))
    throw py::value_error("Omega (gyricity [rad/s]) must be a finite number, got " +
                          cli::shortest(gyricity));
  py::dict d;
  ModeColumns c;
  std::vector<std::complex<double>> junction, base;
  std::vector<double> junction_ellipticity;
  std::vector<std::string> junction_whirl;
  const bool frame = s.model == Model::perpendicular;  // beam fields, any angle, any density
  int dofs = 0;
  const auto add_frame = [&](const auto& m) {
    const bool has = std::isfinite(std::abs(m.junction(0)));
    c.add(m, has, 6);
    junction_whirl.emplace_back(to_string(has ? m.junction_whirl : Whirl::undetermined));
    junction_ellipticity.push_back(has ? m.junction_orbit.ellipticity : nan);
    for (int i = 0; i < 6; ++i) junction.push_back(m.junction(i));
    base.insert(base.end(), {m.U_p, m.phi_y, m.phi_z});
  };
  {
    py::gil_scoped_release free;
    if (massive && !frame) {  // the parallel gyroscope's top, on a beam with mass (§26.11)
      const MassiveSolver<double> solver(s.params, Model::parallel);
      const int n = n_branches > 0 ? n_branches : default_massive_branches_of(s.model);
      const MassiveSpectrum<double> sp = solver.solve(gyricity, n);
      dofs = 5;
      for (int k = 0; k < n; ++k) {
        const Root<double>& r = sp.roots[static_cast<std::size_t>(k)];
        const TipMode<double, 5> m =
            massive_parallel_tip_mode(solver, r.omega, gyricity, k + 1, r.status);
        c.add(m, std::isfinite(std::abs(m.tip(0))), 5);
      }
    } else if (massive) {  // along the beams with mass (docs/equations.md §26.9)
      const MassiveSolver<double> solver(s.params);
      const int n = n_branches > 0 ? n_branches : default_massive_branches;
      dofs = 6;
      for (const MassiveMode<double>& m : massive_modes(solver, solver.solve(gyricity, n)))
        add_frame(m);
    } else if (frame) {
      const Solver<double> solver(s.params);
      const ModeShapes<double> shapes(solver);
      dofs = 6;
      for (const Mode<double>& m : shapes.modes(solver.solve(gyricity))) add_frame(m);
    } else {
      visit_model(s.model, [&](auto model) {
        using SolverT = ModelSolver<double, decltype(model)::value>;
        constexpr int N = SolverT::branches;
        const SolverT solver(s.params);
        dofs = N;
        for (const TipMode<double, N>& m : tip_modes(solver).modes(solver.solve(gyricity)))
          c.add(m, std::isfinite(std::abs(m.tip(0))), N);
      });
    }
  }
  c.into(d, dofs);
  py::list names;
  visit_model(s.model, [&](auto model) {
    for (const char* n : ModelTraits<decltype(model)::value>::dof_names) names.append(n);
  });
  d["dofs"] = names;
  if (frame) {
    const auto n = static_cast<py::ssize_t>(c.branch.size());
    d["junction_whirl"] = junction_whirl;
    d["junction_ellipticity"] = py::array_t<double>(n, junction_ellipticity.data());
    d["junction"] = py::array_t<std::complex<double>>({n, py::ssize_t(6)}, junction.data());
    d["base"] = py::array_t<std::complex<double>>({n, py::ssize_t(3)}, base.data());
  }
  return d;
}

// Every local minimum of each gap between neighbouring branches over the grid, located to
// 1e-9 rad/s, as `perpgyro sweep --crossings`: avoided crossings and true ones told apart.
py::dict crossings(double omin, double omax, double step, const py::dict& kw, int threads,
                   int n_branches) {
  const Setup s = setup_from(kw);
  check(s);
  const bool massive = check_branches_with_mass(s, n_branches, "every branch");
  const Grid<double> g{omin, omax, step};
  try {
    g.validate();
  } catch (const ParameterError& e) {
    throw py::value_error(e.what());
  }
  std::vector<GapMinimum<double>> found;
  {
    py::gil_scoped_release free;
    if (massive) {  // located with roots to 1e-15, as the tool does (docs/equations.md §26.12)
      SolverOptions fine;
      fine.rel_tol = 1e-15;
      const int N = n_branches > 0 ? n_branches : default_massive_branches_of(s.model);
      found = gap_minima(MassiveBranches<double>(s.params, N, fine, s.model), g, {}, threads);
    } else {
      visit_model(s.model, [&](auto model) {
        found = gap_minima(ModelSolver<double, decltype(model)::value>(s.params), g, {}, threads);
      });
    }
  }
  const auto n = static_cast<py::ssize_t>(found.size());
  py::array_t<int> lower(n), upper(n), status(n);
  py::array_t<double> gyricity(n), error(n), gap(n), low(n), high(n);
  std::vector<std::string> kind;
  for (py::ssize_t i = 0; i < n; ++i) {
    const GapMinimum<double>& m = found[static_cast<std::size_t>(i)];
    const bool ok = usable(m.status);  // the tool's rule: no values from unusable roots
    lower.mutable_at(i) = m.lower;
    upper.mutable_at(i) = m.lower + 1;
    gyricity.mutable_at(i) = m.gyricity;
    error.mutable_at(i) = m.gyricity_error;
    gap.mutable_at(i) = ok ? m.gap : nan;
    low.mutable_at(i) = ok ? m.omega_lower : nan;
    high.mutable_at(i) = ok ? m.omega_upper : nan;
    kind.emplace_back(to_string(m.kind));
    status.mutable_at(i) = static_cast<int>(m.status);
  }
  py::dict d;
  d["lower_branch"] = lower;
  d["upper_branch"] = upper;
  d["Omega"] = gyricity;
  d["Omega_error"] = error;
  d["gap"] = gap;
  d["omega_lower"] = low;
  d["omega_upper"] = high;
  d["kind"] = kind;
  d["status"] = status;
  return d;
}

// The CLI's CSV of a sweep: the bytes `perpgyro sweep` writes for the same points.
py::bytes csv(const Array& omega_in, const Array& values, const Status8& roots,
              const Status8& status, bool long_layout) {
  const Array omega = gyricities(omega_in);
  const auto n = static_cast<std::size_t>(omega.size());
  if (values.ndim() != 2 || static_cast<std::size_t>(values.shape(0)) != n ||
      roots.ndim() != 2 || roots.shape(0) != values.shape(0) || roots.shape(1) != values.shape(1) ||
      status.ndim() != 1 || static_cast<std::size_t>(status.shape(0)) != n)
    throw py::value_error("csv: inconsistent shapes");
  const int N = static_cast<int>(values.shape(1));
  const cli::CsvTable table(long_layout ? cli::Format::long_ : cli::Format::wide, {{"", N}});
  std::string out = table.header();
  std::vector<Root<double>> row(static_cast<std::size_t>(N));
  const auto code = [](std::int8_t c) {
    if (c < 0 || c > static_cast<int>(Status::failed)) throw py::value_error("csv: bad status code");
    return static_cast<Status>(c);
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < N; ++k) {
      row[static_cast<std::size_t>(k)].omega = values.data()[i * N + k];
      row[static_cast<std::size_t>(k)].status = code(roots.data()[i * N + k]);
    }
    const cli::RootsView v{row.data(), N, code(status.data()[i])};
    table.format(out, omega.data()[i], &v);
  }
  return py::bytes(out);
}

// The CLI's grid of points omin, omin + step, ..., omax (decimal steps exact).
py::array_t<double> grid(double omin, double omax, double step) {
  const Grid<double> g{omin, omax, step};
  try {
    g.validate();
  } catch (const ParameterError& e) {
    throw py::value_error(e.what());
  }
  const GridPoints<double> p = g.points();
  py::array_t<double> out(static_cast<py::ssize_t>(g.size()));
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < g.size(); ++i) o[i] = p.at(i);
  return out;
}

py::list table() {
  py::list rows;
  const Parameters<double> defaults;
  for (const ParameterSpec<double>& s : parameter_table<double>) {
    py::dict r;
    r["keyword"] = keyword(s.option);
    r["option"] = s.option;
    r["member"] = s.member;
    r["what"] = s.what;
    r["unit"] = s.unit;
    r["range"] = s.range();
    r["plate"] = s.plate;
    r["default"] = s.field ? py::object(py::float_(defaults.*s.field)) : py::object(py::none());
    r["unset"] = s.unset ? py::object(py::str(s.unset)) : py::object(py::none());
    rows.append(r);
  }
  return rows;
}

}  // namespace

}  // namespace perpgyro::python

PYBIND11_MODULE(_core, m) {
  using namespace perpgyro;
  using namespace perpgyro::python;
  m.doc() = "perpgyro's compiled core; use the perpgyro package";
  m.attr("__version__") = PERPGYRO_VERSION_STRING;
  py::list statuses, models;
  for (int i = 0; i <= static_cast<int>(Status::failed); ++i)
    statuses.append(to_string(static_cast<Status>(i)));
  m.attr("status_names") = statuses;
  for (Model x : all_models)
    models.append(py::make_tuple(to_string(x), branches(x), visit_model(x, [](auto model) {
                                   return ModelTraits<decltype(model)::value>::title;
                                 })));
  m.attr("models") = models;
  m.def("table", &python::table);
  m.def("keywords", &python::keywords);
  m.def("check", [](const py::dict& kw) { check(setup_from(kw)); });
  m.def("grid", &python::grid);
  m.def("sweep", &python::sweep);
  m.def("study", &python::study);
  m.def("sensitivity", &python::sensitivity);
  m.def("modes", &python::modes);
  m.def("crossings", &python::crossings);
  m.def("critical", &python::critical);
  m.def("asymptotes", &python::asymptotes_of);
  m.def("base_springs", &python::springs);
  m.def("csv", &python::csv);
}

