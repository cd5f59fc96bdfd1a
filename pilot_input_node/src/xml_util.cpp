// libxml2 helpers: parse, element/attribute access, error collection with line numbers.
#include "xml_util.hpp"

#include "helix/common/text.hpp"
#include "helix/common/xml_input.hpp"
#include "helix/pilot/config_error.hpp"

namespace helix::pilot {

namespace {
std::string join_lines(const std::vector<std::string>& lines) {
  std::string all;
  for (const auto& l : lines) all += (all.empty() ? "" : "\n") + l;
  return all;
}
}  // namespace

ConfigError::ConfigError(const std::vector<std::string>& errs) : std::runtime_error(join_lines(errs)), errors(errs) {}

namespace xml {

Doc read(const std::string& path) {
  // The safe reader of helix/common/xml_input.hpp: no DOCTYPE, entities or network, one-line messages.
  std::vector<std::string> errors;
  ::helix::xml::Document doc = ::helix::xml::read_file(path, [&](const ::helix::xml::Message& m) {
    errors.push_back(path + ":" + std::to_string(m.line) + ": document: " + m.text);
  });
  if (!doc) throw ConfigError(errors.empty() ? std::vector<std::string>{path + ":0: document: cannot be read"} : errors);
  return Doc(doc.release(), xmlFreeDoc);
}

bool is_element(const xmlNode* n, const char* name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

std::optional<std::string> attribute(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return std::nullopt;
  std::string s = reinterpret_cast<const char*>(v);
  xmlFree(v);
  return s;
}

const xmlNode* child(const xmlNode* n, const char* name) {
  for (const xmlNode* c = n->children; c; c = c->next)
    if (is_element(c, name)) return c;
  return nullptr;
}

std::string text(const xmlNode* n) {
  xmlChar* t = xmlNodeGetContent(n);
  std::string s = t ? reinterpret_cast<const char*>(t) : "";
  xmlFree(t);
  return s;
}

std::optional<double> to_number(const std::string& s) {
  const ::helix::text::Number n = ::helix::text::parse_real(s);  // finite and normal only
  if (!n.ok()) return std::nullopt;
  return n.value;
}

void Reporter::add(const xmlNode* n, const std::string& element, const std::string& message) {
  errors.push_back(file + ":" + std::to_string(n ? xmlGetLineNo(n) : 0) + ": " + element + ": " + message);
}

}  // namespace xml
}  // namespace helix::pilot
