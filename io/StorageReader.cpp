#include "io/StorageReader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace sinew {
namespace {

constexpr std::string_view kSpaces = " \t\r\n\f\v";

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(kSpaces);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kSpaces) - b + 1);
}

// Lines of a text buffer, numbered from 1, without the '\n' or a CR before it.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

// Splits on any run of `separators`, dropping empty fields.
void split(std::string_view s, std::string_view separators, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t b = s.find_first_not_of(separators);
  while (b != std::string_view::npos) {
    std::size_t e = s.find_first_of(separators, b);
    if (e == std::string_view::npos) e = s.size();
    out.push_back(s.substr(b, e - b));
    b = s.find_first_not_of(separators, e);
  }
}

std::optional<double> parseDouble(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<long long> parseInteger(std::string_view s) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw std::runtime_error(source + ", line " + std::to_string(line) + ": " + what);
}

// What the header says, before the table is built.
struct Header {
  std::string name;
  bool hasVersion = false;
  std::optional<bool> inDegrees;    // from inDegrees=
  std::optional<bool> simmDegrees;  // from "Angles are in degrees." / "...radians."
  long long rowsHint = 0;
  std::vector<std::pair<std::string, std::string>> entries;
};

// One header line: a key up to the first space, tab or '=', then its value.
void parseHeaderLine(std::string_view line, bool first, Header& h, const std::string& source,
                     int lineNo) {
  const std::string_view text = trim(line);
  if (text.empty()) return;
  if (text == "Angles are in degrees." || text == "\"Angles are in degrees.\"") {
    h.simmDegrees = true;
    return;
  }
  if (text == "Angles are in radians." || text == "\"Angles are in radians.\"") {
    h.simmDegrees = false;
    return;
  }
  const std::size_t sep = text.find_first_of(" \t=");
  const std::string_view key = text.substr(0, sep);
  const bool byEquals = sep != std::string_view::npos && text[sep] == '=';
  const std::string_view value =
      sep == std::string_view::npos ? std::string_view() : trim(text.substr(sep + 1));
  auto integer = [&](std::string_view what) {
    const std::optional<long long> n = parseInteger(value);
    if (!n || *n < 0)
      fail(source, lineNo,
           std::string(what) + " '" + std::string(value) + "' is not a non-negative integer");
    return *n;
  };

  if (key == "version") {
    h.hasVersion = true;
    integer("version");
  } else if (key == "nRows" || key == "datarows") {
    h.rowsHint = integer(key);
  } else if (key == "nColumns" || key == "datacolumns") {
    integer(key);
  } else if (key == "inDegrees") {
    const std::string v = lower(value);
    if (v == "yes" || v == "true") {
      h.inDegrees = true;
    } else if (v == "no" || v == "false") {
      h.inDegrees = false;
    } else {
      fail(source, lineNo, "inDegrees='" + std::string(value) + "'; expected yes or no");
    }
  } else if (key == "DataType") {
    if (value != "double")
      fail(source, lineNo,
           "DataType=" + std::string(value) +
               " is not supported; expected DataType=double (tables of Vec3, Quaternion or "
               "other element types cannot be read into a Storage)");
  } else if (key == "name") {
    h.name = std::string(value);
  } else if (first && !byEquals) {
    h.name = std::string(text);  // the name line: free text, not a key
    return;
  } else if (!byEquals && key != "range" && key != "otherdata") {
    return;  // free text
  }
  h.entries.emplace_back(std::string(key), std::string(value));
}

// Reads header lines up to and including endheader.
Header readHeader(LineCursor& lines, const std::string& source) {
  Header header;
  std::string_view line;
  bool first = true;
  while (lines.next(line)) {
    if (trim(line) == "endheader") return header;
    parseHeaderLine(line, first, header, source, lines.number());
    if (!trim(line).empty()) first = false;
  }
  if (lines.number() == 0)
    throw std::runtime_error(source +
                             ": the file is empty; expected a .sto/.mot header ending "
                             "in a line reading 'endheader'");
  fail(source, lines.number(),
       "reached the end of the file without an 'endheader' line; a .sto/.mot header must end "
       "with a line reading 'endheader'");
}

