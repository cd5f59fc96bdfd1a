// Small libxml2 helpers shared by the metrics and joystick-map readers (internal to pilot_core).
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace helix::pilot::xml {

using Doc = std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)>;

// Parses `path` (helix/common/xml_input.hpp: no DOCTYPE, entities or network) or throws ConfigError
// "path:line: document: message".
Doc read(const std::string& path);

bool is_element(const xmlNode* n, const char* name);
// Attribute value, or nothing when absent.
std::optional<std::string> attribute(const xmlNode* n, const char* name);
const xmlNode* child(const xmlNode* n, const char* name);
std::string text(const xmlNode* n);
// Whole-string number parse (surrounding blanks allowed): finite, not denormal (text.hpp parse_real).
std::optional<double> to_number(const std::string& s);

// Collects errors as "file:line: element: message".
struct Reporter {
  std::string file;
  std::vector<std::string> errors;
  void add(const xmlNode* n, const std::string& element, const std::string& message);
};

}  // namespace helix::pilot::xml
