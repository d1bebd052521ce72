#pragma once
// The bundled trial (data/trials/winter_gait.json) as core types, for the tests and the benchmarks. The
// file is a request body (radians, film foot angles); the server's decoder is tested on the same file.
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "lemmm/model_io.hpp"
#include "lemmm/trial.hpp"

namespace lemmm::test {

inline std::string bundledTrialPath() { return defaultDataDir() + "/trials/winter_gait.json"; }

inline nlohmann::json bundledTrialJson() {
  std::ifstream in(bundledTrialPath());
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

inline Trial bundledTrial() {
  const nlohmann::json j = bundledTrialJson();
  Trial t;
  t.time_s = j.at("time").get<std::vector<double>>();
  t.foot_angles = j.at("foot_angles") == "film" ? FootAngles::Film : FootAngles::Joint;
  for (int c = 0; c < kNumCoords; ++c) {
    const std::string id(kCoordIds[static_cast<std::size_t>(c)]);
    if (j["coordinates"].contains(id)) t.coordinates_rad[static_cast<std::size_t>(c)] = j["coordinates"][id].get<std::vector<double>>();
    if (j["speeds"].contains(id)) t.speeds_rad_s[static_cast<std::size_t>(c)] = j["speeds"][id].get<std::vector<double>>();
    if (c < kNumTorqueCoords && j["torques"].contains(id)) t.torques_Nm[static_cast<std::size_t>(c)] = j["torques"][id].get<std::vector<double>>();
  }
  return t;
}

}  // namespace lemmm::test
