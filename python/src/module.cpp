// _helix: the compiled core of the Python package `helix` (python/helix/__init__.py holds the user-facing
// classes). No physics here: every call goes to the library functions the helix-analyze commands call
// (config::load_aircraft, analysis::trim / sweep_airspeed / linearize / simulate / check_integration_step,
// model::derivatives) and every JSON document is the commands' own (trim_to_json, linear_to_json,
// summary_json). The long calls release the GIL, so Python threads run them on several cores at once.
#include "convert.hpp"

#include "helix/analysis/cli.hpp"
#include "helix/analysis/linearize.hpp"
#include "helix/analysis/mfile.hpp"
#include "helix/analysis/report.hpp"
#include "helix/analysis/simulate.hpp"
#include "helix/analysis/state_names.hpp"
#include "helix/analysis/step_stability.hpp"
#include "helix/analysis/sweep.hpp"
#include "helix/analysis/trim.hpp"
#include "helix/config/aircraft_config.hpp"
#include "helix/config/summary.hpp"
#include "helix/common/input_script.hpp"
#include "helix/common/units.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace helix::python {
namespace {

namespace py = pybind11;
namespace po = boost::program_options;
using analysis::LinearModel;
using analysis::TrimResult;

// A loaded configuration: the immutable model, shared by every result made from it.
struct Aircraft {
  std::shared_ptr<const model::Model> model;
  nlohmann::json summary;
  std::string file;
};

struct Trim {
  std::shared_ptr<const model::Model> model;
  TrimResult result;
};

struct Linear {
  std::shared_ptr<const model::Model> model;
  std::string file;
  TrimResult trim;
  LinearModel lm;
};

// The flight condition of keyword arguments given as command-line texts ({"airspeed": "100kt", ...}),
// parsed and checked by the commands' own options (cli.hpp), so that a value the command line refuses is
// refused here with the same message.
analysis::FlightCondition flight_condition(const std::map<std::string, std::string>& args, bool with_airspeed) {
  po::options_description d;
  analysis::cli::add_flight_condition_options(d, with_airspeed);
  std::vector<std::string> argv;
  for (const auto& [key, value] : args) {
    std::string option = key;
    for (char& c : option) c = c == '_' ? '-' : c;
    argv.push_back("--" + option + "=" + value);
  }
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argv).options(d).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw std::invalid_argument(e.what());
  }
  return analysis::cli::flight_condition(vm, with_airspeed);
}

// "10ms" -> 0.01 for a quantity of one kind ("time", "velocity", "angle", "length"); ValueError naming the
// argument otherwise.
double quantity(const std::string& name, const std::string& text, const std::string& kind) {
  const std::map<std::string, units::Kind> kinds = {{"time", units::Kind::Time}, {"velocity", units::Kind::Velocity},
                                                    {"angle", units::Kind::Angle}, {"length", units::Kind::Length}};
  const auto k = kinds.find(kind);
  if (k == kinds.end()) throw std::invalid_argument("quantity: unknown kind '" + kind + "'");
  const units::Parsed p = units::parse_quantity(text, {k->second});
  if (!p.ok()) throw std::invalid_argument(name + ": " + p.error);
  return p.si;
}

py::tuple load(const std::string& config, const std::string& inflow) {
  const config::LoadResult r = config::load_aircraft(config, inflow);
  py::list errors;
  for (const config::LoadError& e : r.errors) errors.append(py::make_tuple(e.file, e.line, e.path, e.message, e.to_string()));
  if (!r.config) return py::make_tuple(py::none(), errors);
  Aircraft a{std::make_shared<const model::Model>(model::make_model(r.config->params)),
             config::summary_json(*r.config), config};
  return py::make_tuple(py::cast(std::move(a)), errors);
}

Trim trim(const Aircraft& a, const std::map<std::string, std::string>& condition) {
  const analysis::FlightCondition fc = flight_condition(condition, true);
  py::gil_scoped_release nogil;
  return {a.model, analysis::trim(*a.model, fc)};
}

std::vector<Trim> sweep(const Aircraft& a, const std::map<std::string, std::string>& condition,
                        const std::vector<double>& airspeeds_mps) {
  const analysis::FlightCondition fc = flight_condition(condition, false);
  for (double v : airspeeds_mps)
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("airspeeds: every airspeed must be finite and not negative");
  std::vector<Trim> out;
  py::gil_scoped_release nogil;
  for (TrimResult& r : analysis::sweep_airspeed(*a.model, fc, airspeeds_mps)) out.push_back({a.model, std::move(r)});
  return out;
}

