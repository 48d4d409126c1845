#pragma once
// Numbers, booleans and token lists in OpenSim's text files (.osim element text,
// .sto/.mot headers, mesh files); osim-format.md section 1, value syntax:
//
//   numbers   std::from_chars, with a leading '+' allowed; Inf, -Inf, infinity,
//             -infinity (any case) are infinite; nan is rejected, because a NaN
//             parameter would only surface later as a NaN state;
//   lists     whitespace-separated, leading/trailing spaces ignored;
//   booleans  true/false (any case);
//   integers  decimal.
// The try* functions return nullopt/false on bad text (io/osim/XmlValues.h has
// the throwing readers for .osim elements).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
/// Whether the token spells NaN (with an optional sign), in any case.
bool isNanToken(std::string_view token);

/// Shortest text that reads back to exactly `v` ("Inf"/"-Inf" for infinities).
std::string formatDouble(double v);
/// Numbers separated by single spaces.
std::string formatDoubleList(const double* values, std::size_t count);

}  // namespace sinew::io
