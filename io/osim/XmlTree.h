#pragma once
// An XML element tree that keeps the source line of every element, built once
// from tinyxml2's DOM. The legacy upgrader moves and creates elements in it; a
// created element carries the line of the element it came from, so messages
// about upgraded content still point into the original file.
//
// Text: the concatenated text (and CDATA) children of an element, trimmed of
// leading and trailing whitespace; comments and processing instructions are
// dropped. tinyxml2 has already turned CRLF into LF.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sinew::io {

struct XmlAttribute {
  std::string name;
  std::string value;
};

class XmlElement {
 public:
  XmlElement() = default;
  XmlElement(std::string tag, int line, std::string text = {})
      : tag(std::move(tag)), text(std::move(text)), line(line) {}

  std::string tag;
  std::string text;
  int line = 0;
  std::vector<XmlAttribute> attributes;
  std::vector<XmlElement> children;

  /// The value of attribute `name`, empty if absent.
  std::string_view attribute(std::string_view name) const;
  bool hasAttribute(std::string_view name) const;
  void setAttribute(std::string_view name, std::string value);
  /// The `name` attribute (the component's name), empty if absent.
  std::string_view name() const { return attribute("name"); }

  /// The first child with this tag, or nullptr.
  const XmlElement* child(std::string_view childTag) const;
  XmlElement* child(std::string_view childTag);
  /// The text of the first child with this tag, or nullopt when there is none.
  std::optional<std::string_view> childText(std::string_view childTag) const;

  /// Appends a child and returns it (references into `children` may move).
  XmlElement& addChild(std::string childTag, int childLine, std::string childText = {});
  /// The first child with this tag, created at this element's line if absent.
  XmlElement& childOrAdd(std::string_view childTag);
  /// Removes and returns the first child with this tag.
  std::optional<XmlElement> takeChild(std::string_view childTag);
  /// Removes every child with this tag; returns how many were removed.
  int removeChildren(std::string_view childTag);
  /// Renames the first child with tag `from` to `to`; false if there is none.
  bool renameChild(std::string_view from, std::string_view to);
};

struct XmlDocument {
  std::string source;      // the path as given, for messages
  XmlElement root;         // <OpenSimDocument>, or the top element of a file without one
  int version = 0;         // the OpenSimDocument Version; kNoVersion if there is no root/attribute
  int originalVersion = 0; // the version as read, kept when the upgrader raises `version`
  bool hasOpenSimDocumentRoot = false;

  /// Files without a Version (setup files without an OpenSimDocument root, the
  /// oldest models) are treated as this version, as OpenSim does.
  static constexpr int kNoVersion = 10500;
};

/// Reads and parses an XML file. Throws OsimError naming the file and line for
/// unreadable files and malformed XML, and for a bad Version attribute.
XmlDocument readXmlFile(const std::filesystem::path& path);

/// Parses XML text already in memory; `source` names it in messages.
XmlDocument parseXml(std::string_view text, std::string source);

/// XML text of `root` wrapped in <?xml ...?>, indented with tabs, escaped.
std::string formatXml(const XmlElement& root);
/// XML text of one element (no declaration), for keeping raw components.
std::string formatXmlElement(const XmlElement& element);

}  // namespace sinew::io
