#include "io/Storage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "io/StateLabels.h"
#include "io/StorageReader.h"
#include "io/StorageWriter.h"

namespace sinew {
namespace {

std::string listLabels(const std::vector<std::string>& labels) {
  std::string out;
  for (const std::string& l : labels) out += (out.empty() ? "'" : ", '") + l + "'";
  return out.empty() ? "(none)" : out;
}

std::string formatDouble(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

Storage::Storage(std::vector<std::string> columnLabels, std::string name)
    : name_(std::move(name)), labels_(std::move(columnLabels)) {}

Storage Storage::read(const std::filesystem::path& path) { return readStorage(path); }

void Storage::write(const std::filesystem::path& path, WriteMode mode) const {
  writeStorage(*this, path, mode);
}

std::optional<std::string> Storage::getHeaderValue(std::string_view key) const {
  for (const auto& [k, v] : headerEntries_)
    if (k == key) return v;
  return std::nullopt;
}

void Storage::addHeaderEntry(std::string key, std::string value) {
  headerEntries_.emplace_back(std::move(key), std::move(value));
}

// --- Size and data ---------------------------------------------------------

void Storage::checkRow(int row, const char* caller) const {
  if (row < 0 || row >= getNumRows())
    throw std::invalid_argument(std::string("Storage::") + caller + ": row index " +
                                std::to_string(row) + " is out of range; expected 0 to " +
                                std::to_string(getNumRows() - 1));
}

void Storage::checkColumn(int column, const char* caller) const {
  if (column < 0 || column >= getNumColumns())
    throw std::invalid_argument(std::string("Storage::") + caller + ": column index " +
                                std::to_string(column) + " is out of range; expected 0 to " +
                                std::to_string(getNumColumns() - 1) +
                                " (the time column has no index)");
}

const std::string& Storage::getColumnLabel(int column) const {
  checkColumn(column, "getColumnLabel");
  return labels_[static_cast<std::size_t>(column)];
}

double Storage::getTime(int row) const {
  checkRow(row, "getTime");
  return times_[static_cast<std::size_t>(row)];
}

double Storage::getValue(int row, int column) const {
  checkRow(row, "getValue");
  checkColumn(column, "getValue");
  return data_[static_cast<std::size_t>(row) * labels_.size() + static_cast<std::size_t>(column)];
}

std::span<const double> Storage::getRow(int row) const {
  checkRow(row, "getRow");
  return {data_.data() + static_cast<std::size_t>(row) * labels_.size(), labels_.size()};
}

std::vector<double> Storage::getColumn(int column) const {
  checkColumn(column, "getColumn");
  std::vector<double> out(times_.size());
  for (std::size_t r = 0; r < out.size(); ++r)
    out[r] = data_[r * labels_.size() + static_cast<std::size_t>(column)];
  return out;
}

void Storage::reserveRows(int rows) {
  if (rows <= 0) return;
  times_.reserve(static_cast<std::size_t>(rows));
  data_.reserve(static_cast<std::size_t>(rows) * labels_.size());
}

void Storage::appendRow(double time, std::span<const double> values) {
  if (values.size() != labels_.size())
    throw std::invalid_argument("Storage::appendRow: got " + std::to_string(values.size()) +
                                " values, expected " + std::to_string(labels_.size()) +
                                " (one per column, time excluded)");
  if (!std::isfinite(time))
    throw std::invalid_argument("Storage::appendRow: time is " + formatDouble(time) +
                                "; expected a finite number");
  if (!times_.empty() && time < times_.back())
    throw std::invalid_argument("Storage::appendRow: time " + formatDouble(time) +
                                " is less than the last row's time " + formatDouble(times_.back()) +
                                "; rows must be in time order");
  times_.push_back(time);
  data_.insert(data_.end(), values.begin(), values.end());
}

// --- Column lookup ---------------------------------------------------------

int Storage::findColumn(std::string_view label) const {
  for (std::size_t c = 0; c < labels_.size(); ++c)
    if (labels_[c] == label) return static_cast<int>(c);
  return -1;
}

int Storage::requireColumn(std::string_view label) const {
  const int c = findColumn(label);
  if (c < 0)
    throw std::invalid_argument("Storage '" + name_ + "': no column labelled '" +
                                std::string(label) + "'; the columns are " + listLabels(labels_));
  return c;
}

int Storage::findCoordinateValueColumn(std::string_view name) const {
  if (const int c = findColumn(name); c >= 0) return c;
  for (std::size_t c = 0; c < labels_.size(); ++c)
    if (stateLabels::isCoordinateValue(labels_[c], name)) return static_cast<int>(c);
  return -1;
}

int Storage::findCoordinateSpeedColumn(std::string_view name) const {
  if (!name.empty() && name.front() == '/') return findColumn(name);
  for (std::size_t c = 0; c < labels_.size(); ++c)
    if (stateLabels::isCoordinateSpeed(labels_[c], name)) return static_cast<int>(c);
  return -1;
}

int Storage::findStateColumn(std::string_view path) const {
  if (const int c = findColumn(path); c >= 0) return c;
  const std::string legacy = stateLabels::legacyName(path);
  return legacy.empty() ? -1 : findColumn(legacy);
}

// --- Units -----------------------------------------------------------------

std::vector<int> Storage::resolveColumns(const std::vector<std::string>& names,
                                         const char* caller) const {
  std::vector<char> selected(labels_.size(), 0);
  for (const std::string& name : names) {
    const int exact = findColumn(name);
    const int value = findCoordinateValueColumn(name);
    const int speed = findCoordinateSpeedColumn(name);
    if (exact < 0 && value < 0 && speed < 0)
      throw std::invalid_argument(std::string("Storage::") + caller + " on '" + name_ +
                                  "': no column matches rotational coordinate '" + name +
                                  "' (as a label, '<name>', '<name>_u', '.../<name>/value' or "
                                  "'.../<name>/speed'); the columns are " +
                                  listLabels(labels_) + "; nothing was converted");
    for (int c : {exact, value, speed})
      if (c >= 0) selected[static_cast<std::size_t>(c)] = 1;
  }
  std::vector<int> columns;
  for (std::size_t c = 0; c < selected.size(); ++c)
    if (selected[c]) columns.push_back(static_cast<int>(c));
  return columns;
}

void Storage::convertToRadians(const std::vector<std::string>& rotationalColumns) {
  if (!inDegrees_)
    throw std::invalid_argument("Storage::convertToRadians on '" + name_ +
                                "': the table is already in radians (inDegrees=no); nothing "
                                "was converted (call setInDegrees(true) first if the flag is "
                                "wrong)");
  const std::vector<int> columns = resolveColumns(rotationalColumns, "convertToRadians");
  const double k = std::numbers::pi / 180.0;
  for (std::size_t r = 0; r < times_.size(); ++r)
    for (int c : columns) data_[r * labels_.size() + static_cast<std::size_t>(c)] *= k;
  inDegrees_ = false;
}

void Storage::convertToDegrees(const std::vector<std::string>& rotationalColumns) {
  if (inDegrees_)
    throw std::invalid_argument("Storage::convertToDegrees on '" + name_ +
                                "': the table is already in degrees (inDegrees=yes); nothing "
                                "was converted (call setInDegrees(false) first if the flag is "
                                "wrong)");
  const std::vector<int> columns = resolveColumns(rotationalColumns, "convertToDegrees");
  const double k = 180.0 / std::numbers::pi;
  for (std::size_t r = 0; r < times_.size(); ++r)
    for (int c : columns) data_[r * labels_.size() + static_cast<std::size_t>(c)] *= k;
  inDegrees_ = true;
}

// --- Interpolation ---------------------------------------------------------

Storage::Bracket Storage::locate(double time, const char* caller) const {
  if (times_.empty())
    throw std::invalid_argument(std::string("Storage::") + caller + " on '" + name_ +
                                "': the table has no rows");
  const double first = times_.front(), last = times_.back();
  auto near = [](double a, double b) {
    return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b));
  };
  if (!(time >= first || near(time, first)) || !(time <= last || near(time, last)))
    throw std::invalid_argument(std::string("Storage::") + caller + " on '" + name_ + "': time " +
                                formatDouble(time) + " is outside the table's range [" +
                                formatDouble(first) + ", " + formatDouble(last) +
                                "]; values are not extrapolated");
  if (time <= first) time = first;
  if (time >= last) return {getNumRows() - 1, 0.0};
  // First row with a time greater than `time`; the row before it is at or below.
  const auto upper = std::upper_bound(times_.begin(), times_.end(), time);
  const int row = static_cast<int>(upper - times_.begin()) - 1;
  const double t0 = times_[static_cast<std::size_t>(row)];
  const double t1 = *upper;  // > t0, so no division by zero
  return {row, time == t0 ? 0.0 : (time - t0) / (t1 - t0)};
}

double Storage::getValueAt(int column, double time) const {
  checkColumn(column, "getValueAt");
  const Bracket b = locate(time, "getValueAt");
  const std::size_t n = labels_.size();
  const std::size_t i = static_cast<std::size_t>(b.row) * n + static_cast<std::size_t>(column);
  if (b.weight == 0.0) return data_[i];
  return data_[i] + b.weight * (data_[i + n] - data_[i]);
}

double Storage::getValueAt(std::string_view label, double time) const {
  return getValueAt(requireColumn(label), time);
}

void Storage::getRowAt(double time, std::span<double> out) const {
  if (out.size() != labels_.size())
    throw std::invalid_argument("Storage::getRowAt: output has " + std::to_string(out.size()) +
                                " entries, expected " + std::to_string(labels_.size()) +
                                " (one per column, time excluded)");
  const Bracket b = locate(time, "getRowAt");
  const std::size_t n = labels_.size();
  const double* r0 = data_.data() + static_cast<std::size_t>(b.row) * n;
  if (b.weight == 0.0) {
    std::copy(r0, r0 + n, out.begin());
    return;
  }
  const double* r1 = r0 + n;
  for (std::size_t c = 0; c < n; ++c) out[c] = r0[c] + b.weight * (r1[c] - r0[c]);
}

std::vector<double> Storage::getRowAt(double time) const {
  std::vector<double> out(labels_.size());
  getRowAt(time, out);
  return out;
}

}  // namespace sinew