// A trim to linearize or simulate from: converged, and of this aircraft (another configuration's state
// has another layout).
void require_usable(const Aircraft& a, const Trim& t) {
  if (t.model != a.model) throw std::invalid_argument("trim: a trim of another Aircraft (this one is " + a.file + ")");
  if (!t.result.converged) throw std::invalid_argument("trim: the trim did not converge: " + t.result.message);
}

Linear linearize(const Aircraft& a, const Trim& t, bool full_order, bool pilot_inputs) {
  require_usable(a, t);
  analysis::LinearizeOptions o;
  o.full_order = full_order;
  o.pilot_inputs = pilot_inputs;
  py::gil_scoped_release nogil;
  return {a.model, a.file, t.result, analysis::linearize(*a.model, t.result, o)};
}

using Vector = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> derivatives(const Aircraft& a, const Vector& x, const Vector& pilot, const Vector& wind_E_mps,
                                double t, double ground_elevation_m) {
  const model::Model& m = *a.model;
  if (x.ndim() != 1 || x.shape(0) != m.layout.size)
    throw std::invalid_argument("x: " + std::to_string(x.size()) + " entries, the state of this configuration has " +
                                std::to_string(m.layout.size) + " (Aircraft.state_layout)");
  if (pilot.size() != 4) throw std::invalid_argument("u: expected 4 pilot controls");
  if (wind_E_mps.size() != 3) throw std::invalid_argument("wind_E_mps: expected 3 components");
  model::StateVector xs(m.layout.size);
  for (int i = 0; i < m.layout.size; ++i) xs[i] = x.data()[i];
  const double* p = pilot.data();
  model::Inputs u;
  u.pilot = {p[0], p[1], p[2], p[3]};
  u.wind_E_mps = model::Vec3(wind_E_mps.data()[0], wind_E_mps.data()[1], wind_E_mps.data()[2]);
  model::Environment env;
  env.ground_elevation_m = ground_elevation_m;  // -inf: no ground
  const model::StateVector xdot = model::derivatives(m, xs, u, env, t);
  return to_numpy(Eigen::VectorXd(xdot));
}

// Runs the nonlinear simulation from a converged trim; returns (ok, message, states, controls), the
// arrays in the logger's states.csv and pilot_ctrls.csv columns, one row per written sample.
py::tuple simulate(const Aircraft& a, const Trim& t, const std::vector<std::string>& input_specs, double duration_s,
                   double step_s, int output_every, double ground_elevation_m) {
  require_usable(a, t);
  if (!(duration_s >= 0) || !std::isfinite(duration_s)) throw std::invalid_argument("duration: must be finite and not negative");
  if (!(step_s > 0) || !std::isfinite(step_s)) throw std::invalid_argument("step: must be positive");
  if (output_every < 1) throw std::invalid_argument("output_every: must be at least 1");
  std::vector<script::Input> inputs;
  for (const std::string& s : input_specs) inputs.push_back(script::parse_input(s));
  analysis::SimulationOptions so;
  so.duration_s = duration_s;
  so.step_s = step_s;
  so.output_every = output_every;
  so.env.ground_elevation_m = ground_elevation_m;  // -inf: no ground
  std::vector<std::vector<double>> states, controls;
  analysis::SimulationResult r;
  analysis::StepCheck step;
  {
    py::gil_scoped_release nogil;
    // A too-large RK4 step drifts to a wrong state without a non-finite value: refused as by the command.
    step = analysis::check_integration_step(*a.model, t.result, step_s, so.env);
    if (step.ok)
      r = analysis::simulate(*a.model, t.result, inputs, so, [&](double time, const model::StateVector& x, const model::Inputs& u) {
      states.push_back(analysis::state_csv_row(*a.model, time, x, u, so.env));
      controls.push_back(analysis::controls_csv_row(time, u));
    });
  }
  if (!step.ok) throw std::invalid_argument("step: " + step.message);
  return py::make_tuple(r.ok, r.message, to_numpy(states, analysis::state_csv_columns().size()),
                        to_numpy(controls, analysis::controls_csv_columns().size()));
}

py::dict linear_json(const Linear& l) {
  nlohmann::json j = analysis::linear_to_json(l.lm);
  j["trim"] = analysis::trim_to_json(*l.model, l.trim);
  return to_python(j).cast<py::dict>();
}

// Writes the function file of `helix-analyze linearize --mfile`; returns the function name.
std::string write_mfile(const Linear& l, const std::string& path) {
  const std::string name = analysis::mfile_function_name(path);
  std::ofstream os(path);
  analysis::write_mfile(os, *l.model, l.trim, l.lm, name, l.file + " at " + analysis::condition_text(l.trim.condition));
  if (!os.flush()) throw std::runtime_error(path + ": cannot write");
  return name;
}

}  // namespace
}  // namespace helix::python

