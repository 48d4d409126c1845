#include <doctest/doctest.h>

#include "io/osim/OsimDiagnostics.h"
#include "io/osim/XmlTree.h"

using namespace sinew::io;

namespace {
std::string errorOf(std::string_view text) {
  try {
    parseXml(text, "test.osim");
  } catch (const OsimError& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST_CASE("XmlTree: elements keep their source lines, attributes and trimmed text") {
  const XmlDocument doc = parseXml(
      "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n  <Model name=\"m\">\n"
      "    <!-- a comment -->\n    <gravity>   0 -9.8 0  </gravity>\n"
      "    <credits>a <!--x--> b</credits>\n  </Model>\n</OpenSimDocument>\n",
      "t.osim");
  CHECK(doc.hasOpenSimDocumentRoot);
  CHECK(doc.version == 30000);
  CHECK(doc.originalVersion == 30000);
  const XmlElement* model = doc.root.child("Model");
  REQUIRE(model);
  CHECK(model->line == 3);
  CHECK(model->name() == "m");
  REQUIRE(model->children.size() == 2);  // the comment is dropped
  CHECK(model->children[0].line == 5);
  CHECK(model->children[0].text == "0 -9.8 0");
  CHECK(model->children[1].text == "a  b");  // text around a comment is joined
}

TEST_CASE("XmlTree: CRLF line endings read like LF, lines still counted") {
  const XmlDocument doc =
      parseXml("<OpenSimDocument Version=\"40000\">\r\n<Model>\r\n<credits>x\r\ny</credits>"
               "\r\n</Model>\r\n</OpenSimDocument>\r\n",
               "crlf.osim");
  const XmlElement& credits = doc.root.child("Model")->children.at(0);
  CHECK(credits.line == 3);
  CHECK(credits.text == "x\ny");
}

TEST_CASE("XmlTree: malformed XML names the file and the line") {
  const std::string message =
      errorOf("<OpenSimDocument Version=\"40000\">\n<Model>\n<mass>1</mas>\n</Model>\n");
  CHECK(message.find("test.osim") != std::string::npos);
  CHECK(message.find("line 3") != std::string::npos);  // tinyxml2 names the unclosed <mass>
  CHECK(message.find("mass") != std::string::npos);
  CHECK(message.find("malformed XML") != std::string::npos);
  CHECK(errorOf("").find("the file is empty") != std::string::npos);
}

TEST_CASE("XmlTree: a file without an OpenSimDocument root has the legacy version") {
  const XmlDocument doc = parseXml("<AnalyzeTool name=\"a\"><model_file>x</model_file></AnalyzeTool>", "s.xml");
  CHECK_FALSE(doc.hasOpenSimDocumentRoot);
  CHECK(doc.version == XmlDocument::kNoVersion);
  CHECK(doc.root.tag == "AnalyzeTool");
}

TEST_CASE("XmlTree: a bad Version attribute is an error naming the line and the remedy") {
  const std::string message = errorOf("\n<OpenSimDocument Version=\"4.0\"><Model/></OpenSimDocument>");
  CHECK(message.find("line 2") != std::string::npos);
  CHECK(message.find("Version=\"4.0\"") != std::string::npos);
  CHECK(message.find("major*10000") != std::string::npos);
}

TEST_CASE("XmlTree: formatting then parsing gives the same tree, special characters escaped") {
  XmlElement root("OpenSimDocument", 1);
  root.setAttribute("Version", "40600");
  XmlElement& model = root.addChild("Model", 2);
  model.setAttribute("name", "a<b & \"c\"");
  model.addChild("credits", 3, "x < y & z > w");
  model.addChild("empty", 4);
  const XmlDocument back = parseXml(formatXml(root), "formatted");
  const XmlElement* m = back.root.child("Model");
  REQUIRE(m);
  CHECK(m->name() == "a<b & \"c\"");
  CHECK(m->childText("credits") == "x < y & z > w");
  CHECK(m->child("empty"));
  CHECK(back.version == 40600);
}
