// The catalogue of problems (types, statuses, titles, causes) and of errors[] codes has one source, the
// tables of service/src/problems.cpp. api/openapi.yaml and docs/api.md each hold a copy between BEGIN and
// END markers; this test renders the tables and fails when a copy differs (printing what it should be).
// Run it with LEMMM_UPDATE_CATALOGUE=1 to rewrite the copies: the generator is this test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "lemmm/service/problems.hpp"

namespace lemmm::service {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string codeList() {
  std::string s;
  for (const ItemCodeInfo& c : itemCodes()) s += (s.empty() ? "`" : ", `") + std::string(c.name) + "`";
  return s;
}

std::string encodings() {
  std::string s;
  for (std::string_view e : kRequestContentEncodings) s += (s.empty() ? "`" : ", `") + std::string(e) + "`";
  return s;
}

// The YAML of components/schemas/ProblemType and ProblemItemCode (indented for components/schemas).
std::string yamlCatalogue() {
  std::string y;
  y += "    ProblemType:\n";
  y += "      description: |\n";
  y += "        The `type` of a problem document: one URI per kind of problem (RFC 9457 section 3.1.1; a `tag:` URI,\n";
  y += "        RFC 4151, names it and is not meant to be fetched). `about:blank` only for a status outside this\n";
  y += "        table, which is never expected. Request bodies may have the Content-Encoding " + encodings() + ".\n\n";
  y += "        | type | status | title | when |\n        |---|---|---|---|\n";
  for (const ProblemKindInfo& k : problemKinds())
    y +=
        "        | `" + problemType(k.kind) + "` | " + std::to_string(k.status) + " | " + std::string(k.title) + " | " + std::string(k.when) + " |\n";
  y += "      type: string\n      enum:\n";
  for (const ProblemKindInfo& k : problemKinds()) y += "        - '" + problemType(k.kind) + "'\n";
  y += "        - about:blank\n";
  y += "      x-catalogue:\n";
  for (const ProblemKindInfo& k : problemKinds())
    y += "        - {type: '" + problemType(k.kind) + "', status: " + std::to_string(k.status) + ", title: '" + std::string(k.title) + "'}\n";
  y += "    ProblemItemCode:\n";
  y += "      description: |\n";
  y += "        What is wrong at an item's pointer, for programs (the message is for people):\n\n";
  y += "        | code | meaning |\n        |---|---|\n";
  for (const ItemCodeInfo& c : itemCodes()) y += "        | `" + std::string(c.name) + "` | " + std::string(c.meaning) + " |\n";
  y += "      type: string\n      enum:\n";
  for (const ItemCodeInfo& c : itemCodes()) y += "        - " + std::string(c.name) + "\n";
  return y;
}

// The Markdown of docs/api.md's catalogue.
std::string markdownCatalogue() {
  std::string m = "| status | type (after `" + std::string(kProblemTypeBase) + "`) | title | when |\n|---|---|---|---|\n";
  for (const ProblemKindInfo& k : problemKinds())
    m += "| " + std::to_string(k.status) + " | `" + std::string(k.slug) + "` | " + std::string(k.title) + " | " + std::string(k.when) + " |\n";
  m += "\nRequest bodies may have the Content-Encoding " + encodings() + ". Every item of `errors` has a `code`, one of " + codeList() +
       ":\n\n| code | meaning |\n|---|---|\n";
  for (const ItemCodeInfo& c : itemCodes()) m += "| `" + std::string(c.name) + "` | " + std::string(c.meaning) + " |\n";
  return m;
}

// Checks (or, with LEMMM_UPDATE_CATALOGUE=1, rewrites) the text between the lines holding `begin` and `end`.
void checkRegion(const std::string& path, const std::string& begin, const std::string& end, const std::string& expected) {
  std::string text = readFile(path);
  const auto b = text.find(begin);
  ASSERT_NE(b, std::string::npos) << path << " has no line with " << begin;
  const auto from = text.find('\n', b) + 1;
  const auto e = text.find(end, from);
  ASSERT_NE(e, std::string::npos) << path << " has no line with " << end;
  const auto to = text.rfind('\n', e) + 1;
  const std::string actual = text.substr(from, to - from);
  if (actual == expected) return;
  if (const char* u = std::getenv("LEMMM_UPDATE_CATALOGUE"); u && std::string(u) == "1") {
    text.replace(from, to - from, expected);
    std::ofstream(path, std::ios::binary) << text;
    return;
  }
  ADD_FAILURE() << path << ": the catalogue between \"" << begin << "\" and \"" << end
                << "\" differs from service/src/problems.cpp; rerun with LEMMM_UPDATE_CATALOGUE=1 to regenerate it. It should read:\n"
                << expected;
}

TEST(ProblemCatalogue, TablesAreComplete) {
  std::set<std::string_view> slugs, codes;
  for (std::size_t i = 0; i < problemKinds().size(); ++i) {
    const ProblemKindInfo& k = problemKinds()[i];
    EXPECT_EQ(static_cast<std::size_t>(k.kind), i) << k.slug << ": the table is in enum order";
    EXPECT_TRUE(slugs.insert(k.slug).second) << k.slug;
    EXPECT_GE(k.status, 400);
    EXPECT_FALSE(k.when.empty()) << k.slug;
    EXPECT_EQ(k.when.find('|'), std::string_view::npos) << k.slug << ": a | would break the Markdown tables";
  }
  for (std::size_t i = 0; i < itemCodes().size(); ++i) {
    const ItemCodeInfo& c = itemCodes()[i];
    EXPECT_EQ(static_cast<std::size_t>(c.code), i) << c.name;
    EXPECT_TRUE(codes.insert(c.name).second) << c.name;
    EXPECT_EQ(itemCodeName(c.code), c.name);
    EXPECT_EQ(c.meaning.find('|'), std::string_view::npos) << c.name;
  }
  EXPECT_EQ(problemType(ProblemKind::MalformedJson), "tag:lemmm.invalid,2026:problem:malformed-json");
  EXPECT_EQ(problemForStatus(413, "x").type, problemType(ProblemKind::PayloadTooLarge));
  EXPECT_EQ(problemForStatus(416, "x").type, "about:blank");
}

TEST(ProblemCatalogue, OpenApiAndApiDocsHoldTheTables) {
  const std::string root = LEMMM_SOURCE_DIR;
  checkRegion(root + "/api/openapi.yaml", "# BEGIN problem catalogue", "# END problem catalogue", yamlCatalogue());
  checkRegion(root + "/docs/api.md", "<!-- BEGIN problem catalogue", "<!-- END problem catalogue", markdownCatalogue());
}

}  // namespace
}  // namespace lemmm::service
