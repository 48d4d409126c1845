#include "io/StorageWriter.h"

#include <charconv>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace sinew {
namespace {

void checkWritable(const Storage& storage) {
  const std::string& name = storage.getName();
  if (name.find_first_of("\r\n=") != std::string::npos)
    throw std::invalid_argument("writeStorage: the storage name '" + name +
                                "' contains a line break or '='; OpenSim reads the first "
                                "header line as the name, so use a one-line name without '='");
  const auto& labels = storage.getColumnLabels();
  for (std::size_t c = 0; c < labels.size(); ++c) {
    const std::string& l = labels[c];
    if (l.empty() || l.find_first_of(" \t\r\n\f\v") != std::string::npos)
      throw std::invalid_argument("writeStorage: column " + std::to_string(c) + " label '" + l +
                                  "' is empty or contains whitespace; OpenSim's version-1 "
                                  "reader splits labels on whitespace, so rename the column");
  }
}

void appendDouble(std::string& out, double v) {
  constexpr int kDigits = std::numeric_limits<double>::max_digits10;  // 17: exact round trip
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.*g", kDigits, v);
  out.append(buf, static_cast<std::size_t>(n));
}

}  // namespace

std::string formatStorage(const Storage& storage) {
  checkWritable(storage);
  const int rows = storage.getNumRows(), cols = storage.getNumColumns();
  std::string out;
  out.reserve(128 + static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols + 1) * 24);
  out += storage.getName().empty() ? std::string("Storage") : storage.getName();
  out += "\nversion=1\nnRows=" + std::to_string(rows) + "\nnColumns=" + std::to_string(cols + 1) +
         "\ninDegrees=" + (storage.isInDegrees() ? "yes" : "no") + "\nendheader\ntime";
  for (const std::string& l : storage.getColumnLabels()) (out += '\t') += l;
  out += '\n';
  const std::vector<double>& times = storage.getTimes();
  const std::vector<double>& data = storage.getData();
  for (std::size_t r = 0; r < times.size(); ++r) {
    appendDouble(out, times[r]);
    for (std::size_t c = 0; c < static_cast<std::size_t>(cols); ++c) {
      out += '\t';
      appendDouble(out, data[r * static_cast<std::size_t>(cols) + c]);
    }
    out += '\n';
  }
  return out;
}

void writeStorage(const Storage& storage, const std::filesystem::path& path, WriteMode mode) {
  writeFile(path, formatStorage(storage), mode);
}

}  // namespace sinew
