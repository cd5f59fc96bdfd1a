// Log XML reader (spec.hpp: load_log_xml): <log><file name= topic=><column name=/>...</file></log>.
// Every error is collected as "path:line: element: message" and thrown together; nothing half-loaded.
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <memory>
#include <string>
#include <vector>

#include "helix/common/input_file.hpp"
#include "helix/common/text.hpp"
#include "helix/logger/spec.hpp"

namespace helix::logger {
namespace {

struct DocDeleter {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};

// Error collector: "path:line: element: message".
struct Errors {
  std::string path;
  std::vector<std::string> lines;
  void add(const xmlNode* node, const std::string& message) {
    lines.push_back(path + ":" + std::to_string(xmlGetLineNo(node)) + ": " +
                    reinterpret_cast<const char*>(node->name) + ": " + message);
  }
};

// The attribute `name` of `node`, or "" when absent.
std::string attribute(const xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return "";
  std::string out(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return out;
}

bool is_element(const xmlNode* node, const char* name) {
  return node->type == XML_ELEMENT_NODE && xmlStrcmp(node->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

// Reads one <file> element into `spec`; problems go to `errors`.
void read_file_element(const xmlNode* file, Errors& errors, std::vector<FileSpec>& specs) {
  FileSpec spec;
  spec.name = attribute(file, "name");
  if (const std::string err = file_name_error(spec.name); !err.empty()) errors.add(file, "name: " + err);
  try {
    spec.topic = topic_or_throw(attribute(file, "topic"));
  } catch (const std::invalid_argument& e) {
    errors.add(file, std::string("topic: ") + e.what());
    return;
  }
  std::vector<std::string> names;
  const std::size_t errors_before = errors.lines.size();
  for (const xmlNode* c = file->children; c != nullptr; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if (!is_element(c, "column")) {
      errors.add(c, "unexpected element (expected <column name=\"...\"/>)");
      continue;
    }
    names.push_back(attribute(c, "name"));
    // Check each column here so that the error carries the column's own line.
    try {
      resolve_columns(spec.topic, {names.back()});
    } catch (const std::invalid_argument& e) {
      if (names.back() != "sim_time_s" && names.back() != "time") errors.add(c, e.what());
      names.pop_back();
    }
  }
  // A file whose columns were all wrong has had its errors already.
  if (names.empty() && errors.lines.size() > errors_before) return;
  try {
    spec.columns = resolve_columns(spec.topic, names);
    specs.push_back(spec);
  } catch (const std::invalid_argument& e) {
    errors.add(file, e.what());
  }
}

}  // namespace

std::vector<FileSpec> load_log_xml(const std::string& path) {
  // Read as every user file is (regular files of a bounded size, the system's reason when it cannot be opened).
  std::string bytes;
  if (const std::string problem = io::read_input_file(path, bytes); !problem.empty())
    throw std::invalid_argument(path + ": " + problem);
  std::unique_ptr<xmlDoc, DocDeleter> doc(xmlReadMemory(bytes.data(), static_cast<int>(bytes.size()), path.c_str(),
                                                        nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    throw std::invalid_argument(path + ":" + std::to_string(e ? e->line : 0) + ": " +
                                text::one_line(e && e->message ? e->message : "not a well-formed XML file"));
  }
  Errors errors{path, {}};
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  std::vector<FileSpec> specs;
  if (root == nullptr || !is_element(root, "log")) {
    throw std::invalid_argument(path + ":" + std::to_string(root ? xmlGetLineNo(root) : 0) +
                                ": root element must be <log>");
  }
  for (const xmlNode* n = root->children; n != nullptr; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    if (is_element(n, "file")) {
      read_file_element(n, errors, specs);
    } else {
      errors.add(n, "unexpected element (expected <file>)");
    }
  }
  if (specs.empty() && errors.lines.empty()) errors.add(root, "no <file> elements");
  // Duplicate names are a whole-document error.
  if (errors.lines.empty()) {
    try {
      check_specs(specs);
    } catch (const std::invalid_argument& e) {
      errors.add(root, e.what());
    }
  }
  if (!errors.lines.empty()) {
    std::string all;
    for (const std::string& line : errors.lines) all += (all.empty() ? "" : "\n") + line;
    throw std::invalid_argument(all);
  }
  return specs;
}

}  // namespace helix::logger
