// XML input files read the one safe way, for the configuration reader and the launch-file reader:
//  - no DTD: a document with a <!DOCTYPE> is refused (a DTD can add default attribute values, such as a
//    unit, and entities that change what the file says), and nothing is loaded from the network or from
//    other files (no external entities, no XInclude);
//  - files only, regular and at most kMaxFileBytes long;
//  - every libxml2 message (parser and schema) comes back with its line, on one line, with any long value
//    it quotes abbreviated.
#pragma once

#include "helix/common/input_file.hpp"

#include <libxml/tree.h>
#include <libxml/xmlschemas.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace helix::xml {

struct DocFree {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};
using Document = std::unique_ptr<xmlDoc, DocFree>;

struct SchemaFree {
  void operator()(xmlSchema* schema) const { xmlSchemaFree(schema); }
};
using Schema = std::unique_ptr<xmlSchema, SchemaFree>;

// Largest input file accepted (input_file.hpp).
inline constexpr std::size_t kMaxFileBytes = io::kMaxInputFileBytes;

// One problem: its line (0 when unknown), the element it is about (null when none), one line of text.
struct Message {
  int line = 0;
  const xmlNode* node = nullptr;
  std::string text;
};
using Sink = std::function<void(const Message&)>;

// Parses the file at `path`. On any problem (missing, not a regular file, too large, not well-formed,
// a DOCTYPE) returns null and gives every message to `sink`. `bytes`, when given, receives the file as read.
Document read_file(const std::string& path, const Sink& sink, std::string* bytes = nullptr);

// Parses an XSD from a file or from memory; null with the messages given to `sink` when it does not parse.
Schema read_schema_file(const std::string& path, const Sink& sink);
Schema read_schema_memory(const std::string& text, const Sink& sink);

// Validates `doc` against `schema`; false with every message given to `sink`.
bool validate(xmlDoc* doc, xmlSchema* schema, const Sink& sink);

}  // namespace helix::xml
