// Loading and validating the model file (docs/model-format.md). Every rejection names the field.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "lemmm/model_io.hpp"
#include "lemmm/units.hpp"

#ifndef LEMMM_DATA_DIR
#define LEMMM_DATA_DIR "data"
#endif

namespace lemmm {
namespace {

using nlohmann::json;

std::string child(const std::string& ptr, std::string_view key) { return ptr + "/" + std::string(key); }
std::string child(const std::string& ptr, std::size_t i) { return ptr + "/" + std::to_string(i); }

const json& need(const json& obj, const std::string& ptr, std::string_view key) {
  if (!obj.is_object()) throw ModelError(ptr, "must be an object");
  const auto it = obj.find(std::string(key));
  if (it == obj.end()) throw ModelError(child(ptr, key), "missing required field");
  return *it;
}

double number(const json& v, const std::string& ptr) {
  if (!v.is_number()) throw ModelError(ptr, "must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw ModelError(ptr, "must be finite");
  return d;
}

double numberField(const json& obj, const std::string& ptr, std::string_view key) { return number(need(obj, ptr, key), child(ptr, key)); }

std::string stringField(const json& obj, const std::string& ptr, std::string_view key) {
  const json& v = need(obj, ptr, key);
  if (!v.is_string()) throw ModelError(child(ptr, key), "must be a string");
  return v.get<std::string>();
}

std::string optionalString(const json& obj, std::string_view key) {
  const auto it = obj.find(std::string(key));
  return (it != obj.end() && it->is_string()) ? it->get<std::string>() : std::string();
}

std::vector<double> numberArray(const json& v, const std::string& ptr) {
  if (!v.is_array()) throw ModelError(ptr, "must be an array of numbers");
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], child(ptr, i)));
  return out;
}

Vec3 vec3Field(const json& obj, const std::string& ptr, std::string_view key) {
  const std::string p = child(ptr, key);
  const auto a = numberArray(need(obj, ptr, key), p);
  if (a.size() != 3) throw ModelError(p, "must have exactly 3 components");
  return Vec3(a[0], a[1], a[2]);
}

NaturalCubicSpline splineFrom(const json& obj, const std::string& ptr, std::string_view xkey, std::string_view ykey, std::size_t min_knots) {
  const auto x = numberArray(need(obj, ptr, xkey), child(ptr, xkey));
  const auto y = numberArray(need(obj, ptr, ykey), child(ptr, ykey));
  if (x.size() != y.size())
    throw ModelError(child(ptr, ykey),
                     "must have as many values as " + std::string(xkey) + " (" + std::to_string(x.size()) + "), has " + std::to_string(y.size()));
  if (x.size() < min_knots) throw ModelError(child(ptr, xkey), "needs at least " + std::to_string(min_knots) + " knots");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1])) throw ModelError(child(child(ptr, xkey), i), "knots must be strictly increasing (sorted, no duplicates)");
  return NaturalCubicSpline(x, y);
}

Vec3 unitAxis(const Vec3& a, const std::string& ptr) {
  const double n = a.norm();
  if (!(n > 1e-9)) throw ModelError(ptr, "axis must be non-zero");
  return a / n;
}

