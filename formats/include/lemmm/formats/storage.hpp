#pragma once
// OpenSim Storage files: the .mot files of inverse kinematics and of force plates, and the .sto files of
// inverse dynamics (docs/formats.md, "OpenSim Storage files"). A file is
//
//   <name>                          the first line, unless it already reads key=value
//   version=1                       key=value lines (nRows, nColumns, inDegrees are checked; all are kept)
//   datacolumns 19                  the older SIMM header's counts (datacolumns, datarows: checked like
//   datarows 1260                   nColumns and nRows) and its range line, all kept as notes
//   range 0.000000 2.516667
//   Units are S.I. units ...        free text lines (kept as notes)
//   endheader
//   time<TAB>hip_flexion_r<TAB>...  one row of column names, the first one "time"
//   0.00000000<TAB>  -5.12345678    rows of numbers, one per line
//
// Fields are separated by tabs and/or spaces (OpenSim pads its numbers with spaces), lines end in LF or
// CRLF, trailing blanks (the runs of tabs after every header line of some lab exports) and blank lines at
// the end are ignored. A column name may repeat (a Visual3D export repeats ground_force_vx once per force
// plate, and OpenSim reads it): the repeats are listed in StorageTable::repeated_columns, and whoever uses
// a column decides whether its repeat matters (assembleTrial refuses a repeated coordinate or moment).
// Refused, with a FormatError naming the part, the line and the column: an empty text, no endheader, no
// column names, a first column other than time, a row with too few or too many values, a field that is not
// a number, a number out of a double's range, NaN or infinity, a time not greater than the previous row's,
// no data rows, a blank line followed by more data, nRows, nColumns, datarows or datacolumns that disagree
// with the data or are given twice (nColumns and datacolumns count the time column, as OpenSim writes
// them), an inDegrees other than yes or no, and files past the limits below.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lemmm/formats/format_error.hpp"

namespace lemmm::formats {

// Limits of readStorage (a full-body model's states file has a few hundred columns; 10^6 rows are almost
// three hours at 100 Hz). Past them a file is refused at the line that crosses them.
inline constexpr std::size_t kMaxStorageColumns = 4096;
inline constexpr std::size_t kMaxStorageRows = 1'000'000;
inline constexpr std::size_t kMaxStorageCells = 20'000'000;  // 160 MB of doubles

// A column whose name an earlier column already has.
struct RepeatedColumn {
  std::size_t index = 0;        // in StorageTable::columns (0-based; messages say column index + 1)
  std::size_t first_index = 0;  // the first column of that name, the one columnIndex finds
  std::string name;
};

struct StorageTable {
  std::string name;                                         // the title line ("" if there is none)
  std::vector<std::pair<std::string, std::string>> header;  // every key=value line, in order, as read
  std::vector<std::string> notes;                           // the free text lines of the header, trimmed
  bool in_degrees = false;                                  // inDegrees=yes
  std::vector<std::string> columns;                         // columns[0] == "time"
  std::vector<RepeatedColumn> repeated_columns;             // every repeat, by index (empty: all names unique)
  std::size_t rows = 0;
  std::vector<double> values;  // row-major: rows * columns.size() values
  // 1-based line of the column names in the text read (0 for a table that was not read): data row r is
  // on line columns_line + 1 + r, since no blank line may come between them.
  std::size_t columns_line = 0;

  [[nodiscard]] double at(std::size_t row, std::size_t col) const { return values[row * columns.size() + col]; }
  [[nodiscard]] double time(std::size_t row) const { return at(row, 0); }
  [[nodiscard]] std::size_t rowLine(std::size_t row) const { return columns_line == 0 ? 0 : columns_line + 1 + row; }
  // The first column of that name.
  [[nodiscard]] std::optional<std::size_t> columnIndex(std::string_view column) const;
};

// Reads a Storage file; `part` names it in errors (e.g. "kinematics"). Numbers are parsed with
// std::from_chars (correctly rounded: the double nearest to the decimal text).
StorageTable readStorage(std::string_view text, std::string_view part);

// Writes the header OpenSim's Storage class expects (the name line, version=1, nRows, nColumns,
// inDegrees=yes|no, then the table's other key=value lines and notes, endheader), the tab-separated column
// names and the rows, each number in the shortest form that reads back as the same double (std::to_chars),
// so that readStorage(writeStorage(t)) holds identical values, bit for bit. Throws std::invalid_argument
// for a table it cannot write faithfully: values.size() != rows * columns.size(), a first column other than
// "time", an empty, repeated or blank-containing column name, a non-finite value, times not strictly
// increasing, no rows, or a name, key, value or note with a line feed (or one that would read back as
// another kind of header line).
std::string writeStorage(const StorageTable& table);

// The table as CSV (RFC 4180): a row of column names, then one line per row, numbers as in writeStorage.
// Throws std::invalid_argument for a shape mismatch or a non-finite value.
std::string writeCsv(const StorageTable& table);

}  // namespace lemmm::formats