PYBIND11_MODULE(_helix, mod) {
  using namespace helix;
  using namespace helix::python;
  mod.doc() = "Compiled core of the helix package (use `import helix`).";
  mod.def("load", &load, py::arg("config"), py::arg("inflow"),
          "(Aircraft or None, [(file, line, path, message, text), ...]) of a configuration.");
  mod.def("quantity", &quantity, py::arg("name"), py::arg("text"), py::arg("kind"));
  mod.def("airspeed_range", &analysis::cli::parse_airspeed_range, py::arg("name"), py::arg("text"),
          "'0:160:10kt' -> airspeeds in m/s, as helix-analyze sweep --airspeed reads it.");
  mod.attr("DEFAULT_STEP_S") = model::kDefaultStep_s;
  mod.def("schema_dir", &config::schema_dir, "Directory the reader takes hfdm_config.xsd from.");
  mod.def("state_csv_columns", &analysis::state_csv_columns);
  mod.def("controls_csv_columns", &analysis::controls_csv_columns);
  mod.def("parse_input_spec", [](const std::string& s) { script::parse_input(s); },
          "Checks one input spec as helix-analyze simulate --input does (ValueError when it is wrong).");

  py::class_<Aircraft>(mod, "Aircraft")
      .def("summary", [](const Aircraft& a) { return to_python(a.summary); })
      .def("state_entries",
           [](const Aircraft& a) {
             std::vector<std::pair<std::string, std::string>> out;
             for (const analysis::StateEntry& e : analysis::state_entries(*a.model)) out.emplace_back(e.name, e.unit);
             return out;
           })
      .def("trim", &trim, py::arg("condition"))
      .def("sweep", &sweep, py::arg("condition"), py::arg("airspeeds_mps"))
      .def("linearize", &linearize, py::arg("trim"), py::arg("full_order"), py::arg("pilot_inputs"))
      .def("derivatives", &derivatives, py::arg("x"), py::arg("pilot"), py::arg("wind_E_mps"), py::arg("t"),
           py::arg("ground_elevation_m"))
      .def("simulate", &simulate, py::arg("trim"), py::arg("inputs"), py::arg("duration_s"), py::arg("step_s"),
           py::arg("output_every"), py::arg("ground_elevation_m"))
      .def_property_readonly("file", [](const Aircraft& a) { return a.file; });

  py::class_<Trim>(mod, "Trim")
      .def("json", [](const Trim& t) { return to_python(analysis::trim_to_json(*t.model, t.result)); })
      .def_property_readonly("converged", [](const Trim& t) { return t.result.converged; })
      .def_property_readonly("x", [](const Trim& t) { return to_numpy(Eigen::VectorXd(t.result.x)); })
      .def_property_readonly("u", [](const Trim& t) {
        const model::PilotControls& p = t.result.u.pilot;
        return to_numpy(Eigen::VectorXd(Eigen::Vector4d(p.collective, p.lateral_cyclic, p.longitudinal_cyclic, p.pedal)));
      });

  py::class_<Linear>(mod, "Linear")
      .def("json", &linear_json)
      .def("write_mfile", &write_mfile, py::arg("path"))
      .def_property_readonly("A", [](const Linear& l) { return to_numpy(l.lm.A); })
      .def_property_readonly("B", [](const Linear& l) { return to_numpy(l.lm.B); })
      .def_property_readonly("G", [](const Linear& l) { return to_numpy(l.lm.G); })
      .def_property_readonly("x0", [](const Linear& l) { return to_numpy(l.lm.x0); })
      .def_property_readonly("u0", [](const Linear& l) { return to_numpy(l.lm.u0); })
      .def_property_readonly("eigenvalues", [](const Linear& l) { return to_numpy(l.lm.eigenvalues); })
      .def_property_readonly("eigenvalues_longitudinal", [](const Linear& l) {
        return l.lm.A.rows() >= 8 ? to_numpy(analysis::sorted_eigenvalues(analysis::longitudinal_block(l.lm.A)))
                                  : to_numpy(Eigen::VectorXcd());
      })
      .def_property_readonly("eigenvalues_lateral", [](const Linear& l) {
        return l.lm.A.rows() >= 8 ? to_numpy(analysis::sorted_eigenvalues(analysis::lateral_block(l.lm.A)))
                                  : to_numpy(Eigen::VectorXcd());
      });
}
