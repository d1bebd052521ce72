// The JSON writer (service/src/json_writer.cpp): escaping, shortest round-trip numbers, ASCII-only text,
// and the streaming in pieces that large responses rely on.
#include "lemmm/service/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lemmm::service {
namespace {

TEST(JsonWriter, StringsAreEscaped) {
  EXPECT_EQ(jsonString("plain"), "\"plain\"");
  EXPECT_EQ(jsonString("a\"b\\c\n\t"), "\"a\\\"b\\\\c\\n\\t\"");
  EXPECT_EQ(jsonString(std::string("\x01", 1)), "\"\\u0001\"");
  EXPECT_EQ(asciiJson("\"Mod\xC3\xA8le\""), "\"Mod\\u00e8le\"");
}

TEST(JsonWriter, NumbersAreTheShortestThatReadBack) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(2.0), "2");
  EXPECT_EQ(formatNumber(-1.5e-300), "-1.5e-300");
  for (double v : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -0.0001234, 4.9406564584124654e-324})
    EXPECT_EQ(std::strtod(formatNumber(v).c_str(), nullptr), v) << formatNumber(v);
  const std::string doc = writeToString([](JsonWriter& w) {
    w.beginArray();
    w.value(std::numeric_limits<double>::quiet_NaN());
    w.value(1.25);
    w.value(std::size_t{7});
    w.endArray();
  });
  EXPECT_EQ(doc, "[null,1.25,7]");
}

TEST(JsonWriter, LargeDocumentsArriveInPiecesThatJoinToTheWhole) {
  std::vector<std::size_t> sizes;
  std::string joined;
  // The writer keeps a reference to its sink: the sink outlives it.
  const ResponseSink sink = [&](std::string_view piece) {
    sizes.push_back(piece.size());
    joined += piece;
    return true;
  };
  {
    JsonWriter w(sink);
    // As a response is written: many series, each an array (the writer flushes at the end of a value
    // once kFlushBytes have gathered).
    w.beginObject();
    w.key("x");
    w.beginArray();
    for (int k = 0; k < 4000; ++k) {
      w.beginArray();
      for (int i = 0; i < 10; ++i) w.value(k + i * 0.5);
      w.endArray();
    }
    w.endArray();
    w.endObject();
    w.finish();
  }
  ASSERT_GT(sizes.size(), 2u);
  for (std::size_t i = 0; i + 1 < sizes.size(); ++i) {
    EXPECT_GE(sizes[i], JsonWriter::kFlushBytes);
    EXPECT_LE(sizes[i], JsonWriter::kFlushBytes + 1024);  // one series past the threshold at most
  }
  EXPECT_EQ(joined.substr(0, 18), "{\"x\":[[0,0.5,1,1.5");
  EXPECT_EQ(joined.back(), '}');
}

}  // namespace
}  // namespace lemmm::service
