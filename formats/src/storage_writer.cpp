// writeStorage and writeCsv (storage.hpp): shortest round-trip numbers, so that reading back is exact.
#include <cmath>
#include <set>
#include <stdexcept>

#include "lemmm/formats/storage.hpp"
#include "text.hpp"

namespace lemmm::formats {
namespace {

[[noreturn]] void refuse(const std::string& why) { throw std::invalid_argument("writeStorage: " + why); }

void checkShape(const StorageTable& t) {
  if (t.columns.empty() || t.columns.front() != "time") refuse("the first column must be time");
  if (t.values.size() != t.rows * t.columns.size())
    refuse(std::to_string(t.values.size()) + " values for " + std::to_string(t.rows) + " rows of " + std::to_string(t.columns.size()) + " columns");
  for (double v : t.values)
    if (!std::isfinite(v)) refuse("a value is not finite");
}

// Only LF ends a line for readStorage (a CR is a blank), so only LF cannot be written inside a line.
bool hasLineBreak(std::string_view s) { return s.find('\n') != std::string_view::npos; }

// A header text that readStorage would read back as something else: a key=value line or endheader.
bool readsAsHeaderLine(std::string_view s) {
  const std::string_view t = detail::trim(s);
  if (t == "endheader") return true;
  const std::size_t eq = t.find('=');
  if (eq == 0 || eq == std::string_view::npos) return false;
  for (std::size_t i = 0; i < eq; ++i)
    if (detail::isBlank(t[i])) return false;
  return true;
}

void checkWritable(const StorageTable& t) {
  checkShape(t);
  if (t.rows == 0) refuse("the table has no rows");
  std::set<std::string_view> seen;
  for (const std::string& c : t.columns) {
    if (c.empty()) refuse("a column name is empty");
    for (char ch : c)
      if (detail::isBlank(ch) || ch == '\n') refuse("column name \"" + c + "\" holds a blank");
    if (!seen.insert(c).second) refuse("column name \"" + c + "\" repeats");
  }
  for (std::size_t r = 1; r < t.rows; ++r)
    if (!(t.time(r) > t.time(r - 1))) refuse("times are not strictly increasing at row " + std::to_string(r));
  if (hasLineBreak(t.name) || readsAsHeaderLine(t.name) || detail::trim(t.name) != t.name)
    refuse("the name \"" + t.name + "\" would not read back as the name line");
  for (const auto& [key, value] : t.header) {
    const std::string line = key + "=" + value;
    if (hasLineBreak(line) || !readsAsHeaderLine(line) || key.find('=') != std::string::npos || detail::trim(value) != value)
      refuse("header line \"" + line + "\" would not read back as itself");
  }
  for (const std::string& note : t.notes)
    if (hasLineBreak(note) || readsAsHeaderLine(note) || detail::trim(note) != note || note.empty())
      refuse("note \"" + note + "\" would not read back as a note");
}

bool isWrittenKey(std::string_view key) { return key == "version" || key == "nRows" || key == "nColumns" || key == "inDegrees"; }

// The rows, each value shortest, separated by sep, one row per line.
void appendRows(std::string& out, const StorageTable& t, char sep) {
  const std::size_t n = t.columns.size();
  for (std::size_t r = 0; r < t.rows; ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      if (c != 0) out += sep;
      detail::appendShortest(out, t.values[r * n + c]);
    }
    out += '\n';
  }
}

}  // namespace

std::string writeStorage(const StorageTable& t) {
  checkWritable(t);
  std::string out;
  out.reserve(256 + t.values.size() * 12);
  out += t.name + "\nversion=1\nnRows=" + std::to_string(t.rows) + "\nnColumns=" + std::to_string(t.columns.size()) +
         "\ninDegrees=" + (t.in_degrees ? "yes" : "no") + "\n";
  for (const auto& [key, value] : t.header)
    if (!isWrittenKey(key)) out += key + "=" + value + "\n";
  for (const std::string& note : t.notes) out += note + "\n";
  out += "endheader\n";
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (c != 0) out += '\t';
    out += t.columns[c];
  }
  out += '\n';
  appendRows(out, t, '\t');
  return out;
}

std::string writeCsv(const StorageTable& t) {
  checkShape(t);
  std::string out;
  out.reserve(64 + t.values.size() * 12);
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (c != 0) out += ',';
    detail::appendCsvField(out, t.columns[c]);
  }
  out += '\n';
  appendRows(out, t, ',');
  return out;
}

}  // namespace lemmm::formats
