// libxml2 reading and schema validation of launch files, with every error located by file and line.
#include "xml_document.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "helix/common/text.hpp"
#include "schema.hpp"

namespace helix::launch {
namespace {

// The file's lines.
std::vector<std::string> split_lines(const std::string& bytes) {
  std::vector<std::string> lines;
  std::istringstream in(bytes);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// libxml2 numbers an element by the line where its start tag ends; a tag spread over several lines is
// reported at the line of its "<name" instead (searching upwards from libxml2's line).
long element_start_line(const std::vector<std::string>& lines, const xmlNode* element) {
  long line = xmlGetLineNo(element);
  std::string open(1, '<');
  open += reinterpret_cast<const char*>(element->name);
  for (long l = std::min<long>(line, static_cast<long>(lines.size())); l >= 1 && l > line - 50; --l) {
    const std::string& text = lines[static_cast<size_t>(l - 1)];
    for (size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      size_t after = at + open.size();
      if (after == text.size() || text[after] == ' ' || text[after] == '\t' || text[after] == '/' ||
          text[after] == '>')
        return l;
    }
  }
  return line;
}

// Turns libxml2's "Element 'foo': message" into ("foo", "message"); other messages keep "xml".
xml::Sink collect(const std::string& file, const std::vector<std::string>& lines, Errors& errors) {
  return [&file, &lines, &errors](const xml::Message& m) {
    std::string message = m.text;
    std::string element = "xml";
    const std::string prefix = "Element '";
    if (message.rfind(prefix, 0) == 0) {
      size_t close = message.find("': ", prefix.size());
      if (close != std::string::npos) {
        element = message.substr(prefix.size(), close - prefix.size());
        message = message.substr(close + 3);
      }
    }
    long line = m.line;
    if (m.node != nullptr) line = element_start_line(lines, m.node);
    errors.push_back(file + ":" + std::to_string(line) + ": " + element + ": " + message);
  };
}

// The compiled schema, parsed once per process.
xmlSchema* launch_schema() {
  static const xml::Schema schema = xml::read_schema_memory(launch_schema_xsd(), [](const xml::Message&) {});
  return schema.get();
}

}  // namespace

LaunchDocument read_launch_document(const std::string& path, Errors& errors) {
  LaunchDocument file;
  file.path = path;
  size_t errors_before = errors.size();
  std::string bytes;
  xml::Document doc = xml::read_file(path, collect(file.path, file.lines, errors), &bytes);
  if (!doc) {
    if (errors.size() == errors_before) errors.push_back(path + ":0: xml: cannot read the file");
    return file;
  }
  file.lines = split_lines(bytes);
  // Structure: the schema names the unexpected element or attribute and its line.
  xmlSchema* schema = launch_schema();
  if (schema == nullptr) {
    errors.push_back(path + ":0: launch.xsd: the compiled-in schema does not parse (build problem)");
    return file;
  }
  if (!xml::validate(doc.get(), schema, collect(file.path, file.lines, errors))) {
    if (errors.size() == errors_before) errors.push_back(path + ":0: launch: does not match launch.xsd");
    return file;
  }
  file.doc = std::move(doc);
  return file;
}

std::optional<std::string> attribute(const xmlNode* element, const char* name) {
  xmlChar* value = xmlGetProp(element, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return std::nullopt;
  std::string text(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return text;
}

long start_line(const LaunchDocument& file, const xmlNode* element) { return element_start_line(file.lines, element); }

std::string element_name(const xmlNode* element) {
  return reinterpret_cast<const char*>(element->name);
}

std::string located(const LaunchDocument& file, const xmlNode* element, const std::string& message) {
  return file.path + ":" + std::to_string(start_line(file, element)) + ": " + element_name(element) + ": " +
         text::one_line(message);
}

}  // namespace helix::launch
