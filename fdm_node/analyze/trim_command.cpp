// helix-analyze trim: trims a configuration in a steady helical turn (paper §IV.A) and prints the result
// as text or JSON. Exit 0 when converged, 1 when not (with the failure report), 2 on usage.
#include "commands.hpp"

#include "helix/analysis/cli.hpp"
#include "helix/analysis/report.hpp"
#include "helix/analysis/trim.hpp"
#include "helix/common/units.hpp"

#include <cstdio>
#include <iostream>

namespace helix::analyze {
namespace {

const double kDeg = units::in_unit(1.0, "deg");  // deg per rad

// The periodic trim of individual blades: its convergence, and per rotor the mean and N/rev hub loads.
void print_periodic(const model::Model& m, const analysis::PeriodicTrim& p) {
  std::printf("periodic trim: azimuth step %.3g deg (%d steps per revolution), rotor change over the last "
              "revolution %.2e, %d revolutions marched in all\n  change per revolution of the first march:",
              p.azimuth_step_rad * kDeg, p.steps_per_revolution, p.periodicity, p.revolutions);
  for (double c : p.first_revolution_changes) std::printf(" %.1e", c);
  std::printf("\n  (rotor values above are revolution means; flap: blade 0's Fourier coefficients)\n");
  for (size_t k = 0; k < p.rotors.size(); ++k) {
    const analysis::PeriodicRotor& r = p.rotors[k];
    if (r.blades == 0) continue;
    const auto& F = r.hub_force_B;
    const auto& M = r.hub_moment_B;
    std::printf("rotor %s hub loads, body axes: mean force %.0f %.0f %.0f N, moment %.0f %.0f %.0f N m\n",
                m.params.rotors[k].name.c_str(), F.mean.x(), F.mean.y(), F.mean.z(), M.mean.x(), M.mean.y(), M.mean.z());
    if (static_cast<int>(F.cos.size()) >= r.blades) {
      const size_t n = static_cast<size_t>(r.blades - 1);
      std::printf("  %d/rev (cos, sin): force x %.0f %.0f  y %.0f %.0f  z %.0f %.0f N; moment x %.0f %.0f  y %.0f %.0f  "
                  "z %.0f %.0f N m\n",
                  r.blades, F.cos[n].x(), F.sin[n].x(), F.cos[n].y(), F.sin[n].y(), F.cos[n].z(), F.sin[n].z(),
                  M.cos[n].x(), M.sin[n].x(), M.cos[n].y(), M.sin[n].y(), M.cos[n].z(), M.sin[n].z());
    }
  }
}

void print_text(const model::Model& m, const analysis::TrimResult& t) {
  std::printf("%s after %d iterations, max body acceleration %.2e\n",
              t.converged ? "converged" : "NOT CONVERGED", t.iterations, t.residual_norm);
  if (!t.message.empty()) std::printf("  %s\n", t.message.c_str());
  std::printf("controls: collective %.4f  lateral %.4f  longitudinal %.4f  pedal %.4f (pilot units)\n",
              t.u.pilot.collective, t.u.pilot.lateral_cyclic, t.u.pilot.longitudinal_cyclic, t.u.pilot.pedal);
  std::printf("attitude: theta %.3f deg  phi %.3f deg\n", t.theta_rad * kDeg, t.phi_rad * kDeg);
  std::printf("velocity: u %.3f  v %.3f  w %.3f m/s   rates p %.5f q %.5f r %.5f rad/s\n", t.x[7], t.x[8],
              t.x[9], t.x[10], t.x[11], t.x[12]);
  for (int k = 0; k < m.layout.rotor_count; ++k) {
    const auto& o = t.outputs.rotors[static_cast<size_t>(k)];
    const auto& sl = m.layout.rotors[static_cast<size_t>(k)];
    const Eigen::Vector3d beta = analysis::trim_flap(m, t, k);
    std::printf("rotor %s: theta_0 %.3f theta_1c %.3f theta_1s %.3f deg, beta_0 %.3f beta_1c %.3f beta_1s "
                "%.3f deg, lambda_0 %.5f, thrust %.0f N, power %.1f kW\n",
                m.params.rotors[static_cast<size_t>(k)].name.c_str(), o.theta_rad[0] * kDeg,
                o.theta_rad[1] * kDeg, o.theta_rad[2] * kDeg, beta[0] * kDeg, beta[1] * kDeg,
                beta[2] * kDeg, sl.inflow_count ? t.x[sl.inflow] : 0.0, o.thrust_N, o.power_W / 1e3);
  }
  for (int k = 0; k < m.layout.tail_rotor_count; ++k) {
    const auto& o = t.outputs.tail_rotors[static_cast<size_t>(k)];
    std::printf("tail rotor %s: theta_0 %.3f deg, thrust %.0f N, power %.1f kW\n",
                m.params.tail_rotors[static_cast<size_t>(k)].name.c_str(), o.theta_0_rad * kDeg, o.thrust_N,
                o.power_W / 1e3);
  }
  std::printf("total power %.1f kW, shaft power %.1f kW (with transmission losses)\n", t.outputs.power_W / 1e3,
              t.outputs.shaft_power_W / 1e3);
  if (!m.params.engines.empty()) {
    std::printf("engines: power required %.1f kW, available %.1f kW\n", t.power_required_W / 1e3,
                t.power_available_W / 1e3);
  }
  if (t.periodic) print_periodic(m, *t.periodic);
}

}  // namespace

int run_trim(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description d("trim options");
  analysis::cli::add_config_options(d);
  analysis::cli::add_flight_condition_options(d);
  d.add_options()("json", "print the result as JSON");
  po::variables_map vm;
  if (int rc = analysis::cli::parse(argc, argv, d, vm, "trim", "--config FILE --airspeed 100kt [options]"); rc >= 0)
    return rc;
  analysis::FlightCondition fc;
  analysis::TrimOptions options;
  try {
    fc = analysis::cli::flight_condition(vm);
    options = analysis::cli::trim_options(vm);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "helix-analyze trim: %s\n", e.what());
    return 2;
  }
  const std::optional<model::Model> m = analysis::cli::load_model(vm);
  if (!m) return 1;
  const analysis::TrimResult t = analysis::trim(*m, fc, options);
  if (vm.count("json"))
    std::cout << analysis::trim_to_json(*m, t).dump(2) << "\n";
  else
    print_text(*m, t);
  if (!t.converged) std::fprintf(stderr, "helix-analyze trim: %s\n", t.message.c_str());
  return t.converged ? 0 : 1;
}

}  // namespace helix::analyze
