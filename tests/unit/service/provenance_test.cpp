// Provenance (service/src/provenance.cpp): the SHA-256 that tells model files apart, the meta block of a
// response after defaults, its Storage header lines (which read back through lemmm's own reader) and
// its ASCII-only header form.
#include "lemmm/service/provenance.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "lemmm/formats/storage.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "lemmm/service/tables.hpp"
#include "lemmm/service/response_writer.hpp"
#include "requests.hpp"
#include "lemmm/service/engine.hpp"
#include "test_support.hpp"

namespace lemmm::service {
namespace {

using nlohmann::json;

TEST(Provenance, Sha256OfKnownTexts) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // One byte apart: different hashes (two model files are told apart).
  EXPECT_NE(sha256Hex("{\"name\": \"LEMMM\"}"), sha256Hex("{\"name\": \"LEMMM\"} "));
}

TEST(Provenance, BuildInfoComesFromTheBuild) {
  const BuildInfo& b = buildInfo();
  EXPECT_EQ(b.api_version, "1");
  EXPECT_FALSE(b.server_version.empty());
  EXPECT_NE(versionText().find(std::string(b.server_version)), std::string::npos);
  for (char c : b.git_commit) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_' || c == '+');
}

TEST(Provenance, MetaCarriesTheEffectiveOptionsAfterDefaults) {
  const Model& m = test::bundledModel();
  const Provenance p{m.name, sha256Hex("model bytes")};
  json trial = requests::smallTrial();
  const Request defaults = decodeRequest(m, Endpoint::Forces, trial.dump());
  const json meta = json::parse(metaHeader(p, defaults));
  EXPECT_EQ(meta["api_version"], "1");
  EXPECT_EQ(meta["server_version"], std::string(buildInfo().server_version));
  EXPECT_EQ(meta["model"]["name"], m.name);
  EXPECT_EQ(meta["model"]["sha256"], sha256Hex("model bytes"));
  EXPECT_EQ(meta["sides"], json::array({"r"}));
  EXPECT_FALSE(meta.contains("subject"));
  EXPECT_EQ(meta["options"], json::parse(R"({"criterion": "activation", "exponent": 2, "solver": "dual_newton",
                                              "reserves": {"enabled": false, "optimal_torque_Nm": 1}})"));
  trial["options"] = json::parse(R"({"criterion": {"type": "minmax"}, "solver": "ipopt", "reserves": {"optimal_torque_Nm": 5}})");
  trial["subject"] = json::parse(R"({"height_m": 1.62})");
  const Request chosen = decodeRequest(m, Endpoint::Forces, trial.dump());
  const json meta2 = json::parse(metaHeader(p, chosen));
  EXPECT_EQ(meta2["options"], json::parse(R"({"criterion": "minmax", "solver": "ipopt", "reserves": {"enabled": true, "optimal_torque_Nm": 5}})"));
  EXPECT_EQ(meta2["subject"]["form"], "height_m");
  EXPECT_EQ(meta2["subject"]["sha256"], sha256Hex(chosen.subject->key));
  // Another subject, another hash.
  trial["subject"] = json::parse(R"({"height_m": 1.63})");
  EXPECT_NE(json::parse(metaHeader(p, decodeRequest(m, Endpoint::Forces, trial.dump())))["subject"]["sha256"], meta2["subject"]["sha256"]);
  // /geometry has no static optimization: no options.
  EXPECT_FALSE(json::parse(metaHeader(p, decodeRequest(m, Endpoint::Geometry, requests::smallTrial().dump()))).contains("options"));
}

TEST(Provenance, TheMetaHeaderIsAsciiAndTheSameJson) {
  const Model& m = test::bundledModel();
  const Provenance p{"Modèle \xF0\x9F\xA6\xB5 \"leg\"", "00"};
  const Request r = decodeRequest(m, Endpoint::Geometry, requests::smallTrial().dump());
  const std::string header = metaHeader(p, r);
  for (char c : header) EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f) << header;
  EXPECT_EQ(json::parse(header)["model"]["name"], "Modèle \xF0\x9F\xA6\xB5 \"leg\"");
  EXPECT_NE(header.find("\\ud83e\\uddb5"), std::string::npos) << header;  // U+1F9B5 as a surrogate pair
}

TEST(Provenance, ResponsesAndStorageTablesCarryIt) {
  const Model& m = test::bundledModel();
  const Provenance p{m.name, sha256Hex("x")};
  Request r = decodeRequest(m, Endpoint::Forces, requests::smallTrial().dump());
  Engine engine(m, {}, {1, 16});
  const ComputeResult c = engine.run(r);
  const json withMeta = json::parse(encodeResponse(m, r, c, &p));
  EXPECT_EQ(withMeta["meta"], json::parse(metaHeader(p, r)));
  EXPECT_FALSE(json::parse(encodeResponse(m, r, c)).contains("meta"));
  // The Storage table reads back through lemmm's reader: the lemmm_* lines are header lines it keeps.
  const formats::StorageTable t = formats::readStorage(encodeTable(m, r, c, ResponseFormat::Storage, TableChoice{}, &p), "sto");
  std::map<std::string, std::string> header(t.header.begin(), t.header.end());
  EXPECT_EQ(header["lemmm_model_sha256"], sha256Hex("x"));
  EXPECT_EQ(header["lemmm_api_version"], "1");
  EXPECT_EQ(header["lemmm_solver"], "dual_newton");
  EXPECT_EQ(header["lemmm_reserves"], "off");
  EXPECT_EQ(header["lemmm_sides"], "r");
  EXPECT_EQ(t.rows, 3u);
}

}  // namespace
}  // namespace lemmm::service
