// autopilot_node: the hands-free controller as a DDS node (docs/sdk.md) or, with --simulate, offline.
#include <boost/program_options/errors.hpp>

#include <cstdio>
#include <iostream>

#include "helix/analysis/ground_start.hpp"
#include "helix/autopilot/closed_loop.hpp"
#include "helix/config/aircraft_config.hpp"
#include "helix/dds/dds.hpp"
#include "helix/sdk/periodic.hpp"
#include "helix/sdk/qos.hpp"
#include "helix/sdk/vehicle_state.hpp"
#include "options.hpp"

namespace ha = helix::autopilot;
namespace hd = helix::dds;

namespace {

// Model, gains and trim plan, or a printed list of errors (nullopt).
struct Setup {
  helix::model::Model model;
  ha::Gains gains;
  ha::Plan plan;
};

std::optional<Setup> set_up(const ha::NodeOptions& o) {
  const auto loaded = helix::config::load_aircraft(o.config, o.inflow);
  const auto gains = ha::load_gains(o.gains);
  for (const auto& e : loaded.errors) std::cerr << e.file << ":" << e.line << ": " << e.path << ": " << e.message << "\n";
  for (const auto& e : gains.errors) std::cerr << e << "\n";
  if (!loaded.config || !gains.errors.empty()) return std::nullopt;
  std::printf("autopilot_node: gains %s\n", o.gains.c_str());
  Setup s{helix::model::make_model(loaded.config->params), gains.gains, {}};
  // Trim sweep of the same configuration (or the CSV of one), fitted; control effectiveness at hover.
  s.plan = ha::make_plan(s.model, o.trim_csv.empty() ? o.sweep_airspeeds_mps : std::vector<double>{0.0},
                         o.sweep_altitude_m, o.fit_degree);
  if (!o.trim_csv.empty()) {
    s.plan.points = ha::read_trim_csv(o.trim_csv);
    s.plan.schedule = ha::TrimSchedule(s.plan.points, o.fit_degree);
  }
  std::printf("autopilot_node: schedule of %zu trim points (%.1f..%.1f m/s), degree %d, max fit error: collective "
              "%.2g, longitudinal %.2g, theta %.2g rad\n",
              s.plan.points.size(), s.plan.schedule.min_airspeed_mps(), s.plan.schedule.max_airspeed_mps(),
              s.plan.schedule.degree(), s.plan.schedule.max_fit_error(s.plan.points, ha::kCollective),
              s.plan.schedule.max_fit_error(s.plan.points, ha::kLongitudinal),
              s.plan.schedule.max_fit_error(s.plan.points, ha::kTheta));
  return s;
}

// Offline from the ground: the pilot's script until lift-off, then the controller and its profile.
int simulate_from_ground(const ha::NodeOptions& o, const Setup& s) {
  const helix::analysis::TrimResult g = helix::analysis::ground_trim(s.model, {});
  if (!g.converged) {
    std::fprintf(stderr, "autopilot_node: --start ground: %s\n", g.message.c_str());
    return 1;
  }
  ha::Controller controller(s.gains, s.plan, s.model.params.controls, o.targets);
  ha::TakeOffOptions to;
  to.duration_s = o.simulate_s;
  to.controller_period_s = 1.0 / o.rate_hz;
  to.pilot_script = o.pilot_script;
  const ha::TakeOffResult r = ha::fly_take_off(s.model, g.x, g.u, controller, to);
  std::printf("simulate from the ground %.1f s: %s%s; lift-off %.2f s, touchdown %.2f s at %.2f m/s, max height %.2f m, "
              "max attitude %.1f deg, ends on the ground %d (%d contacts, collective %.3f), final speed %.3f m/s\n",
              o.simulate_s, r.ok ? "ok" : "FAILED: ", r.message.c_str(), r.lift_off_s, r.touchdown_s, r.touchdown_sink_mps,
              r.max_height_m, r.max_attitude_rad * 180 / M_PI, r.ends_on_ground, r.final_contacts, r.final_collective,
              r.final_speed_mps);
  return r.ok ? 0 : 1;
}

// Offline: fly the hover trim with the controller for o.simulate_s and print the bounds.
int simulate(const ha::NodeOptions& o, const Setup& s) {
  if (o.simulate_from_ground) return simulate_from_ground(o, s);
  ha::Controller controller(s.gains, s.plan, s.model.params.controls, o.targets);
  ha::ClosedLoopOptions co;
  co.duration_s = o.simulate_s;
  co.controller_period_s = 1.0 / o.rate_hz;
  co.controls_before = s.plan.hover.u.pilot;
  // A kick of 1 m/s forward and 0.5 m/s right at engagement, so that the loops have something to hold.
  co.initial_velocity_offset_B = {1.0, 0.5, 0.0};
  const auto r = ha::fly(s.model, s.plan.hover.x, controller, co);
  std::printf("simulate %.1f s: finite %d, max horizontal %.3f m (final %.3f m), max altitude %.3f m, max heading "
              "%.3f deg, max attitude change %.3f deg, max control step %.4f, final ground speed %.2f m/s\n",
              o.simulate_s, r.finite, r.max_horizontal_error_m, r.final_horizontal_error_m, r.max_altitude_error_m,
              r.max_heading_error_rad * 180 / M_PI, r.max_attitude_rad * 180 / M_PI, r.max_control_step, r.final_ground_speed_mps);
  return r.finite ? 0 : 1;
}

ha::Measurement measurement_of(const helix_VehicleState& v) {
  ha::Measurement m;
  m.sim_time_s = v.sim_time_s;
  m.p_E = {v.x_n_m, v.y_e_m, v.z_d_m};
  m.euler = {v.phi_rad, v.theta_rad, v.psi_rad};
  m.v_B = {v.u_mps, v.v_mps, v.w_mps};
  m.omega_B = {v.p_radps, v.q_radps, v.r_radps};
  m.controls_in_effect = {v.collective, v.lateral_cyclic, v.longitudinal_cyclic, v.pedal};
  return m;
}

// The DDS loop: each period, the newest state -> controller -> PilotControls (the last command is repeated
// when no new state came, so that our liveliness and deadline hold while the FDM holds).
int run_node(const ha::NodeOptions& o, const Setup& s) {
  hd::Participant participant(o.domain < 0 ? DDS_DOMAIN_DEFAULT : static_cast<dds_domainid_t>(o.domain));
  hd::ShutdownSignal shutdown(participant);
  hd::Reader<helix_VehicleState> states(participant, hd::Profile::Stream, helix::sdk::lenient_stream_reader());
  helix::sdk::PeriodicLoop loop(helix::sdk::period_from_rate_hz(o.rate_hz));
  hd::Writer<helix_PilotControls> controls(participant, hd::Profile::Stream,
                                           helix::sdk::controls_writer(loop.period_s(), o.ownership_strength));
  ha::Controller controller(s.gains, s.plan, s.model.params.controls, o.targets);
  helix_PilotControls out{};
  out.vehicle_id = o.vehicle_id;
  out.source_id = o.source_id;
  helix_VehicleState state{};
  std::printf("autopilot_node: vehicle %d, source %d, strength %d, %g Hz; waiting for %s\n", o.vehicle_id,
              o.source_id, o.ownership_strength, o.rate_hz, o.engage_at_lift_off ? "the lift-off" : "VehicleState");
  std::fflush(stdout);
  const auto end_iteration = static_cast<uint64_t>(std::llround(o.duration_s * o.rate_hz));
  // Only the vehicle's one VehicleState writer is followed; a second one is said once.
  helix::sdk::StateSource state_source;
  bool foreign_said = false;
  while (!shutdown.requested() && (end_iteration == 0 || loop.iterations() < end_iteration)) {
    loop.wait_next();
    if (state_source.foreign_samples() > 0 && !foreign_said) {
      std::fprintf(stderr, "autopilot_node: a second VehicleState writer publishes vehicle %d: its samples are ignored\n", o.vehicle_id);
      foreign_said = true;
    }
    if (helix::sdk::take_newest_state(states, o.vehicle_id, state, &state_source)) {
      // --engage lift-off: nothing while the aircraft is on the ground (started late, it engages at once).
      if (o.engage_at_lift_off && !controller.engaged() && state.on_ground) continue;
      if (!controller.engaged()) {
        std::printf("autopilot_node: engaged at sim time %.3f s (controls in effect %.4f %.4f %.4f %.4f)\n",
                    state.sim_time_s, state.collective, state.lateral_cyclic, state.longitudinal_cyclic, state.pedal);
        std::fflush(stdout);
      }
      const auto u = controller.update(measurement_of(state));
      out.collective = u.collective, out.lateral_cyclic = u.lateral_cyclic;
      out.longitudinal_cyclic = u.longitudinal_cyclic, out.pedal = u.pedal;
      out.sim_time_s = state.sim_time_s;
    }
    if (!controller.engaged()) continue;
    ++out.sample;
    controls.write(out);
  }
  std::printf("autopilot_node: %llu commands; %s\n", static_cast<unsigned long long>(out.sample), loop.summary().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A line at a time: the launcher and a log file see each event when it happens, not at exit.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  hd::ShutdownSignal::block_signals();
  try {
    const auto options = ha::parse_options(argc, argv);
    if (!options) return 0;
    const auto setup = set_up(*options);
    if (!setup) return 2;
    return options->simulate_s > 0 ? simulate(*options, *setup) : run_node(*options, *setup);
  } catch (const boost::program_options::error& e) {
    std::cerr << "autopilot_node: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "autopilot_node: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "autopilot_node: " << e.what() << "\n";
    return 1;
  }
}
