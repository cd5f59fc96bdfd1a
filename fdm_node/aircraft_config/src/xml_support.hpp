// Internal helpers of the config reader: libxml2 document loading with XSD validation, DOM navigation,
// and reading numbers and quantities with units into SI, each within the range of its kind (limits.hpp),
// while collecting errors with their line.
#pragma once

#include "limits.hpp"

#include "helix/common/units.hpp"
#include "helix/common/xml_input.hpp"
#include "helix/config/aircraft_config.hpp"

#include <libxml/tree.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace helix::config::detail {

// Owns a parsed document.
using DocPtr = xml::Document;

// Where errors and notes of one file go. Readers record every problem and go on, returning NaN for a
// value they could not read, so that one run reports all errors; comparisons with NaN are false, so a
// semantic check on an unreadable value stays silent instead of cascading.
struct Ctx {
  std::string file;
  std::vector<LoadError>* errors;
  std::vector<std::string>* notes;
  void error(const xmlNode* node, std::string message) const;
  void note(std::string text) const { notes->push_back(std::move(text)); }
};

// Parses `path` (the safe way of xml_input.hpp: no DOCTYPE, no entities, no network) and validates it
// against `xsd_path`; on failure records libxml2's messages (with their lines) in ctx and returns null.
// Nothing is interpreted before this succeeds.
DocPtr load_validated(const Ctx& ctx, const std::string& path, const std::string& xsd_path);

// Element path of `node` below the document root, e.g. "propulsion/rotor[main]/radius".
std::string element_path(const xmlNode* node);
int line_of(const xmlNode* node);

// DOM navigation: element children by name, attributes, trimmed text.
const xmlNode* child(const xmlNode* parent, std::string_view name);
std::vector<const xmlNode*> children(const xmlNode* parent, std::string_view name);
std::string name_of(const xmlNode* node);
bool has_attr(const xmlNode* node, const char* name);
std::string attr(const xmlNode* node, const char* name);
std::string text(const xmlNode* node);

// The value of a number text: finite and not denormal (NaN and an error otherwise, text.hpp parse_real).
double number(const Ctx& ctx, const xmlNode* node, std::string_view text);
// An integer attribute within the range of its kind (0 and an error when missing, malformed or outside).
int int_attr(const Ctx& ctx, const xmlNode* node, const char* name, Limit limit);

// Whether the SI value `v` of the value called `name` lies within its kind's range; an error naming the
// range otherwise. NaN (a value already reported as unreadable) passes silently.
bool check_limit(const Ctx& ctx, const xmlNode* node, std::string_view name, double v, Limit limit);

// How unit="-" is read on an element whose quantity is dimensional (the paper's file writes "-" for
// the fuselage volume and the tail-rotor inflow time constant): as the SI unit of the kind, with a note.
enum class Dash { Reject, MeansSi };

// The factor to SI of node's unit="..." for a quantity of `kind` (NaN and an error when the unit is
// missing, unknown or of another kind). A dimensionless quantity may omit the unit.
double unit_factor(const Ctx& ctx, const xmlNode* node, units::Kind kind, Dash dash = Dash::Reject);

// <name unit="..."> value </name> below parent, in SI, in the unit family and range of `limit` (NaN and
// an error when missing, invalid or outside the range).
double quantity(const Ctx& ctx, const xmlNode* parent, std::string_view name, Limit limit, Dash dash = Dash::Reject);
// Same, for an optional element: `fallback` when absent.
double optional_quantity(const Ctx& ctx, const xmlNode* parent, std::string_view name, Limit limit, double fallback);

// Whether the whitespace-separated list `configs` (an <aircraft config="a.xml b.xml"> attribute) names `name`.
bool lists_name(const std::string& configs, const std::string& name);

// "8 m" / "-5 deg": an SI value shown in the unit family of its kind, for error messages.
std::string show(double si, units::Kind kind);

}  // namespace helix::config::detail
