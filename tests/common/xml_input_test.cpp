// XML input read the safe way (xml_input.hpp): no DOCTYPE (so no default attributes, entities, external
// files or network), regular files of bounded size only, every message with its line on one line.
#include "helix/common/xml_input.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Read {
  helix::xml::Document doc;
  std::vector<helix::xml::Message> messages;
};

std::string write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "xml_input_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

Read read(const std::string& path) {
  Read r;
  r.doc = helix::xml::read_file(path, [&](const helix::xml::Message& m) { r.messages.push_back(m); });
  return r;
}

std::string all(const Read& r) {
  std::string out;
  for (const auto& m : r.messages) out += std::to_string(m.line) + ": " + m.text + "\n";
  return out;
}

TEST(XmlInput, PlainDocumentReads) {
  const Read r = read(write("plain.xml", "<?xml version=\"1.0\"?>\n<a><b unit=\"kg\"> 1 &amp; 2 &#65;</b></a>\n"));
  ASSERT_TRUE(r.doc) << all(r);
  EXPECT_TRUE(r.messages.empty());
}

// A DTD's ATTLIST default would make <mass> read as pounds. Refused at the DOCTYPE's line.
TEST(XmlInput, DoctypeWithDefaultAttributeIsRefused) {
  const Read r = read(write("attlist.xml", "<?xml version=\"1.0\"?>\n<!DOCTYPE a [\n<!ATTLIST mass unit CDATA \"lb\">\n]>\n"
                                           "<a><mass> 5805 </mass></a>\n"));
  EXPECT_FALSE(r.doc);
  ASSERT_EQ(r.messages.size(), 1u) << all(r);
  EXPECT_EQ(r.messages[0].line, 2);
  EXPECT_NE(r.messages[0].text.find("a <!DOCTYPE> is not accepted"), std::string::npos);
}

// External entities, parameter entities and entity expansion bombs never get read: the parse stops at
// the DOCTYPE, so a file named by an entity is not opened either.
TEST(XmlInput, EntitiesOfADoctypeAreNeverExpanded) {
  const std::string secret = write("secret.txt", "secret");
  for (const std::string& dtd :
       {"<!ENTITY e SYSTEM \"file://" + secret + "\">", std::string("<!ENTITY % p SYSTEM \"http://127.0.0.1:1/x.dtd\"> %p;"),
        std::string("<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">"
                    "<!ENTITY c \"&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;\"><!ENTITY d \"&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;\">")}) {
    const Read r = read(write("entity.xml", "<?xml version=\"1.0\"?>\n<!DOCTYPE a [" + dtd + "]>\n<a>&e;&d;</a>\n"));
    EXPECT_FALSE(r.doc);
    ASSERT_EQ(r.messages.size(), 1u) << all(r);
    EXPECT_NE(r.messages[0].text.find("DOCTYPE"), std::string::npos) << all(r);
    EXPECT_EQ(r.messages[0].text.find("secret"), std::string::npos) << all(r);
  }
}

// Without a DTD an entity reference is a well-formedness error with its line, and a schema never sees
// an entity node (libxml2's "Internal error: xmlSchemaVDocWalk").
TEST(XmlInput, UndefinedEntityIsAWellFormednessError) {
  const Read r = read(write("undefined.xml", "<?xml version=\"1.0\"?>\n<a>\n<b>&r;</b>\n</a>\n"));
  EXPECT_FALSE(r.doc);
  ASSERT_FALSE(r.messages.empty());
  EXPECT_EQ(r.messages[0].line, 3);
  EXPECT_EQ(r.messages[0].text, "Entity 'r' not defined");
  for (const auto& m : r.messages) EXPECT_EQ(m.text.find("xmlSchemaVDocWalk"), std::string::npos);
}

// libxml2's two-line messages ("...\nBytes: 0xFF ...") arrive as one line.
TEST(XmlInput, MessagesAreOneLine) {
  const Read r = read(write("latin1.xml", "<?xml version=\"1.0\"?>\n<a>\n\xff</a>\n"));
  EXPECT_FALSE(r.doc);
  ASSERT_FALSE(r.messages.empty());
  for (const auto& m : r.messages) EXPECT_EQ(m.text.find('\n'), std::string::npos) << m.text;
  EXPECT_NE(r.messages[0].text.find("; Bytes: 0xFF"), std::string::npos) << all(r);
  EXPECT_EQ(r.messages[0].line, 3);
}

TEST(XmlInput, OnlyRegularFilesOfBoundedSize) {
  EXPECT_NE(all(read("/dev/zero")).find("not a regular file"), std::string::npos);
  EXPECT_NE(all(read("/nonexistent.xml")).find("cannot open the file: No such file or directory"), std::string::npos);
  const std::string big = write("big.xml", "<a/>");
  fs::resize_file(big, helix::xml::kMaxFileBytes + 1);
  EXPECT_NE(all(read(big)).find("more than the 16 MiB"), std::string::npos) << all(read(big));
  EXPECT_NE(all(read(write("empty.xml", ""))).find("Document is empty"), std::string::npos);
}

TEST(XmlInput, SchemaMessagesCarryTheirLine) {
  const std::string xsd =
      "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\"><xs:element name=\"a\"><xs:complexType><xs:sequence>"
      "<xs:element name=\"b\" type=\"xs:double\"/></xs:sequence></xs:complexType></xs:element></xs:schema>";
  std::vector<helix::xml::Message> schema_messages;
  const helix::xml::Schema schema =
      helix::xml::read_schema_memory(xsd, [&](const helix::xml::Message& m) { schema_messages.push_back(m); });
  ASSERT_TRUE(schema) << (schema_messages.empty() ? "" : schema_messages[0].text);
  Read r = read(write("invalid.xml", "<?xml version=\"1.0\"?>\n<a>\n<b>x</b>\n</a>\n"));
  ASSERT_TRUE(r.doc);
  EXPECT_FALSE(helix::xml::validate(r.doc.get(), schema.get(), [&](const helix::xml::Message& m) { r.messages.push_back(m); }));
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].line, 3);
  ASSERT_NE(r.messages[0].node, nullptr);
  EXPECT_NE(r.messages[0].text.find("'x' is not a valid value of the atomic type 'xs:double'"), std::string::npos);
}

}  // namespace