// The label row: the first non-blank line after endheader, split on tabs (or on
// spaces if it has no tabs), each label trimmed, empty fields dropped.
std::vector<std::string_view> readLabels(LineCursor& lines, const std::string& source) {
  const int endLine = lines.number();
  std::string_view line;
  bool found = false;
  while (!found && lines.next(line)) found = !trim(line).empty();
  if (!found)
    fail(source, lines.number(),
         "no column labels after 'endheader' (line " + std::to_string(endLine) +
             "); expected a row of tab-separated labels starting with 'time'");
  std::vector<std::string_view> fields;
  split(line, "\t\r\n", fields);
  for (std::string_view& f : fields) f = trim(f);
  std::erase_if(fields, [](std::string_view f) { return f.empty(); });
  if (fields.size() == 1 && fields[0].find(' ') != std::string_view::npos)
    split(fields[0], " ", fields);
  return fields;
}

// Reads every data row into `storage`. `labels` are the file's labels, time included
// if `hasTime`; they were on line `labelLine`.
void readRows(LineCursor& lines, const std::string& source,
              const std::vector<std::string_view>& labels, bool hasTime, int labelLine,
              Storage& storage) {
  const std::size_t nValues = labels.size();
  const std::size_t offset = hasTime ? 1 : 0;
  std::vector<std::string_view> fields;
  std::vector<double> values(nValues - offset);
  std::string_view line;
  while (lines.next(line)) {
    split(line, " \t\f\v", fields);
    if (fields.empty()) continue;
    const int lineNo = lines.number();
    if (fields.size() != nValues)
      fail(source, lineNo,
           "row has " + std::to_string(fields.size()) + " values, expected " +
               std::to_string(nValues) + " (one per label on line " + std::to_string(labelLine) +
               ")");
    double time = static_cast<double>(storage.getNumRows());
    for (std::size_t i = 0; i < nValues; ++i) {
      const std::optional<double> v = parseDouble(fields[i]);
      if (!v)
        fail(source, lineNo,
             "value '" + std::string(fields[i]) + "' in column '" + std::string(labels[i]) +
                 "' is not a number");
      (i < offset ? time : values[i - offset]) = *v;
    }
    if (!std::isfinite(time))
      fail(source, lineNo, "time '" + std::string(fields[0]) + "' is not a finite number");
    if (storage.getNumRows() > 0 && time < storage.getTimes().back()) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "time " << time << " is less than the previous row's time "
          << storage.getTimes().back() << "; rows must be in time order";
      fail(source, lineNo, msg.str());
    }
    storage.appendRow(time, values);
  }
}

}  // namespace

Storage parseStorage(std::string_view text, const std::string& source, bool isMotFile) {
  LineCursor lines(text);
  const Header header = readHeader(lines, source);
  const std::vector<std::string_view> labels = readLabels(lines, source);
  const int labelLine = lines.number();
  const bool hasTime = lower(labels.front()) == "time";

  Storage storage(std::vector<std::string>(labels.begin() + (hasTime ? 1 : 0), labels.end()),
                  header.name);
  for (const auto& [k, v] : header.entries) storage.addHeaderEntry(k, v);
  if (header.inDegrees) {
    storage.setInDegrees(*header.inDegrees);
  } else if (!header.hasVersion) {
    storage.setInDegrees(header.simmDegrees.value_or(isMotFile));
  }
  const long long maxRows = static_cast<long long>(text.size() / (2 * labels.size()) + 1);
  storage.reserveRows(static_cast<int>(std::min({header.rowsHint, maxRows, 10'000'000LL})));
  readRows(lines, source, labels, hasTime, labelLine, storage);
  return storage;
}

Storage readStorage(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path.string() +
                             ": cannot open the file for reading; check that it exists and is "
                             "readable");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path.string() + ": error while reading the file");
  const std::string ext = lower(path.extension().string());
  return parseStorage(buffer.str(), path.string(), ext == ".mot");
}

}  // namespace sinew
