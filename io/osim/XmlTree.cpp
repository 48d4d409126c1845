#include "io/osim/XmlTree.h"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <fstream>

#include "io/osim/OsimDiagnostics.h"

namespace sinew::io {

std::string_view XmlElement::attribute(std::string_view attributeName) const {
  for (const XmlAttribute& a : attributes)
    if (a.name == attributeName) return a.value;
  return {};
}

bool XmlElement::hasAttribute(std::string_view attributeName) const {
  return std::any_of(attributes.begin(), attributes.end(),
                     [&](const XmlAttribute& a) { return a.name == attributeName; });
}

void XmlElement::setAttribute(std::string_view attributeName, std::string value) {
  for (XmlAttribute& a : attributes)
    if (a.name == attributeName) {
      a.value = std::move(value);
      return;
    }
  attributes.push_back({std::string(attributeName), std::move(value)});
}

const XmlElement* XmlElement::child(std::string_view childTag) const {
  for (const XmlElement& c : children)
    if (c.tag == childTag) return &c;
  return nullptr;
}

XmlElement* XmlElement::child(std::string_view childTag) {
  for (XmlElement& c : children)
    if (c.tag == childTag) return &c;
  return nullptr;
}

std::optional<std::string_view> XmlElement::childText(std::string_view childTag) const {
  const XmlElement* c = child(childTag);
  if (!c) return std::nullopt;
  return std::string_view(c->text);
}

XmlElement& XmlElement::addChild(std::string childTag, int childLine, std::string childText) {
  return children.emplace_back(std::move(childTag), childLine, std::move(childText));
}

XmlElement& XmlElement::childOrAdd(std::string_view childTag) {
  if (XmlElement* c = child(childTag)) return *c;
  return addChild(std::string(childTag), line);
}

std::optional<XmlElement> XmlElement::takeChild(std::string_view childTag) {
  for (auto it = children.begin(); it != children.end(); ++it)
    if (it->tag == childTag) {
      XmlElement out = std::move(*it);
      children.erase(it);
      return out;
    }
  return std::nullopt;
}

int XmlElement::removeChildren(std::string_view childTag) {
  const auto n = std::erase_if(children, [&](const XmlElement& c) { return c.tag == childTag; });
  return static_cast<int>(n);
}

bool XmlElement::renameChild(std::string_view from, std::string_view to) {
  XmlElement* c = child(from);
  if (!c) return false;
  c->tag = std::string(to);
  return true;
}

namespace {

constexpr std::string_view kSpaces = " \t\r\n\f\v";

std::string trimmed(std::string_view s) {
  const std::size_t b = s.find_first_not_of(kSpaces);
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(kSpaces) - b + 1));
}

void convert(const tinyxml2::XMLElement& in, XmlElement& out) {
  out.tag = in.Name();
  out.line = in.GetLineNum();
  for (const tinyxml2::XMLAttribute* a = in.FirstAttribute(); a; a = a->Next())
    out.attributes.push_back({a->Name(), a->Value()});

  std::size_t elementCount = 0;
  const tinyxml2::XMLText* onlyText = nullptr;
  int textCount = 0;
  for (const tinyxml2::XMLNode* n = in.FirstChild(); n; n = n->NextSibling()) {
    if (n->ToElement()) ++elementCount;
    else if (const tinyxml2::XMLText* t = n->ToText()) {
      onlyText = t;
      ++textCount;
    }
  }
  if (textCount == 1) {
    out.text = trimmed(onlyText->Value());
  } else if (textCount > 1) {  // text split by comments: join the pieces
    std::string joined;
    for (const tinyxml2::XMLNode* n = in.FirstChild(); n; n = n->NextSibling())
      if (const tinyxml2::XMLText* t = n->ToText()) joined += t->Value();
    out.text = trimmed(joined);
  }
  out.children.reserve(elementCount);
  for (const tinyxml2::XMLElement* c = in.FirstChildElement(); c; c = c->NextSiblingElement())
    convert(*c, out.children.emplace_back());
}

int parseVersion(const XmlElement& root, const std::string& source) {
  const std::string_view text = root.attribute("Version");
  if (!root.hasAttribute("Version")) return XmlDocument::kNoVersion;
  int version = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), version);
  if (ec != std::errc() || end != text.data() + text.size() || version <= 0)
    throw OsimError(source, root.line, "OpenSimDocument",
                    "Version=\"" + std::string(text) + "\" is not a positive integer",
                    "write the version as major*10000 + minor*100 + patch, e.g. Version=\"40000\"");
  return version;
}

}  // namespace

XmlDocument parseXml(std::string_view text, std::string source) {
  tinyxml2::XMLDocument dom(/*processEntities=*/true, tinyxml2::PRESERVE_WHITESPACE);
  const tinyxml2::XMLError status = dom.Parse(text.data(), text.size());
  if (status == tinyxml2::XML_ERROR_EMPTY_DOCUMENT)
    throw OsimError(source, 0, "", "the file is empty (no XML element)",
                    "give it an <OpenSimDocument> root holding a <Model>");
  if (status != tinyxml2::XML_SUCCESS)
    throw OsimError(source, dom.ErrorLineNum(), "",
                    std::string("malformed XML: ") + dom.ErrorStr(),
                    "fix the XML syntax at that line (an unclosed or mismatched tag, a stray '<' "
                    "or '&')");
  const tinyxml2::XMLElement* top = dom.RootElement();
  if (!top)
    throw OsimError(source, 1, "", "the file has no XML element",
                    "give it an <OpenSimDocument> root holding a <Model>");

  XmlDocument doc;
  doc.source = std::move(source);
  convert(*top, doc.root);
  doc.hasOpenSimDocumentRoot = doc.root.tag == "OpenSimDocument";
  doc.version = doc.hasOpenSimDocumentRoot ? parseVersion(doc.root, doc.source)
                                           : XmlDocument::kNoVersion;
  doc.originalVersion = doc.version;
  return doc;
}

XmlDocument readXmlFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw OsimError(path.string(), 0, "", "cannot open the file",
                    "check that the path exists and is readable");
  in.seekg(0, std::ios::end);  // one read of the whole file (an istreambuf copy costs 1 ms per MB)
  std::string text(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)), '\0');
  in.seekg(0);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return parseXml(text, path.string());
}

namespace {

void print(const XmlElement& e, tinyxml2::XMLPrinter& printer) {
  printer.OpenElement(e.tag.c_str());
  for (const XmlAttribute& a : e.attributes) printer.PushAttribute(a.name.c_str(), a.value.c_str());
  if (!e.text.empty()) printer.PushText(e.text.c_str());
  for (const XmlElement& c : e.children) print(c, printer);
  printer.CloseElement(/*compactMode=*/!e.text.empty());
}

// tinyxml2 indents with four spaces; OpenSim files use tabs.
class TabPrinter : public tinyxml2::XMLPrinter {
 public:
  TabPrinter() : tinyxml2::XMLPrinter(nullptr, /*compact=*/false) {}

 protected:
  void PrintSpace(int depth) override {
    for (int i = 0; i < depth; ++i) Write("\t", 1);
  }
};

}  // namespace

std::string formatXml(const XmlElement& root) {
  TabPrinter printer;
  printer.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\" ");
  print(root, printer);
  return std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
}

std::string formatXmlElement(const XmlElement& element) {
  TabPrinter printer;
  print(element, printer);
  return std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
}

}  // namespace sinew::io
