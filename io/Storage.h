#pragma once
// OpenSim's .sto/.mot storage: a time column plus named double columns.
//
// Reading accepts every header generation OpenSim has written (see
// io/StorageReader.h for the rules); writing produces the version-1 format that
// OpenSim 4.5 reads (io/StorageWriter.h).
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/WriteMode.h"

namespace sinew {

/// A table of rows, each a time and one double per named column.
///
/// Storage is flat and row-major: getData()[row * getNumColumns() + column].
/// Column indices count the data columns only (the time column is separate and
/// has no index). Rows are in non-decreasing time order; appendRow() enforces it.
class Storage {
 public:
  Storage() = default;
  /// An empty table with these column labels (time not included).
  explicit Storage(std::vector<std::string> columnLabels, std::string name = "");

  /// Reads a .sto or .mot file. Throws std::runtime_error naming the file and
  /// line for malformed input (see io/StorageReader.h).
  static Storage read(const std::filesystem::path& path);
  /// Writes the version-1 format (io/StorageWriter.h). By default refuses to
  /// replace an existing file; pass WriteMode::Overwrite to allow it.
  void write(const std::filesystem::path& path, WriteMode mode = WriteMode::RefuseExisting) const;

  // --- Description ---------------------------------------------------------
  const std::string& getName() const { return name_; }
  void setName(std::string name) { name_ = std::move(name); }
  /// True if rotational columns hold degrees (the file's inDegrees flag).
  bool isInDegrees() const { return inDegrees_; }
  /// Sets the flag only; use convertToRadians()/convertToDegrees() to convert.
  void setInDegrees(bool inDegrees) { inDegrees_ = inDegrees; }
  /// Header `key=value` (or `key value`) entries as read, in file order.
  const std::vector<std::pair<std::string, std::string>>& getHeaderEntries() const {
    return headerEntries_;
  }
  /// The value of the first header entry with this key (case-sensitive).
  std::optional<std::string> getHeaderValue(std::string_view key) const;
  void addHeaderEntry(std::string key, std::string value);

  // --- Size and data -------------------------------------------------------
  int getNumRows() const { return static_cast<int>(times_.size()); }
  /// Data columns, time excluded.
  int getNumColumns() const { return static_cast<int>(labels_.size()); }
  const std::vector<std::string>& getColumnLabels() const { return labels_; }
  const std::string& getColumnLabel(int column) const;
  const std::vector<double>& getTimes() const { return times_; }
  /// [getNumRows() * getNumColumns()], row-major.
  const std::vector<double>& getData() const { return data_; }
  double getTime(int row) const;
  double getValue(int row, int column) const;
  std::span<const double> getRow(int row) const;
  std::vector<double> getColumn(int column) const;

  void reserveRows(int rows);
  /// Appends a row. Throws std::invalid_argument if values.size() differs from
  /// getNumColumns(), if time is not finite, or if time is less than the last
  /// row's time (equal times are allowed).
  void appendRow(double time, std::span<const double> values);

  // --- Column lookup (-1 when absent; the first match wins) ----------------
  /// The column whose label is exactly `label`.
  int findColumn(std::string_view label) const;
  /// Like findColumn() but throws std::invalid_argument listing the labels.
  int requireColumn(std::string_view label) const;
  /// Coordinate `name`'s value column: a label exactly `name`, or a 4.x path
  /// ending in `/<name>/value`. A full path given as `name` matches exactly.
  int findCoordinateValueColumn(std::string_view name) const;
  /// Coordinate `name`'s speed column: `<name>_u`, or a path ending in
  /// `/<name>/speed`. A full path given as `name` matches exactly.
  int findCoordinateSpeedColumn(std::string_view name) const;
  /// A state by its 4.x path or by its 3.x name: exact label first, then the
  /// 3.x name of the path (`/forceset/m/activation` -> `m.activation`,
  /// `.../q/value` -> `q`, `.../q/speed` -> `q_u`).
  int findStateColumn(std::string_view path) const;

  // --- Units ---------------------------------------------------------------
  /// Multiplies by pi/180 every column of each named rotational coordinate and
  /// sets isInDegrees() false. Each name may be an exact label or a coordinate
  /// name; a coordinate name converts its value column and its speed column
  /// (4.x `/speed` and 3.x `_u`: OpenSim's degree files store speeds in deg/s).
  /// A column named twice is converted once. Throws std::invalid_argument,
  /// converting nothing, if the table is not in degrees or a name matches no
  /// column.
  void convertToRadians(const std::vector<std::string>& rotationalColumns);
  /// The inverse of convertToRadians(): needs isInDegrees() false, sets it true.
  void convertToDegrees(const std::vector<std::string>& rotationalColumns);

  // --- Values at any time (linear interpolation) ---------------------------
  /// Column `column` at `time`, interpolated linearly between the rows that
  /// bracket it; at a row's exact time it is that row's value (the last row if
  /// several share the time). Outside [first time, last time] it THROWS
  /// std::invalid_argument, except that a time within 1e-12 * max(1, |t|) of an end
  /// is taken as that end. Throws std::invalid_argument for an empty table or a bad
  /// column index.
  double getValueAt(int column, double time) const;
  double getValueAt(std::string_view label, double time) const;
  /// Every column at `time` into `out` (size getNumColumns(), else
  /// std::invalid_argument); same rules as getValueAt(). Does not allocate.
  void getRowAt(double time, std::span<double> out) const;
  std::vector<double> getRowAt(double time) const;

 private:
  struct Bracket {
    int row = 0;          // the row at or just before the time
    double weight = 0.0;  // of row + 1; 0 means exactly `row`
  };
  Bracket locate(double time, const char* caller) const;
  std::vector<int> resolveColumns(const std::vector<std::string>& names, const char* caller) const;
  void checkRow(int row, const char* caller) const;
  void checkColumn(int column, const char* caller) const;

  std::string name_;
  bool inDegrees_ = false;
  std::vector<std::pair<std::string, std::string>> headerEntries_;
  std::vector<std::string> labels_;  ///< [getNumColumns()]
  std::vector<double> times_;        ///< [getNumRows()]
  std::vector<double> data_;         ///< [getNumRows() * getNumColumns()], row-major
};

}  // namespace sinew
