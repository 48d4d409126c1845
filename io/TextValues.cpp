#include "io/TextValues.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace sinew::io {
namespace {

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

bool isNanToken(std::string_view token) {
  if (!token.empty() && (token.front() == '+' || token.front() == '-')) token.remove_prefix(1);
  return token.size() >= 3 && equalsIgnoreCase(token.substr(0, 3), "nan");
}


std::optional<double> tryParseDouble(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || isNanToken(token)) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (end != token.data() + token.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return std::nullopt;
  if (ec != std::errc()) return std::nullopt;
  return v;  // from_chars also reads inf / infinity in any case
}

std::optional<bool> tryParseBool(std::string_view token) {
  if (equalsIgnoreCase(token, "true")) return true;
  if (equalsIgnoreCase(token, "false")) return false;
  return std::nullopt;
}

std::optional<long long> tryParseInteger(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  long long v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (token.empty() || ec != std::errc() || end != token.data() + token.size())
    return std::nullopt;
  return v;
}

bool tryParseDoubleList(std::string_view text, std::vector<double>& out) {
  out.clear();
  bool ok = true;
  forEachToken(text, [&](std::string_view token) {
    if (!ok) return;
    const std::optional<double> v = tryParseDouble(token);
    if (v) out.push_back(*v);
    else ok = false;
  });
  return ok;
}

std::vector<std::string> splitTokens(std::string_view text) {
  std::vector<std::string> out;
  forEachToken(text, [&](std::string_view token) { out.emplace_back(token); });
  return out;
}

std::string formatDouble(double v) {
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip
  return std::string(buf, end);
}

std::string formatDoubleList(const double* values, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    if (i) out += ' ';
    out += formatDouble(values[i]);
  }
  return out;
}

}  // namespace sinew::io
