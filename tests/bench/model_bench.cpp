// Flight model cost: one derivatives() evaluation and one RK4 step for the Puma (Appendix A, 15 segments),
// per inflow model (0 uniform, 1 Pitt-Peters, 2 Peters-He 15 states: 4 harmonics, radial order 5; 3 Peters-He
// 6 states: 2 harmonics, radial order 3, as many states as the paper's "6-DOF rotor inflow dynamics" (its
// Conclusions; the paper does not give its truncation)) and azimuth station count: the default of the inflow model
// (model::default_azimuth_stations: 8, 8, 10, 8; label "default stations") and 16. The counter "rt_factor"
// is the real-time factor of RK4 at the default step (model::kDefaultStep_s = 10 ms) on one core: 10 ms /
// (time of one step). The machines are shared and noisy: use
// --benchmark_repetitions and read the median. The third argument 1 adds config/ground_and_engines.xml's
// landing gear (4 wheels, in the air: evaluated, not touching) and engines with the rotor speed a state
// (label "gear+engines"); 0 is the paper's model.
// BM_DerivativesIndividual and BM_Rk4StepIndividual: case 1 with the main rotor's 4 blades individual
// (BladeModel::Individual, 15 segments each), the RK4 step in degrees of rotor azimuth (5 deg / Omega =
// 3.08 ms at 28.3 rad/s), "rt_factor" that step / (time of one step). Compare them with BM_Derivatives/1/8/0
// and BM_Rk4Step/1/8/0 in one process:
//   --benchmark_filter='(Individual|/1/8/0)' --benchmark_enable_random_interleaving=true
//   build-<you>/bin/model_bench --benchmark_counters_tabular=true
// BM_Rk4StepColdCache and BM_Rk4StepIndividualColdCache: the same steps with the caches evicted before each
// (below), what fdm_node's frames see; a fixed 400 iterations, as each eviction takes milliseconds.
#include "puma_fixture.hpp"

#include "helix/model/blade_geometry.hpp"
#include "helix/model/integrator.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace helix::model;

// Benchmark case 0-3 (file header).
InflowParams inflow(int model) {
  InflowParams in = test::puma_params().rotors[0].inflow;
  in.kind = model >= 2 ? InflowKind::PetersHe : static_cast<InflowKind>(model);
  if (model == 2) {  // 4 harmonics, radial order 5: 15 states
    in.max_harmonic = 4;
    in.max_radial_order = 5;
  } else if (model == 3) {  // 2 harmonics, radial order 3: 6 states
    in.max_harmonic = 2;
    in.max_radial_order = 3;
  }
  return in;
}

Model puma(int model, int azimuth_stations, bool systems, benchmark::State& state) {
  Params p = test::puma_params();
  p.rotors[0].inflow = inflow(model);
  p.rotors[0].azimuth_stations = azimuth_stations;
  if (systems) {
    test::add_puma_gear(p);
    test::add_puma_engines(p, true);
  }
  std::string label = azimuth_stations == default_azimuth_stations(p.rotors[0].inflow) ? "default stations" : "";
  if (systems) label += label.empty() ? "gear+engines" : ", gear+engines";
  state.SetLabel(label);
  return make_model(p);
}

// The benchmark's model from its arguments.
Model puma(benchmark::State& state) {
  return puma(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) != 0, state);
}

StateVector forward_flight_state(const Model& m) {
  // (Individual blades: every blade's flap angle and rate zero, the rotor azimuth 0, as make_state gives.)
  StateVector x = make_state(m, Vec3(0, 0, -300), 0.0, -0.03, 0.0, Vec3(40.0, 0.0, 1.0), Vec3(0.01, 0.0, 0.0));
  // The drive train near its governed state (the speed at nominal: make_state's; engine torques and the
  // governor at a cruise torque, so the engines' limits are not what is measured).
  for (int k = 0; k < m.layout.engine_count; ++k) x[m.layout.engine_torque[static_cast<std::size_t>(k)]] = 15000.0;
  if (m.layout.engine_count > 0) x[m.layout.governor] = 30000.0;
  return x;
}

void BM_Derivatives(benchmark::State& state) {
  const Model m = puma(state);
  const StateVector x = forward_flight_state(m);
  Inputs u;
  u.pilot = {0.6, 0.0, 0.0, 0.2};
  for (auto _ : state) {
    StateVector d = derivatives(m, x, u, {}, 0.0);
    benchmark::DoNotOptimize(d);
  }
}