void parseJoints(const json& doc, Model& m) {
  const std::string jp = "/joints";
  const json& joints = need(doc, "", "joints");
  auto expect = [&](const json& j, const std::string& p, std::string_view parent, std::string_view childBody, std::string_view type) {
    if (stringField(j, p, "parent") != parent) throw ModelError(child(p, "parent"), "must be \"" + std::string(parent) + "\"");
    if (stringField(j, p, "child") != childBody) throw ModelError(child(p, "child"), "must be \"" + std::string(childBody) + "\"");
    if (stringField(j, p, "type") != type) throw ModelError(child(p, "type"), "must be \"" + std::string(type) + "\"");
  };
  {
    const std::string p = child(jp, "hip");
    const json& j = need(joints, jp, "hip");
    expect(j, p, "pelvis", "femur", "euler_312");
    const json& c = need(j, p, "coordinates");
    if (c != json::array({"hip_flexion", "hip_adduction", "hip_rotation"}))
      throw ModelError(child(p, "coordinates"), "must be [\"hip_flexion\", \"hip_adduction\", \"hip_rotation\"] (3-1-2 order)");
    m.hip_translation_m = vec3Field(j, p, "translation_m");
  }
  {
    const std::string p = child(jp, "knee");
    const json& j = need(joints, jp, "knee");
    expect(j, p, "femur", "tibia", "planar_z");
    if (stringField(j, p, "coordinate") != "knee_angle") throw ModelError(child(p, "coordinate"), "must be \"knee_angle\"");
    if (need(j, p, "translation_splines") != json::array({"femur_tibia_x", "femur_tibia_y"}))
      throw ModelError(child(p, "translation_splines"), "must be [\"femur_tibia_x\", \"femur_tibia_y\"]");
    m.knee.femur_tibia_z_m = numberField(j, p, "translation_z_m");
  }
  {
    const std::string p = child(jp, "patella");
    const json& j = need(joints, jp, "patella");
    expect(j, p, "tibia", "patella", "planar_z_driven");
    if (stringField(j, p, "driver") != "knee_angle") throw ModelError(child(p, "driver"), "must be \"knee_angle\"");
    if (stringField(j, p, "rotation_spline") != "tibia_patella_rz") throw ModelError(child(p, "rotation_spline"), "must be \"tibia_patella_rz\"");
    if (need(j, p, "translation_splines") != json::array({"tibia_patella_x", "tibia_patella_y"}))
      throw ModelError(child(p, "translation_splines"), "must be [\"tibia_patella_x\", \"tibia_patella_y\"]");
    m.knee.tibia_patella_z_m = numberField(j, p, "translation_z_m");
  }
  struct AxisJoint {
    const char* key;
    const char* parent;
    const char* child;
    const char* coord;
    Vec3* t;
    Vec3* axis;
    Vec3* printed;
  };
  const AxisJoint axisJoints[] = {
      {"ankle", "tibia", "talus", "ankle_angle", &m.ankle_translation_m, &m.ankle_axis, &m.ankle_axis_printed},
      {"subtalar", "talus", "calcaneus", "subtalar_angle", &m.subtalar_translation_m, &m.subtalar_axis, &m.subtalar_axis_printed},
      {"mtp", "calcaneus", "toes", "mtp_angle", &m.mtp_translation_m, &m.mtp_axis, &m.mtp_axis_printed}};
  for (const auto& aj : axisJoints) {
    const std::string p = child(jp, aj.key);
    const json& j = need(joints, jp, aj.key);
    expect(j, p, aj.parent, aj.child, "euler_axis");
    if (stringField(j, p, "coordinate") != aj.coord) throw ModelError(child(p, "coordinate"), "must be \"" + std::string(aj.coord) + "\"");
    *aj.t = vec3Field(j, p, "translation_m");
    *aj.printed = vec3Field(j, p, "axis");
    *aj.axis = unitAxis(*aj.printed, child(p, "axis"));
  }
}

ActiveInterval parseInterval(const json& a, const std::string& p) {
  if (stringField(a, p, "coordinate") != "knee_angle")
    throw ModelError(child(p, "coordinate"), "conditional points may only depend on \"knee_angle\"");
  ActiveInterval iv;
  iv.min_rad = numberField(a, p, "min_rad");
  iv.max_rad = numberField(a, p, "max_rad");
  const json& mi = need(a, p, "min_inclusive");
  const json& ma = need(a, p, "max_inclusive");
  if (!mi.is_boolean()) throw ModelError(child(p, "min_inclusive"), "must be true or false");
  if (!ma.is_boolean()) throw ModelError(child(p, "max_inclusive"), "must be true or false");
  iv.min_inclusive = mi.get<bool>();
  iv.max_inclusive = ma.get<bool>();
  if (!(iv.min_rad < iv.max_rad)) throw ModelError(child(p, "max_rad"), "must be greater than min_rad");
  return iv;
}

