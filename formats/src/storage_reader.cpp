// readStorage: the header, the column names and the rows of an OpenSim Storage file (storage.hpp).
#include <algorithm>
#include <charconv>

#include "lemmm/formats/storage.hpp"
#include "text.hpp"

namespace lemmm::formats {

std::optional<std::size_t> StorageTable::columnIndex(std::string_view column) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == column) return i;
  return std::nullopt;
}

namespace {

using detail::FieldReader;

// A header line "key=value": a key without blanks, then '='.
bool splitKeyValue(std::string_view line, std::string_view& key, std::string_view& value) {
  const std::string_view t = detail::trim(line);
  const std::size_t eq = t.find('=');
  if (eq == 0 || eq == std::string_view::npos) return false;
  key = t.substr(0, eq);
  for (char c : key)
    if (detail::isBlank(c)) return false;
  value = detail::trim(t.substr(eq + 1));
  return true;
}

// A key the reader checks, with the line that gave it.
struct CountKey {
  std::optional<std::size_t> value;
  std::size_t line = 0;
};

class StorageReader {
 public:
  StorageReader(std::string_view text, std::string_view part) : text_(text), lines_(text), part_(part) {}

  StorageTable read() {
    if (detail::isBlankLine(text_)) fail(1, 0, "the file is empty");
    readHeader();
    readColumns();
    readRows();
    checkCounts();
    return std::move(t_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, std::size_t column, std::string message) const {
    throw FormatError(std::string(part_), line, column, std::move(message));
  }

  void readHeader() {
    std::string_view line;
    bool first = true;
    while (lines_.next(line)) {
      const std::string_view t = detail::trim(line);
      if (t == "endheader") return;
      std::string_view key, value;
      if (splitKeyValue(line, key, value)) {
        headerKey(key, value);
      } else if (!first && simmCount(t)) {
        t_.notes.emplace_back(t);
      } else if (first) {
        t_.name = std::string(t);
      } else if (!t.empty()) {
        t_.notes.emplace_back(t);
      }
      first = false;
    }
    fail(lines_.lineNumber(), 0, "no endheader line: the header must end with a line reading endheader");
  }

  void headerKey(std::string_view key, std::string_view value) {
    const std::size_t line = lines_.lineNumber();
    t_.header.emplace_back(std::string(key), std::string(value));
    if (key == "nRows" || key == "nColumns") {
      CountKey& k = key == "nRows" ? n_rows_ : n_columns_;
      if (k.line != 0) fail(line, 0, std::string(key) + " is given twice (also line " + std::to_string(k.line) + ")");
      std::size_t n = 0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (ec != std::errc() || ptr != value.data() + value.size()) fail(line, 0, std::string(key) + " " + detail::quoted(value) + " is not a count");
      k = {n, line};
    } else if (key == "inDegrees") {
      if (in_degrees_line_ != 0) fail(line, 0, "inDegrees is given twice (also line " + std::to_string(in_degrees_line_) + ")");
      in_degrees_line_ = line;
      if (value == "yes" || value == "Yes" || value == "YES") {
        t_.in_degrees = true;
      } else if (value == "no" || value == "No" || value == "NO") {
        t_.in_degrees = false;
      } else {
        fail(line, 0, "inDegrees=" + detail::quoted(value) + ": must be yes or no");
      }
    }
  }

  // The older SIMM header's counts, "datacolumns 19" and "datarows 1260" (OpenSim's documentation of .mot
  // files, "Form (1) of a motion header"; OpenSim's Gait2354 example subject01_walk1_grf.mot): a keyword, a
  // blank, a whole number. They are checked like nColumns and nRows; the line is kept as a note, as is
  // "range <first> <last>", which is not checked (OpenSim takes the times from the time column).
  bool simmCount(std::string_view line) {
    FieldReader fields(line);
    std::string_view keyword, value, extra;
    if (!fields.next(keyword) || (keyword != "datacolumns" && keyword != "datarows")) return false;
    const std::size_t number = lines_.lineNumber();
    const std::string k(keyword);
    if (!fields.next(value) || fields.next(extra)) fail(number, 0, k + " must be followed by one count (" + k + " 19)");
    CountKey& c = keyword == "datarows" ? data_rows_ : data_columns_;
    if (c.line != 0) fail(number, 0, k + " is given twice (also line " + std::to_string(c.line) + ")");
    std::size_t n = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || ptr != value.data() + value.size()) fail(number, 0, k + " " + detail::quoted(value) + " is not a count");
    c = {n, number};
    return true;
  }

