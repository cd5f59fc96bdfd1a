// File specifications from --file text and the default set (spec.hpp); the log XML reader is log_xml.cpp.
#include "helix/logger/spec.hpp"

#include <set>
#include <sstream>

namespace helix::logger {
namespace {

// Splits `text` at every `sep` (empty parts kept).
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

}  // namespace

std::string file_name_error(const std::string& name) {
  if (name.empty()) return "empty file name";
  if (name.find('/') != std::string::npos) return "file name '" + name + "' must not contain '/'";
  if (name == "." || name == ".." || name == "session.txt")
    return "file name '" + name + "' is reserved";
  return "";
}

FileSpec parse_file_spec(const std::string& text) {
  const std::string form = " (expected NAME:topic:col,col,...)";
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos) throw std::invalid_argument("'" + text + "': missing ':'" + form);
  FileSpec spec;
  spec.name = text.substr(0, first);
  if (const std::string err = file_name_error(spec.name); !err.empty())
    throw std::invalid_argument("'" + text + "': " + err + form);
  spec.topic = topic_or_throw(text.substr(first + 1, second - first - 1));
  const std::string list = text.substr(second + 1);
  if (list.empty()) throw std::invalid_argument("'" + text + "': no columns" + form);
  std::vector<std::string> names = split(list, ',');
  for (const std::string& n : names)
    if (n.empty()) throw std::invalid_argument("'" + text + "': empty column name" + form);
  spec.columns = resolve_columns(spec.topic, names);
  return spec;
}

std::vector<FileSpec> default_specs() {
  FileSpec controls{"pilot_ctrls.csv", Topic::PilotControls,
                    resolve_columns(Topic::PilotControls,
                                    {"collective", "lateral_cyclic", "longitudinal_cyclic", "pedal"})};
  FileSpec states{"states.csv", Topic::VehicleState,
                  resolve_columns(Topic::VehicleState,
                                  {"u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps", "phi_rad",
                                   "theta_rad", "psi_rad", "x_n_m", "y_e_m", "z_d_m", "beta_0_rad",
                                   "beta_1c_rad", "beta_1s_rad", "lambda_0", "lambda_1c", "lambda_1s",
                                   "lambda_0_tail", "power_w", "airspeed_mps", "altitude_m", "height_agl_m"})};
  FileSpec status{"sim_status.csv", Topic::SimStatus, resolve_columns(Topic::SimStatus, all_column_names(Topic::SimStatus))};
  FileSpec state_record{"vehicle_state_full.csv", Topic::VehicleState,
                        resolve_columns(Topic::VehicleState, all_column_names(Topic::VehicleState)), false};
  FileSpec controls_record{"pilot_controls_full.csv", Topic::PilotControls,
                           resolve_columns(Topic::PilotControls, all_column_names(Topic::PilotControls)), false};
  return {controls, states, status, state_record, controls_record};
}

void check_specs(const std::vector<FileSpec>& specs) {
  std::set<std::string> names;
  for (const FileSpec& s : specs) {
    if (const std::string err = file_name_error(s.name); !err.empty()) throw std::invalid_argument(err);
    if (!names.insert(s.name).second) throw std::invalid_argument("file '" + s.name + "' given twice");
  }
  if (specs.empty()) throw std::invalid_argument("no files to log");
}

}  // namespace helix::logger