// One RK4 step of dt per iteration from the forward-flight state; the counter "rt_factor" is the real-time
// factor at that step: simulated seconds per wall second.
void rk4_steps(benchmark::State& state, const Model& m, double dt) {
  StateVector x = forward_flight_state(m);
  Inputs u;
  u.pilot = {0.6, 0.0, 0.0, 0.2};
  for (auto _ : state) {
    StateVector y = rk4_step(m, x, u, {}, 0.0, dt);
    benchmark::DoNotOptimize(y);
  }
  state.counters["rt_factor"] = benchmark::Counter(dt * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
}

void BM_Rk4Step(benchmark::State& state) { rk4_steps(state, puma(state), kDefaultStep_s); }

// One RK4 step of dt with the caches cold: before each (untimed) a 32 MB buffer (twice the L3 of this VM's
// CCX) is written, which evicts the model's tables, the stack and its code from L1, L2 and L3. That is the
// state a real-time frame finds on this shared VM after its sleep (docs/performance.md): compare fdm_node's
// frame compute with this, not with BM_Rk4Step. The timer's pause and resume add about a microsecond.
void rk4_steps_cold(benchmark::State& state, const Model& m, double dt) {
  const StateVector x = forward_flight_state(m);
  Inputs u;
  u.pilot = {0.6, 0.0, 0.0, 0.2};
  std::vector<unsigned char> evict(std::size_t{32} << 20);
  for (auto _ : state) {
    state.PauseTiming();
    for (std::size_t i = 0; i < evict.size(); i += 64) evict[i] = static_cast<unsigned char>(evict[i] + 1);
    benchmark::ClobberMemory();
    state.ResumeTiming();
    StateVector y = rk4_step(m, x, u, {}, 0.0, dt);
    benchmark::DoNotOptimize(y);
  }
}

void BM_Rk4StepColdCache(benchmark::State& state) { rk4_steps_cold(state, puma(state), kDefaultStep_s); }

// The multiblade case 1 (Pitt-Peters) with the main rotor's blades individual.
Model puma_individual() {
  Params p = test::puma_params();
  p.rotors[0].inflow = inflow(1);
  p.rotors[0].blade_model = BladeModel::Individual;
  return make_model(p);
}

void BM_DerivativesIndividual(benchmark::State& state) {
  const Model m = puma_individual();
  const StateVector x = forward_flight_state(m);
  Inputs u;
  u.pilot = {0.6, 0.0, 0.0, 0.2};
  state.SetLabel(std::to_string(m.layout.rotors[0].blades) + " blades");
  for (auto _ : state) {
    StateVector d = derivatives(m, x, u, {}, 0.0);
    benchmark::DoNotOptimize(d);
  }
}

// Arg: the step in degrees of rotor azimuth.
void BM_Rk4StepIndividual(benchmark::State& state) {
  const Model m = puma_individual();
  state.SetLabel(std::to_string(m.layout.rotors[0].blades) + " blades, " + std::to_string(state.range(0)) + " deg step");
  rk4_steps(state, m, static_cast<double>(state.range(0)) * std::numbers::pi / 180.0 / m.params.rotors[0].nominal_speed_rad_s);
}

void BM_Rk4StepIndividualColdCache(benchmark::State& state) {
  const Model m = puma_individual();
  state.SetLabel(std::to_string(m.layout.rotors[0].blades) + " blades, " + std::to_string(state.range(0)) + " deg step");
  rk4_steps_cold(state, m, static_cast<double>(state.range(0)) * std::numbers::pi / 180.0 / m.params.rotors[0].nominal_speed_rad_s);
}

// Args: inflow case (file header), azimuth stations (the default, and 16), gear and engines (0, and 1 for
// Pitt-Peters at the default stations).
void Args(benchmark::internal::Benchmark* b) {
  for (int model : {0, 1, 2, 3}) {
    const int n_default = default_azimuth_stations(inflow(model));
    b->Args({model, n_default, 0});
    if (n_default != 16) b->Args({model, 16, 0});
    if (model == 1) b->Args({model, n_default, 1});
  }
}

// With --benchmark_repetitions=N, also the fastest repetition: on a shared VM whose speed drifts over
// minutes, the minimum is the number least disturbed by other tenants (the median is reported too).
double fastest(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

BENCHMARK(BM_Derivatives)->Apply(Args)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Rk4Step)->Apply(Args)->ComputeStatistics("min", fastest);
BENCHMARK(BM_DerivativesIndividual)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Rk4StepIndividual)->Arg(5)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Rk4StepColdCache)->Args({1, 8, 0})->Iterations(400)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Rk4StepIndividualColdCache)->Arg(5)->Iterations(400)->ComputeStatistics("min", fastest);

}  // namespace

BENCHMARK_MAIN();