  void readColumns() {
    std::string_view line;
    do {
      if (!lines_.next(line)) fail(lines_.lineNumber(), 0, "no row of column names after endheader");
    } while (detail::isBlankLine(line));
    t_.columns_line = lines_.lineNumber();
    FieldReader fields(line);
    std::string_view name;
    while (fields.next(name)) {
      if (t_.columns.size() == kMaxStorageColumns)
        fail(t_.columns_line, fields.index(), "more than " + std::to_string(kMaxStorageColumns) + " columns");
      t_.columns.emplace_back(name);
    }
    if (t_.columns.front() != "time") fail(t_.columns_line, 1, "the first column is " + detail::quoted(t_.columns.front()) + ", it must be time");
    findRepeats();
    if (n_columns_.value && *n_columns_.value != t_.columns.size())
      fail(n_columns_.line, 0,
           "nColumns=" + std::to_string(*n_columns_.value) + " but the row of column names (line " + std::to_string(t_.columns_line) + ") names " +
               std::to_string(t_.columns.size()) + " columns");
    if (data_columns_.value && *data_columns_.value != t_.columns.size())
      fail(data_columns_.line, 0,
           "datacolumns " + std::to_string(*data_columns_.value) + " but the row of column names (line " + std::to_string(t_.columns_line) +
               ") names " + std::to_string(t_.columns.size()) + " columns");
  }

  // Repeated names are listed, not refused: OpenSim reads such files (a Visual3D export repeats
  // ground_force_vx once per force plate), and only the caller knows whether it uses the column.
  void findRepeats() {
    std::vector<std::size_t> order(t_.columns.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t_.columns[a] < t_.columns[b]; });
    std::size_t first = 0;  // in `order`: the start of the run of equal names (stable: its lowest column)
    for (std::size_t i = 1; i < order.size(); ++i) {
      if (t_.columns[order[i]] != t_.columns[order[first]]) {
        first = i;
        continue;
      }
      t_.repeated_columns.push_back({order[i], order[first], t_.columns[order[i]]});
    }
    std::sort(t_.repeated_columns.begin(), t_.repeated_columns.end(),
              [](const RepeatedColumn& a, const RepeatedColumn& b) { return a.index < b.index; });
  }

  // The hot loop: one pass over the rows, fields parsed in place, values appended to one vector.
  void readRows() {
    const std::size_t ncols = t_.columns.size();
    const std::size_t max_rows = std::min(kMaxStorageRows, kMaxStorageCells / ncols);
    // Reserve what nRows promises, but never more than the text could hold (two bytes per value).
    const std::optional<std::size_t> promised = n_rows_.value ? n_rows_.value : data_rows_.value;
    if (promised) t_.values.reserve(std::min({*promised, max_rows, text_.size() / (2 * ncols) + 1}) * ncols);
    std::string_view line;
    double previous_time = 0.0;
    while (lines_.next(line)) {
      const std::size_t number = lines_.lineNumber();
      const char* p = line.data();
      const char* const end = p + line.size();
      while (p != end && detail::isBlank(*p)) ++p;
      if (p == end) {
        if (!lines_.restIsBlank()) fail(number, 0, "blank line inside the data (more rows follow it)");
        break;
      }
      if (t_.rows == max_rows) {
        fail(number, 0,
             t_.rows == kMaxStorageRows ? "more than " + std::to_string(kMaxStorageRows) + " rows"
                                        : "more than " + std::to_string(kMaxStorageCells) + " values");
      }
      std::size_t count = 0;
      do {
        if (count == ncols) fail(number, ncols + 1, "the row has more than the " + std::to_string(ncols) + " values the column names call for");
        double v = 0.0;
        const char* next = detail::parseDecimalFast(p, end, v);
        if (next == nullptr) {  // not a plain decimal: the general parser, on the whole field
          next = p;
          while (next != end && !detail::isBlank(*next)) ++next;
          const std::string_view field(p, static_cast<std::size_t>(next - p));
          const detail::NumberStatus status = detail::parseDouble(field, v);
          if (status != detail::NumberStatus::Ok) fail(number, count + 1, detail::numberProblem(field, status));
        }
        t_.values.push_back(v);
        ++count;
        p = next;
        while (p != end && detail::isBlank(*p)) ++p;
      } while (p != end);
      if (count != ncols)
        fail(number, count + 1, "the row has " + std::to_string(count) + " values, the column names call for " + std::to_string(ncols));
      const double time = t_.values[t_.rows * ncols];
      if (t_.rows > 0 && !(time > previous_time))
        fail(number, 1, "time " + detail::shortest(time) + " is not greater than the previous row's " + detail::shortest(previous_time));
      previous_time = time;
      ++t_.rows;
    }
    if (t_.rows == 0) fail(t_.columns_line + 1, 0, "no data rows after the column names");
  }

  void checkCounts() const {
    if (n_rows_.value && *n_rows_.value != t_.rows)
      fail(n_rows_.line, 0, "nRows=" + std::to_string(*n_rows_.value) + " but the file has " + std::to_string(t_.rows) + " data rows");
    if (data_rows_.value && *data_rows_.value != t_.rows)
      fail(data_rows_.line, 0, "datarows " + std::to_string(*data_rows_.value) + " but the file has " + std::to_string(t_.rows) + " data rows");
  }

  std::string_view text_;
  detail::LineReader lines_;
  std::string_view part_;
  StorageTable t_;
  CountKey n_rows_;
  CountKey n_columns_;
  CountKey data_rows_;     // the SIMM header's datarows
  CountKey data_columns_;  // and datacolumns
  std::size_t in_degrees_line_ = 0;
};

}  // namespace

StorageTable readStorage(std::string_view text, std::string_view part) { return StorageReader(text, part).read(); }

}  // namespace lemmm::formats