Muscle parseMuscle(const json& j, const std::string& p, int expectedNumber) {
  Muscle mu;
  const json& num = need(j, p, "number");
  if (!num.is_number_integer()) throw ModelError(child(p, "number"), "must be an integer");
  mu.number = num.get<int>();
  if (mu.number != expectedNumber)
    throw ModelError(child(p, "number"), "muscles must be numbered 1, 2, ... in Table 4.4 order; expected " + std::to_string(expectedNumber));
  mu.id = stringField(j, p, "id");
  if (mu.id.empty()) throw ModelError(child(p, "id"), "must not be empty");
  mu.name = stringField(j, p, "name");
  mu.routine = optionalString(j, "routine");
  auto positive = [&](std::string_view key) {
    const double v = numberField(j, p, key);
    if (!(v > 0.0)) throw ModelError(child(p, key), "must be > 0");
    return v;
  };
  mu.params.max_isometric_force_N = positive("max_isometric_force_N");
  mu.params.optimal_fiber_length_m = positive("optimal_fiber_length_m");
  mu.params.tendon_slack_length_m = positive("tendon_slack_length_m");
  const double alpha_deg = numberField(j, p, "pennation_angle_deg");
  if (!(alpha_deg >= 0.0 && alpha_deg < 90.0)) throw ModelError(child(p, "pennation_angle_deg"), "must be in [0, 90) degrees");
  mu.params.pennation_angle_rad = degToRad(alpha_deg);

  const std::string pp = child(p, "path");
  const json& path = need(j, p, "path");
  if (!path.is_array()) throw ModelError(pp, "must be an array of path points");
  if (path.size() < 2) throw ModelError(pp, "a muscle needs at least two path points (origin and insertion)");
  if (path.size() > static_cast<std::size_t>(kMaxPathPoints))
    throw ModelError(pp, "at most " + std::to_string(kMaxPathPoints) + " path points are supported");
  int unconditional = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string ip = child(pp, i);
    const json& pt = path[i];
    PathPoint point;
    point.name = stringField(pt, ip, "name");
    const std::string bodyName = stringField(pt, ip, "body");
    const auto body = bodyFromName(bodyName);
    if (!body) throw ModelError(child(ip, "body"), "unknown body \"" + bodyName + "\"");
    point.body = *body;
    point.location_m = vec3Field(pt, ip, "location_m");
    if (const auto it = pt.find("active_when"); it != pt.end())
      point.active = parseInterval(*it, child(ip, "active_when"));
    else
      ++unconditional;
    mu.path.push_back(std::move(point));
  }
  if (unconditional < 2) throw ModelError(pp, "at least two path points must be unconditional");
  if (mu.path.front().active || mu.path.back().active) throw ModelError(pp, "the origin and the insertion must be unconditional");

  deriveMuscleTopology(mu);
  return mu;
}

}  // namespace

