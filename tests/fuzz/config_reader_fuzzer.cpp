// libFuzzer target: the configuration reader on arbitrary bytes, read as a configuration file (beside the
// shipped inflow models) and as an inflow-model file (for the Puma). Whatever the reader accepts is built
// into a model and stepped once; an accepted configuration is also trimmed for one Newton iteration (its
// finite-difference Jacobian, SVD step and line search): the reader's ranges must keep every accepted file
// away from crashes and undefined behaviour in the model and the trim (a denormal control range once
// passed the reader and crashed the trim).
#include "helix/analysis/trim.hpp"
#include "helix/config/aircraft_config.hpp"
#include "helix/model/integrator.hpp"
#include "helix/model/model.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

// A private directory holding the input as a file, beside a copy of the shipped inflow models.
const fs::path& work_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("helix-fuzz-config-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] { std::error_code ec; fs::remove_all(work_dir(), ec); });
    fs::copy_file(HELIX_SOURCE_DIR "/config/inflow_models.xml", d / "inflow_models.xml", fs::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

// The model of an accepted configuration: one step from the trim's starting state, and with `trim` one
// Newton iteration of the trim and a step from its result; outputs discarded.
void exercise(const helix::config::AircraftConfig& config, bool trim) {
  const helix::model::Model m = helix::model::make_model(config.params);
  helix::analysis::TrimOptions o;
  o.max_iterations = trim ? 1 : 0;
  o.rotor_max_iterations = trim ? 1 : 0;
  helix::analysis::FlightCondition fc;
  fc.airspeed_mps = 30.0;
  const helix::analysis::TrimResult t = helix::analysis::trim(m, fc, o);
  const helix::model::StateVector x = helix::model::rk4_step(m, t.x, t.u, o.env, 0.0, 0.01);
  (void)x;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path input = work_dir() / "input.xml";
  std::ofstream(input, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  // As a configuration (its inflow models: the copy beside it).
  const helix::config::LoadResult as_config = helix::config::load_aircraft(input.string());
  if (as_config.config) exercise(*as_config.config, true);
  // As the inflow models of the Puma.
  const helix::config::LoadResult as_inflow = helix::config::load_aircraft(HELIX_SOURCE_DIR "/config/puma.xml", input.string());
  if (as_inflow.config) exercise(*as_inflow.config, false);
  return 0;
}
