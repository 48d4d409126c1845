#include "io/osim/XmlValues.h"

#include <string>

#include "io/osim/OsimDiagnostics.h"

namespace sinew::io {
namespace {

std::string where(const XmlElement& e, const ValueSource& source) {
  std::string out(source.owner);
  if (!out.empty()) out += ", ";
  out += "<" + e.tag + ">";
  return out;
}

std::string quotedText(std::string_view text) {
  constexpr std::size_t kMax = 80;
  if (text.size() <= kMax) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, kMax)) + "...'";
}

}  // namespace

double readDouble(const XmlElement& e, const ValueSource& source) {
  const std::optional<double> v = tryParseDouble(e.text);
  if (v) return *v;
  if (isNanToken(e.text))
    throw OsimError(std::string(source.file), e.line, where(e, source),
                    "the value is NaN", "give a number (Inf and -Inf are accepted)");
  throw OsimError(std::string(source.file), e.line, where(e, source),
                  "got " + quotedText(e.text) + ", expected one number",
                  "write a decimal number such as 0.25, 1e-3, Inf or -Inf");
}

bool readBool(const XmlElement& e, const ValueSource& source) {
  const std::optional<bool> v = tryParseBool(e.text);
  if (v) return *v;
  throw OsimError(std::string(source.file), e.line, where(e, source),
                  "got " + quotedText(e.text) + ", expected true or false", "write true or false");
}

long long readInteger(const XmlElement& e, const ValueSource& source) {
  const std::optional<long long> v = tryParseInteger(e.text);
  if (v) return *v;
  throw OsimError(std::string(source.file), e.line, where(e, source),
                  "got " + quotedText(e.text) + ", expected an integer", "write a whole number");
}

std::vector<double> readDoubleList(const XmlElement& e, const ValueSource& source,
                                   int expectedCount) {
  std::vector<double> out;
  int index = 0;
  forEachToken(e.text, [&](std::string_view token) {
    const std::optional<double> v = tryParseDouble(token);
    if (!v)
      throw OsimError(std::string(source.file), e.line, where(e, source),
                      "value " + std::to_string(index + 1) + " is " + quotedText(token) +
                          (isNanToken(token) ? " (NaN)" : "") + ", expected a number",
                      "write whitespace-separated numbers (Inf and -Inf are accepted)");
    out.push_back(*v);
    ++index;
  });
  if (expectedCount >= 0 && static_cast<int>(out.size()) != expectedCount)
    throw OsimError(std::string(source.file), e.line, where(e, source),
                    "got " + std::to_string(out.size()) + " numbers, expected " +
                        std::to_string(expectedCount),
                    "write exactly " + std::to_string(expectedCount) +
                        " whitespace-separated numbers");
  return out;
}

}  // namespace sinew::io