std::shared_ptr<const Model> parseModel(std::string_view json_text, std::string source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {  // syntax errors, and numbers beyond double range (out_of_range.406)
    throw ModelError("", std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) throw ModelError("", "the model document must be a JSON object");
  auto m = std::make_shared<Model>();
  m->source = std::move(source);
  if (stringField(doc, "", "format") != "lemmm-model/1") throw ModelError("/format", "must be \"lemmm-model/1\"");
  m->name = stringField(doc, "", "name");
  m->description = optionalString(doc, "description");

  const json& bodies = need(doc, "", "bodies");
  json expectedBodies = json::array();
  for (auto b : kBodyNames) expectedBodies.push_back(std::string(b));
  if (bodies != expectedBodies)
    throw ModelError("/bodies", "must be exactly [\"pelvis\", \"femur\", \"tibia\", \"patella\", \"talus\", \"calcaneus\", \"toes\"]");

  const json& coords = need(doc, "", "coordinates");
  if (!coords.is_array() || coords.size() != kNumCoords) throw ModelError("/coordinates", "must list the 7 generalized coordinates");
  for (std::size_t i = 0; i < kNumCoords; ++i) {
    const std::string p = child("/coordinates", i);
    CoordinateInfo& ci = m->coordinates[i];
    ci.id = stringField(coords[i], p, "id");
    if (ci.id != kCoordIds[i]) throw ModelError(child(p, "id"), "expected \"" + std::string(kCoordIds[i]) + "\" (Table 4.3 order)");
    const auto r = numberArray(need(coords[i], p, "range_rad"), child(p, "range_rad"));
    if (r.size() != 2 || !(r[0] < r[1])) throw ModelError(child(p, "range_rad"), "must be [min, max] with min < max");
    ci.min_rad = r[0];
    ci.max_rad = r[1];
  }

  parseJoints(doc, *m);

  {
    const std::string p = "/knee_splines";
    const json& ks = need(doc, "", "knee_splines");
    auto spl = [&](std::string_view key, std::string_view ykey) { return splineFrom(need(ks, p, key), child(p, key), "knee_angle_rad", ykey, 3); };
    m->knee.femur_tibia_x = spl("femur_tibia_x", "value_m");
    m->knee.femur_tibia_y = spl("femur_tibia_y", "value_m");
    m->knee.tibia_patella_x = spl("tibia_patella_x", "value_m");
    m->knee.tibia_patella_y = spl("tibia_patella_y", "value_m");
    m->knee.tibia_patella_rz = spl("tibia_patella_rz", "value_rad");
  }
  {
    const std::string p = "/film_angles";
    const json& f = need(doc, "", "film_angles");
    const char* keys[] = {"ankle_angle", "subtalar_angle", "mtp_angle"};
    for (std::size_t i = 0; i < 3; ++i) {
      const double k = numberField(f, p, keys[i]);
      if (!(k > 0.0)) throw ModelError(child(p, keys[i]), "must be > 0");
      m->film_factor[i] = k;
    }
  }
  {
    const std::string p = "/curves";
    const json& c = need(doc, "", "curves");
    m->curves.active_force_length =
        splineFrom(need(c, p, "active_force_length"), child(p, "active_force_length"), "x_norm_fiber_length", "y_norm_force", 3);
    m->curves.passive_force_length =
        splineFrom(need(c, p, "passive_force_length"), child(p, "passive_force_length"), "x_norm_fiber_length", "y_norm_force", 3);
    m->curves.force_velocity = splineFrom(need(c, p, "force_velocity"), child(p, "force_velocity"), "x_norm_shortening_velocity", "y_norm_force", 3);
    const auto& fv = m->curves.force_velocity.values();
    m->curves.force_velocity_max = *std::max_element(fv.begin(), fv.end());
    m->curves.tendon_force_strain = splineFrom(need(c, p, "tendon_force_strain"), child(p, "tendon_force_strain"), "x_strain", "y_norm_force", 3);
  }
  {
    const std::string p = "/musculotendon";
    const json& t = need(doc, "", "musculotendon");
    auto pos = [&](std::string_view key) {
      const double v = numberField(t, p, key);
      if (!(v > 0.0)) throw ModelError(child(p, key), "must be > 0");
      return v;
    };
    m->mt.tendon_stiffness_numerator = pos("tendon_stiffness_numerator");
    m->mt.max_shortening_velocity_per_s = pos("max_shortening_velocity_per_s");
    m->mt.slack_fiber_length_norm = pos("slack_fiber_length_norm");
    m->mt.overstretch_fiber_length_norm = pos("overstretch_fiber_length_norm");
    m->mt.tendon_strain_warning = pos("tendon_strain_warning");
    if (!(m->mt.slack_fiber_length_norm < 1.0 && m->mt.overstretch_fiber_length_norm > 1.0))
      throw ModelError(child(p, "overstretch_fiber_length_norm"), "need slack < 1 < overstretch");
  }

  const json& muscles = need(doc, "", "muscles");
  if (!muscles.is_array()) throw ModelError("/muscles", "must be an array");
  if (muscles.empty() || muscles.size() > static_cast<std::size_t>(kMaxMuscles))
    throw ModelError("/muscles",
                     "must hold 1 to " + std::to_string(kMaxMuscles) + " muscles (the LEMMM has 43), has " + std::to_string(muscles.size()));
  std::set<std::string> ids;
  for (std::size_t i = 0; i < muscles.size(); ++i) {
    const std::string p = child("/muscles", i);
    Muscle mu = parseMuscle(muscles[i], p, static_cast<int>(i) + 1);
    if (!ids.insert(mu.id).second) throw ModelError(child(p, "id"), "duplicate muscle id \"" + mu.id + "\"");
    m->muscles.push_back(std::move(mu));
  }
  return m;
}

std::string readDataFile(const std::string& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError("", "cannot open " + std::string(what) + " file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ModelError("", "cannot read " + std::string(what) + " file '" + path + "'");
  return ss.str();
}

std::shared_ptr<const Model> loadModel(const std::string& path) { return parseModel(readDataFile(path, "model"), path); }

std::string defaultDataDir() { return LEMMM_DATA_DIR; }
std::string defaultModelPath() { return std::string(LEMMM_DATA_DIR) + "/models/lemmm.json"; }

}  // namespace lemmm
