// Safe reading of XML input files (xml_input.hpp).
#include "helix/common/xml_input.hpp"

#include "helix/common/input_file.hpp"
#include "helix/common/text.hpp"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

namespace helix::xml {
namespace {

// Parser options: line numbers beyond 65535, no network. Deliberately absent: XML_PARSE_NOENT (entity
// substitution), XML_PARSE_DTDLOAD, XML_PARSE_DTDATTR (default attributes), XML_PARSE_DTDVALID,
// XML_PARSE_XINCLUDE and XML_PARSE_HUGE (libxml2's limits on text and nesting stay in force).
constexpr int kParseOptions = XML_PARSE_NONET | XML_PARSE_BIG_LINES;

// What one parse or validation collects; reached from libxml2's callbacks (through the parser context's
// _private for the parser).
struct ParseState {
  const Sink* sink;
  int messages = 0;
  int doctype_line = 0;
};

void deliver(ParseState& state, const xmlError* e) {
  const auto* node = static_cast<const xmlNode*>(e->node);
  if (node != nullptr && node->type != XML_ELEMENT_NODE) node = nullptr;
  int line = e->line;
  if (line <= 0 && node != nullptr) line = static_cast<int>(xmlGetLineNo(node));
  ++state.messages;
  const std::string_view raw = e->message != nullptr ? e->message : "unknown libxml2 error";
  std::string message = text::one_line(raw);
  // libxml2 ends its messages with a newline; one that would exceed its 64000-character limit (a value of a
  // million characters quoted in it) comes back as its first 150 characters only (XML_GET_VAR_STR).
  if (e->message != nullptr && !raw.ends_with('\n')) message += " ... [libxml2 cut its message short]";
  (*state.sink)(Message{line, node, std::move(message)});
}

// Parser errors raised with the parser context (userData is the context itself).
void on_parser_error(void* context, xmlErrorPtr e) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(context);
  if (ctxt != nullptr && ctxt->_private != nullptr) deliver(*static_cast<ParseState*>(ctxt->_private), e);
}

// Errors raised without a context during the parse, and schema errors.
void on_error(void* state, xmlErrorPtr e) { deliver(*static_cast<ParseState*>(state), e); }

// A schema from its parser context, the messages given to `sink`.
Schema parse_schema(xmlSchemaParserCtxtPtr parser, const Sink& sink) {
  if (parser == nullptr) {
    sink(Message{0, nullptr, "libxml2 cannot create a schema parser (out of memory)"});
    return nullptr;
  }
  ParseState state{&sink};
  xmlSchemaSetParserStructuredErrors(parser, on_error, &state);
  xmlSetStructuredErrorFunc(&state, on_error);
  Schema schema(xmlSchemaParse(parser));
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  xmlSchemaFreeParserCtxt(parser);
  return schema;
}

// SAX internalSubset: called at every <!DOCTYPE ...>, before its internal subset is read. Stops the parse
// there, so that no entity or attribute declaration of it is ever processed.
void on_doctype(void* context, const xmlChar*, const xmlChar*, const xmlChar*) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(context);
  auto* state = static_cast<ParseState*>(ctxt->_private);
  if (state != nullptr && state->doctype_line == 0) state->doctype_line = ctxt->input != nullptr ? ctxt->input->line : 1;
  xmlStopParser(ctxt);
}

struct ParserFree {
  void operator()(xmlParserCtxt* p) const { xmlFreeParserCtxt(p); }
};

// The whole file, or a message: regular files of at most kMaxFileBytes only.
bool read_bytes(const std::string& path, std::string& bytes, const Sink& sink) {
  const std::string problem = io::read_input_file(path, bytes, kMaxFileBytes);
  if (!problem.empty()) sink(Message{0, nullptr, problem});
  return problem.empty();
}

}  // namespace

Document read_file(const std::string& path, const Sink& sink, std::string* bytes_out) {
  std::string local;
  std::string& bytes = bytes_out != nullptr ? *bytes_out : local;
  if (!read_bytes(path, bytes, sink)) return nullptr;
  std::unique_ptr<xmlParserCtxt, ParserFree> ctxt(xmlNewParserCtxt());
  if (!ctxt || ctxt->sax == nullptr) {
    sink(Message{0, nullptr, "libxml2 cannot create a parser (out of memory)"});
    return nullptr;
  }
  ParseState state{&sink};
  ctxt->sax->internalSubset = on_doctype;
  ctxt->sax->serror = on_parser_error;
  ctxt->_private = &state;  // xmlCtxtReadMemory's reset keeps the SAX handlers and _private
  xmlSetStructuredErrorFunc(&state, on_error);
  Document doc(xmlCtxtReadMemory(ctxt.get(), bytes.data(), static_cast<int>(bytes.size()), path.c_str(), nullptr,
                                 kParseOptions));
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  if (state.doctype_line > 0) {
    sink(Message{state.doctype_line, nullptr,
                 "a <!DOCTYPE> is not accepted: a DTD can add default attribute values (such as units) and "
                 "entities that change what the file says; remove the DOCTYPE declaration"});
    return nullptr;
  }
  if (!doc || state.messages > 0 || ctxt->wellFormed == 0) {
    if (state.messages == 0) sink(Message{0, nullptr, "not a well-formed XML file"});
    return nullptr;
  }
  return doc;
}

Schema read_schema_file(const std::string& path, const Sink& sink) {
  return parse_schema(xmlSchemaNewParserCtxt(path.c_str()), sink);
}

Schema read_schema_memory(const std::string& text, const Sink& sink) {
  return parse_schema(xmlSchemaNewMemParserCtxt(text.data(), static_cast<int>(text.size())), sink);
}

bool validate(xmlDoc* doc, xmlSchema* schema, const Sink& sink) {
  std::unique_ptr<xmlSchemaValidCtxt, decltype(&xmlSchemaFreeValidCtxt)> valid(xmlSchemaNewValidCtxt(schema),
                                                                               &xmlSchemaFreeValidCtxt);
  if (!valid) {
    sink(Message{0, nullptr, "libxml2 cannot create a schema validator (out of memory)"});
    return false;
  }
  ParseState state{&sink};
  xmlSchemaSetValidStructuredErrors(valid.get(), on_error, &state);
  const int rc = xmlSchemaValidateDoc(valid.get(), doc);
  if (rc != 0 && state.messages == 0) sink(Message{0, nullptr, "does not match the schema (libxml2 code " + std::to_string(rc) + ")"});
  return rc == 0;
}

}  // namespace helix::xml
