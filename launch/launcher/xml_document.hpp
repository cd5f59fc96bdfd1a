// Reading one launch file with libxml2 (the safe way of helix/common/xml_input.hpp: no DOCTYPE, no
// entities, no network): well-formedness and schema (launch.xsd) errors come back as
// "file:line: element: message", and elements and attributes are read through small helpers.
#pragma once

#include <libxml/tree.h>

#include <optional>
#include <string>
#include <vector>

#include "helix/common/xml_input.hpp"
#include "launch_plan.hpp"

namespace helix::launch {

// A launch file as read: its path, its lines (where elements start) and the document (null on error).
struct LaunchDocument {
  std::string path;
  std::vector<std::string> lines;
  xml::Document doc;
};

// Parses `path` and validates it against the compiled-in schema. On any error the document is null and
// the errors (each with its line) are appended to `errors`.
LaunchDocument read_launch_document(const std::string& path, Errors& errors);

// The attribute `name` of `element`, or nothing.
std::optional<std::string> attribute(const xmlNode* element, const char* name);

// The element's name ("node", "arg", ...).
std::string element_name(const xmlNode* element);

// The line of the element's "<name" in the file.
long start_line(const LaunchDocument& file, const xmlNode* element);

// "file:line: element: message" for an element of the file, on one line, long values abbreviated.
std::string located(const LaunchDocument& file, const xmlNode* element, const std::string& message);

}  // namespace helix::launch
