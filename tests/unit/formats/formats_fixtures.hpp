#pragma once
// Shared by the formats tests: the fixture files of tests/data/ and a check of a FormatError's position.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "lemmm/formats/format_error.hpp"

namespace lemmm::formats::test {

inline std::string readFixture(const std::string& relative) {
  const std::string path = std::string(LEMMM_TEST_DATA_DIR) + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open fixture " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs f, which must throw a FormatError at part/line/column whose message contains `words`; returns
// the error's what() (empty if it did not throw one).
inline std::string expectFormatError(const std::function<void()>& f, const std::string& part, std::size_t line, std::size_t column,
                                     const std::string& words) {
  try {
    f();
  } catch (const FormatError& e) {
    EXPECT_EQ(e.part(), part) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(words), std::string::npos) << "message: " << e.what() << "\nexpected words: " << words;
    return e.what();
  }
  ADD_FAILURE() << "no FormatError (expected " << part << " line " << line << " column " << column << ": " << words << ")";
  return {};
}

}  // namespace lemmm::formats::test
