#pragma once
// Values in .osim element text (osim-format.md section 1, value syntax).
//
//   numbers   std::from_chars, with a leading '+' allowed; Inf, -Inf, infinity,
//             -infinity (any case) are infinite; nan is rejected, because a NaN
//             parameter would only surface later as a NaN state;
//   lists     whitespace-separated, leading/trailing spaces ignored;
//   booleans  true/false (any case);
//   integers  decimal.
// The try* functions return nullopt/false on bad text; the read* functions
// throw OsimError naming the file, the line and the element, with the text.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/osim/XmlTree.h"

namespace sinew::io {

std::optional<double> tryParseDouble(std::string_view token);
std::optional<bool> tryParseBool(std::string_view token);
std::optional<long long> tryParseInteger(std::string_view token);
/// Splits on whitespace; false (and `out` partly filled) on a bad number.
bool tryParseDoubleList(std::string_view text, std::vector<double>& out);
/// Calls f(token) for each whitespace-separated token.
template <class F>
void forEachToken(std::string_view text, F&& f) {
  constexpr std::string_view kSpaces = " \t\r\n\f\v";
  std::size_t b = text.find_first_not_of(kSpaces);
  while (b != std::string_view::npos) {
    std::size_t e = text.find_first_of(kSpaces, b);
    if (e == std::string_view::npos) e = text.size();
    f(text.substr(b, e - b));
    b = text.find_first_not_of(kSpaces, e);
  }
}
std::vector<std::string> splitTokens(std::string_view text);

/// Where a value came from, for messages.
/// Views: the strings they point to must outlive every call that uses them.
struct ValueSource {
  std::string_view file;
  std::string_view owner;  // the component, e.g. "Body 'r_humerus'"; may be empty
};

double readDouble(const XmlElement& e, const ValueSource& source);
bool readBool(const XmlElement& e, const ValueSource& source);
long long readInteger(const XmlElement& e, const ValueSource& source);
/// A list of numbers; `expectedCount` < 0 accepts any count.
std::vector<double> readDoubleList(const XmlElement& e, const ValueSource& source,
                                   int expectedCount = -1);

/// Shortest text that reads back to exactly `v` ("Inf"/"-Inf" for infinities).
std::string formatDouble(double v);
/// Numbers separated by single spaces.
std::string formatDoubleList(const double* values, std::size_t count);

}  // namespace sinew::io
