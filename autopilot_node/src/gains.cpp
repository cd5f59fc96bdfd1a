#include "helix/autopilot/gains.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cstring>
#include <map>
#include <memory>

#include "helix/common/units.hpp"
#include "helix/common/xml_input.hpp"

namespace helix::autopilot {
namespace {

using units::Kind;

struct GainSpec {
  double Gains::*field;
  Kind kind;
  double max_si;  // largest accepted value (SI); every gain is at least 0
};

// Upper bounds: loops faster than 20 rad/s reach the rotor's own flap dynamics, which the controller's
// quasi-steady inversion leaves out, and the 100 Hz frame (a discrete loop wants well under its 314 rad/s
// Nyquist rate); damping ratios beyond 5; speed, attitude and ramp limits beyond what any helicopter flies.
constexpr double kMaxRate_rad_s = 20.0;
constexpr double kMaxDamping = 5.0;

// The table of gains: name in the file -> field, the kind of unit it needs and its largest value.
const std::map<std::string, GainSpec>& gain_table() {
  static const std::map<std::string, GainSpec> table{
      {"roll_frequency", {&Gains::roll_frequency_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"roll_damping", {&Gains::roll_damping, Kind::Dimensionless, kMaxDamping}},
      {"pitch_frequency", {&Gains::pitch_frequency_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"pitch_damping", {&Gains::pitch_damping, Kind::Dimensionless, kMaxDamping}},
      {"heading_frequency", {&Gains::heading_frequency_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"heading_damping", {&Gains::heading_damping, Kind::Dimensionless, kMaxDamping}},
      {"heading_integral", {&Gains::heading_integral_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"vertical_speed_bandwidth", {&Gains::vertical_speed_bandwidth_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"altitude_bandwidth", {&Gains::altitude_bandwidth_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"altitude_integral", {&Gains::altitude_integral_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"vertical_speed_limit", {&Gains::vertical_speed_limit_mps, Kind::Velocity, 30.0}},
      {"velocity_bandwidth", {&Gains::velocity_bandwidth_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"position_bandwidth", {&Gains::position_bandwidth_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"position_integral", {&Gains::position_integral_rad_s, Kind::AngularRate, kMaxRate_rad_s}},
      {"velocity_limit", {&Gains::velocity_limit_mps, Kind::Velocity, 100.0}},
      {"attitude_limit", {&Gains::attitude_limit_rad, Kind::Angle, 60.0 * 3.14159265358979323846 / 180.0}},
      {"handover_ramp", {&Gains::handover_ramp_s, Kind::Time, 60.0}},
  };
  return table;
}

std::string attr(xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

std::string text(xmlNode* n) {
  xmlChar* v = xmlNodeGetContent(n);
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

// One <gain> element into `g`; errors appended with file:line.
void read_gain(const std::string& path, xmlNode* n, Gains& g, std::map<std::string, int>& seen,
               std::vector<std::string>& errors) {
  const std::string where = path + ":" + std::to_string(xmlGetLineNo(n)) + ": gain[" + attr(n, "name") + "]: ";
  const auto it = gain_table().find(attr(n, "name"));
  if (it == gain_table().end()) return errors.push_back(where + "unknown gain name");
  if (seen[it->first]++ > 0) return errors.push_back(where + "given more than once");
  const auto parsed = units::parse_quantity(text(n) + attr(n, "unit"), {it->second.kind});
  if (!parsed.ok()) return errors.push_back(where + parsed.error);
  if (!(parsed.si >= 0.0)) return errors.push_back(where + "must not be negative");
  if (parsed.si > it->second.max_si) {
    return errors.push_back(where + units::format(parsed.si, it->second.kind) + " is above its largest value, " +
                            units::format(it->second.max_si, it->second.kind));
  }
  g.*(it->second.field) = parsed.si;
}

}  // namespace

GainsLoad load_gains(const std::string& path) {
  GainsLoad out;
  // The safe reader of helix/common/xml_input.hpp: no DOCTYPE, entities or network, one-line messages.
  const xml::Document doc = xml::read_file(path, [&](const xml::Message& m) {
    out.errors.push_back(path + ":" + std::to_string(m.line) + ": " + m.text);
  });
  if (!doc) {
    if (out.errors.empty()) out.errors.push_back(path + ":0: cannot read file");
    return out;
  }
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!root || std::strcmp(reinterpret_cast<const char*>(root->name), "autopilot") != 0) {
    out.errors.push_back(path + ":" + std::to_string(root ? xmlGetLineNo(root) : 0) + ": root element must be <autopilot>");
    return out;
  }
  // Every <gain> child; anything else is an error.
  std::map<std::string, int> seen;
  for (xmlNode* n = root->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    if (std::strcmp(reinterpret_cast<const char*>(n->name), "gain") == 0) {
      read_gain(path, n, out.gains, seen, out.errors);
    } else {
      out.errors.push_back(path + ":" + std::to_string(xmlGetLineNo(n)) + ": " +
                           reinterpret_cast<const char*>(n->name) + ": unknown element (expected <gain>)");
    }
  }
  for (const auto& [name, spec] : gain_table())
    if (seen.count(name) == 0) out.errors.push_back(path + ":" + std::to_string(xmlGetLineNo(root)) + ": autopilot: gain '" + name + "' is missing");
  if (!out.errors.empty()) out.gains = Gains{};
  return out;
}

}  // namespace helix::autopilot
