#include "json_codec.hpp"

#include "request_log.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unordered_set>

namespace lemmm::server {

using nlohmann::json;
using ordered_json = nlohmann::ordered_json;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxReportedErrors = 50;
constexpr int kMaxDepth = 32;  // a trial nests 4 deep; deeper bodies are refused before they cost anything
constexpr double kMaxSpeed_rad_s = 1000.0;  // 57 000 deg/s
constexpr double kMaxTorque_Nm = 1e5;
constexpr double kMaxAbsTime_s = 1e6;
constexpr double kMinTimeStep_s = 1e-6;

constexpr std::array<std::string_view, kNumQuantities> kQuantityNames = {
    "mt_length", "mt_shortening_velocity", "moment_arms", "moment_vectors", "fiber_length", "tendon_length",
    "tendon_strain", "pennation_angle", "fiber_shortening_velocity", "static_force", "tendon_force",
    "dynamic_force", "state", "force", "activation"};
constexpr std::array<std::string_view, kNumQuantities> kQuantityUnits = {
    "m", "m/s", "m", "m", "m", "m", "1", "rad", "m/s", "N", "N", "N", "1", "N", "1"};
}  // namespace

std::string_view endpointPath(Endpoint e) noexcept {
  switch (e) {
    case Endpoint::Geometry: return "/geometry";
    case Endpoint::MuscleState: return "/muscle-state";
    case Endpoint::Forces: return "/forces";
  }
  return "/geometry";
}
std::string_view quantityName(Quantity q) noexcept { return kQuantityNames[static_cast<std::size_t>(q)]; }
std::string_view quantityUnit(Quantity q) noexcept { return kQuantityUnits[static_cast<std::size_t>(q)]; }
Stage quantityStage(Quantity q) noexcept {
  if (q <= Quantity::MomentVectors) return Stage::Geometry;
  if (q <= Quantity::State) return Stage::MuscleState;
  return Stage::Forces;
}

namespace {

Stage endpointStage(Endpoint e) {
  return e == Endpoint::Geometry ? Stage::Geometry : (e == Endpoint::MuscleState ? Stage::MuscleState : Stage::Forces);
}

std::string escapePointerToken(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// Collects every problem of a body before answering, so a user fixes them all in one round.
class Errors {
 public:
  void add(std::string pointer, std::string message) {
    ++count_;
    if (items_.size() < kMaxReportedErrors) items_.push_back({std::move(pointer), std::move(message)});
  }
  [[nodiscard]] bool any() const { return count_ > 0; }
  [[noreturn]] void raise() const {
    Problem p;
    p.status = 422;
    p.title = "The trial is not valid";
    p.detail = std::to_string(count_) + (count_ == 1 ? " problem" : " problems") + " in the request body" +
               (count_ > items_.size() ? " (the first " + std::to_string(items_.size()) + " are listed)" : "") +
               "; see errors[].pointer.";
    p.errors = items_;
    throw RequestError(std::move(p));
  }

 private:
  std::vector<ProblemItem> items_;
  std::size_t count_ = 0;
};

std::string typeName(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

// A numeric series: array of finite numbers. Returns false (and reports) if unusable.
bool readSeries(const json& v, const std::string& ptr, std::size_t expected, bool expectedKnown, double scale,
                std::vector<double>& out, Errors& err) {
  if (!v.is_array()) {
    err.add(ptr, "must be an array of numbers, got " + typeName(v));
    return false;
  }
  bool ok = true;
  if (expectedKnown && v.size() != expected) {
    err.add(ptr, "has " + std::to_string(v.size()) + " values but time has " + std::to_string(expected) +
                     " (every series needs one value per time entry)");
    ok = false;
  }
  out.clear();
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const json& x = v[i];
    // Invalid values keep their place (as NaN) so that later checks point at the right index.
    if (!x.is_number()) {
      err.add(ptr + "/" + std::to_string(i), "must be a number, got " + typeName(x));
      ok = false;
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const double d = x.get<double>();
    if (!std::isfinite(d)) {
      err.add(ptr + "/" + std::to_string(i), "must be a finite number");
      ok = false;
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    out.push_back(d * scale);
  }
  return ok;
}

const std::set<std::string>& topLevelKeys() {
  static const std::set<std::string> k = {"time", "units", "foot_angles", "coordinates", "speeds", "torques", "outputs", "options"};
  return k;
}

std::string keyList(const std::vector<std::string_view>& keys) {
  std::string s;
  for (auto k : keys) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

std::vector<std::string_view> coordKeys(int n) {
  std::vector<std::string_view> v;
  for (int i = 0; i < n; ++i) v.push_back(kCoordIds[static_cast<std::size_t>(i)]);
  return v;
}

void decodeOptions(const json& o, Request& r, Errors& err) {
  if (!o.is_object()) {
    err.add("/options", "must be an object");
    return;
  }
  r.options_given = !o.empty();
  for (auto it = o.begin(); it != o.end(); ++it) {
    const std::string key = it.key();
    const std::string ptr = "/options/" + escapePointerToken(key);
    const json& v = it.value();
    if (key == "criterion") {
      if (!v.is_object()) { err.add(ptr, "must be an object like {\"type\": \"activation\", \"exponent\": 2}"); continue; }
      bool exponentGiven = false;
      for (auto c = v.begin(); c != v.end(); ++c) {
        const std::string cp = ptr + "/" + escapePointerToken(c.key());
        if (c.key() == "type") {
          const std::string t = c.value().is_string() ? c.value().get<std::string>() : "";
          if (t == "activation") r.options.criterion.type = CriterionType::Activation;
          else if (t == "stress") r.options.criterion.type = CriterionType::Stress;
          else if (t == "minmax") r.options.criterion.type = CriterionType::MinMax;
          else err.add(cp, "must be one of \"activation\" (sum (F/F^dyn)^p, the thesis' Eq. 4.39), \"stress\" (sum (F/F_o^M)^p) or \"minmax\" (minimise the largest F/F^dyn)");
        } else if (c.key() == "exponent") {
          exponentGiven = true;
          if (!c.value().is_number() || !std::isfinite(c.value().get<double>())) { err.add(cp, "must be a number from 1 to 10"); continue; }
          const double p = c.value().get<double>();
          if (!(p >= 1.0 && p <= 10.0)) err.add(cp, "must be from 1 to 10 (got " + c.value().dump() + ")");
          else r.options.criterion.exponent = p;
        } else {
          err.add(cp, "unknown key; criterion takes \"type\" and \"exponent\"");
        }
      }
      if (exponentGiven && r.options.criterion.type == CriterionType::MinMax)
        err.add(ptr + "/exponent", "does not apply to the \"minmax\" criterion");
    } else if (key == "solver") {
      const std::string s = v.is_string() ? v.get<std::string>() : "";
      if (s == "dual_newton") r.options.solver = SolverKind::DualNewton;
      else if (s == "ipopt") r.options.solver = SolverKind::Ipopt;
      else err.add(ptr, "must be \"dual_newton\" (default) or \"ipopt\" (reference)");
    } else if (key == "reserves") {
      if (v.is_boolean()) {
        r.options.reserves.enabled = v.get<bool>();
      } else if (v.is_object()) {
        r.options.reserves.enabled = true;
        for (auto c = v.begin(); c != v.end(); ++c) {
          const std::string cp = ptr + "/" + escapePointerToken(c.key());
          if (c.key() == "optimal_torque_Nm") {
            const double t = c.value().is_number() ? c.value().get<double>() : -1.0;
            if (!(std::isfinite(t) && t >= 1e-3 && t <= 1e4)) err.add(cp, "must be a number from 0.001 to 10000 (N m)");
            else r.options.reserves.optimal_torque_Nm = t;
          } else if (c.key() == "enabled") {
            if (!c.value().is_boolean()) err.add(cp, "must be true or false");
            else r.options.reserves.enabled = c.value().get<bool>();
          } else {
            err.add(cp, "unknown key; reserves take \"enabled\" and \"optimal_torque_Nm\"");
          }
        }
      } else {
        err.add(ptr, "must be true, false or an object {\"optimal_torque_Nm\": 1.0}");
      }
    } else {
      err.add(ptr, "unknown option; /forces takes \"criterion\", \"solver\" and \"reserves\"");
    }
  }
}

}  // namespace

namespace {

// Re-reads a body that failed to parse, tracking the JSON pointer of the value being read, so that the
// error can point at it (a number beyond the range of double, or the place where the syntax breaks).
class PointerTracker : public nlohmann::json_sax<json> {
 public:
  [[nodiscard]] std::string pointer() const {
    std::string p;
    for (const auto& f : stack_) {
      if (f.array ? f.count == 0 : f.key.empty() && !f.hasKey) break;
      p += "/" + (f.array ? std::to_string(f.count - 1) : escapePointerToken(f.key));
    }
    return p;
  }
  bool overflow = false;
  bool tooDeep = false;  // stopped where nesting exceeds kMaxDepth
  std::string message;
  std::size_t end = 0;    // byte just past the failing token
  std::string lastToken;  // its text

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    if (stack_.size() >= static_cast<std::size_t>(kMaxDepth)) return tooDeep = true, false;
    stack_.push_back({false, 0, {}, false});
    return true;
  }
  bool key(string_t& k) override {
    stack_.back().key = k;
    stack_.back().hasKey = true;
    return true;
  }
  bool end_object() override {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    if (stack_.size() >= static_cast<std::size_t>(kMaxDepth)) return tooDeep = true, false;
    stack_.push_back({true, 0, {}, false});
    return true;
  }
  bool end_array() override {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& ex) override {
    overflow = ex.id == 406;  // out_of_range.406: number overflow
    end = position;
    lastToken = token;
    message = ex.what();
    // The failing value was not reported: count it, so that the pointer names it.
    value();
    return false;
  }

 private:
  struct Frame {
    bool array;
    std::size_t count;  // elements seen so far (arrays)
    std::string key;    // current key (objects)
    bool hasKey;
  };
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().count;
    return true;
  }
  std::vector<Frame> stack_;
};

}  // namespace

namespace {

struct TooDeep {};
struct TooManyValues {};

// Finds, in a body the fast parse refused for nesting or duplicate keys, the pointer to blame.
class StructureTracker : public nlohmann::json_sax<json> {
 public:
  std::string tooDeepAt;
  std::vector<std::string> duplicates;
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool key(string_t& k) override {
    Frame& f = stack_.back();
    f.key = k;
    if (!f.keys.insert(k).second && duplicates.size() < kMaxReportedErrors) duplicates.push_back(pointer());
    return true;
  }
  bool end_object() override { stack_.pop_back(); return true; }
  bool end_array() override { stack_.pop_back(); return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Frame {
    bool array;
    std::size_t count = 0;
    std::string key;
    std::set<std::string> keys;
  };
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().count;
    return true;
  }
  bool open(bool array) {
    value();
    if (stack_.size() >= static_cast<std::size_t>(kMaxDepth)) {
      tooDeepAt = pointer();
      return false;
    }
    stack_.push_back({array, 0, {}, {}});
    return true;
  }
  [[nodiscard]] std::string pointer() const {
    std::string p;
    for (const auto& f : stack_) {
      p.push_back('/');
      p.append(f.array ? std::to_string(f.count - 1) : escapePointerToken(f.key));
    }
    return p;
  }
  std::vector<Frame> stack_;
};

}  // namespace

Request decodeRequest(const Model& model, Endpoint endpoint, std::string_view body, const RequestLimits& limits) {
  json doc;
  // Duplicate keys would silently lose a value (nlohmann keeps the last): they are refused (422), found
  // cheaply during the one parse; deep nesting is refused (400) before it can cost stack or time.
  // The document is also held to a budget of values, what a trial of limits.max_frames frames can
  // hold, so that a body of many tiny values cannot make the parsed document ten times its size.
  bool duplicateKey = false;
  std::vector<std::unordered_set<std::string>> objectKeys;
  const std::size_t valueBudget = limits.max_frames * (2 * kNumCoords + kNumTorqueCoords + 1) + 4096;
  std::size_t values = 0;
  const json::parser_callback_t guard = [&](int depth, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start:
        if (depth >= kMaxDepth) throw TooDeep{};
        if (++values > valueBudget) throw TooManyValues{};
        objectKeys.emplace_back();
        break;
      case json::parse_event_t::array_start:
        if (depth >= kMaxDepth) throw TooDeep{};
        if (++values > valueBudget) throw TooManyValues{};
        break;
      case json::parse_event_t::value:
        if (++values > valueBudget) throw TooManyValues{};
        break;
      case json::parse_event_t::key:
        if (!objectKeys.back().insert(parsed.get_ref<const std::string&>()).second) duplicateKey = true;
        break;
      case json::parse_event_t::object_end:
        objectKeys.pop_back();
        break;
      default: break;
    }
    return true;
  };
  bool tooDeep = false;
  std::string deepText;  // the body with overflowing numbers replaced, when nesting was found too deep there
  try {
    doc = json::parse(body.begin(), body.end(), guard);
  } catch (const TooDeep&) {
    tooDeep = true;
  } catch (const TooManyValues&) {
    Problem p;
    p.status = 413;
    p.title = "Too many values";
    p.detail = "The request body holds more than " + std::to_string(valueBudget) + " JSON values, more than a trial of " +
               std::to_string(limits.max_frames) + " frames (--max-frames) can hold. Split the trial into shorter pieces.";
    p.errors.push_back({"", "more than " + std::to_string(valueBudget) + " values"});
    throw RequestError(std::move(p));
  } catch (const json::exception& e) {
    // Find where and why: overflowing numbers (well-formed JSON but values no double can hold: a 422 like
    // any non-finite value) are replaced by 0 one by one, until the body parses (422, listing each) or a
    // syntax error remains (400 at its place).
    std::string text(body);
    std::vector<ProblemItem> overflows;
    for (;;) {
      PointerTracker tracker;
      if (json::sax_parse(text.begin(), text.end(), &tracker)) break;
      if (tracker.tooDeep) {
        tooDeep = true;  // reported below, as for a body without overflowing numbers
        deepText = std::move(text);
        break;
      }
      if (tracker.overflow && overflows.size() < kMaxReportedErrors && tracker.end >= tracker.lastToken.size() &&
          text.compare(tracker.end - tracker.lastToken.size(), tracker.lastToken.size(), tracker.lastToken) == 0) {
        overflows.push_back({tracker.pointer(), "must be a finite number (overflows double precision)"});
        text.replace(tracker.end - tracker.lastToken.size(), tracker.lastToken.size(), "0");
        continue;
      }
      Problem p;
      p.status = 400;
      p.title = "Malformed JSON";
      p.detail = std::string("The request body is not valid JSON: ") + (tracker.overflow ? e.what() : tracker.message);
      p.errors.push_back({tracker.pointer(), "not valid JSON here: " + tracker.message});
      throw RequestError(std::move(p));
    }
    if (!tooDeep) {
      Problem p;
      p.status = 422;
      p.title = "The trial is not valid";
      p.detail = std::to_string(overflows.size()) + " number(s) in the body beyond the range of double precision";
      p.errors = std::move(overflows);
      throw RequestError(std::move(p));
    }
  }
  if (tooDeep || duplicateKey) {
    StructureTracker t;
    if (deepText.empty()) json::sax_parse(body.begin(), body.end(), &t);
    else json::sax_parse(deepText.begin(), deepText.end(), &t);
    Problem p;
    if (tooDeep) {
      p.status = 400;
      p.title = "JSON nested too deeply";
      p.detail = "The request body nests arrays or objects more than " + std::to_string(kMaxDepth) +
                 " deep; a trial nests at most 4 deep.";
      p.errors.push_back({t.tooDeepAt, "nesting deeper than " + std::to_string(kMaxDepth) + " levels starts here"});
    } else {
      p.status = 422;
      p.title = "The trial is not valid";
      p.detail = "The request body repeats a key in an object; which value was meant is ambiguous (RFC 8259 section 4).";
      for (const auto& d : t.duplicates) p.errors.push_back({d, "duplicate key: this key appears earlier in the same object"});
    }
    throw RequestError(std::move(p));
  }
  // nlohmann's lexer takes a NUL byte for the end of the input: a body that parsed but holds one had
  // bytes after it silently dropped. (A NUL inside a string or between tokens is a parse error above,
  // with its pointer; JSON text never holds a raw NUL.)
  if (const auto nul = body.find('\0'); nul != std::string_view::npos) {
    Problem p;
    p.status = 400;
    p.title = "Malformed JSON";
    p.detail = "The request body holds a NUL byte at offset " + std::to_string(nul) + "; JSON text cannot contain one.";
    p.errors.push_back({"", "not valid JSON: NUL byte at offset " + std::to_string(nul)});
    throw RequestError(std::move(p));
  }
  if (const auto t = doc.is_object() ? doc.find("time") : doc.end(); doc.is_object() && t != doc.end() && t->is_array() &&
                                                                     t->size() > limits.max_frames) {
    Problem p;
    p.status = 413;
    p.title = "Too many frames";
    p.detail = "The trial has " + std::to_string(t->size()) + " frames; this server computes at most " +
               std::to_string(limits.max_frames) + " per request (--max-frames). Split the trial into shorter pieces.";
    p.errors.push_back({"/time", "has " + std::to_string(t->size()) + " frames, above the limit of " + std::to_string(limits.max_frames)});
    throw RequestError(std::move(p));
  }
  Errors err;
  Request r;
  r.endpoint = endpoint;
  if (!doc.is_object()) {
    err.add("", "the body must be a JSON object (a trial), got " + typeName(doc));
    err.raise();
  }
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (!topLevelKeys().count(it.key()))
      err.add("/" + escapePointerToken(it.key()),
              "unknown key; a trial has time, units, foot_angles, coordinates, speeds, torques, outputs, options");

  // units
  double angleScale = 1.0;
  if (const auto u = doc.find("units"); u != doc.end()) {
    if (!u->is_object()) err.add("/units", "must be an object like {\"angle\": \"rad\"}");
    else
      for (auto it = u->begin(); it != u->end(); ++it) {
        const std::string ptr = "/units/" + escapePointerToken(it.key());
        if (it.key() != "angle") { err.add(ptr, "unknown key; units has only \"angle\" (torques are N m, time s)"); continue; }
        const std::string a = it.value().is_string() ? it.value().get<std::string>() : "";
        if (a == "rad") angleScale = 1.0;
        else if (a == "deg") { angleScale = kPi / 180.0; r.degrees = true; }
        else err.add(ptr, "must be \"rad\" or \"deg\"");
      }
  }
  // foot_angles
  if (const auto f = doc.find("foot_angles"); f != doc.end()) {
    const std::string a = f->is_string() ? f->get<std::string>() : "";
    if (a == "joint") r.trial.foot_angles = FootAngles::Joint;
    else if (a == "film") r.trial.foot_angles = FootAngles::Film;
    else err.add("/foot_angles", "must be \"joint\" (theta6..theta8, the default) or \"film\" (film-plane angles, Eqs. 4.1-4.3)");
  }
  // time
  std::size_t n = 0;
  bool timeOk = false;
  if (const auto t = doc.find("time"); t == doc.end()) {
    err.add("/time", "missing: a trial needs \"time\", an array of strictly increasing times in seconds");
  } else if (readSeries(*t, "/time", 0, false, 1.0, r.trial.time_s, err)) {
    n = r.trial.time_s.size();
    timeOk = true;
    if (n == 0) {
      err.add("/time", "is empty: a trial needs at least one frame");
      timeOk = false;
    }
    for (std::size_t i = 1; i < n; ++i)
      if (!(r.trial.time_s[i] > r.trial.time_s[i - 1])) {
        err.add("/time/" + std::to_string(i), "time must be strictly increasing (" + std::to_string(r.trial.time_s[i]) +
                                                  " s follows " + std::to_string(r.trial.time_s[i - 1]) + " s)");
        timeOk = false;
      }
  }
  // coordinates, speeds, torques
  std::array<bool, kNumCoords> coordGiven{}, speedGiven{}, unusedGiven{};
  auto readBlock = [&](const char* key, int ncoords, double scale, auto& target, const char* what,
                       std::array<bool, kNumCoords>& given) {
    const auto b = doc.find(key);
    if (b == doc.end()) return;
    const std::string ptr = std::string("/") + key;
    if (!b->is_object()) { err.add(ptr, std::string("must be an object keyed by ") + what); return; }
    for (auto it = b->begin(); it != b->end(); ++it) {
      const std::string cp = ptr + "/" + escapePointerToken(it.key());
      const auto c = coordIndex(it.key());
      if (!c || *c >= ncoords) {
        err.add(cp, "unknown " + std::string(what) + "; expected one of " + keyList(coordKeys(ncoords)) +
                        (std::string(key) == "torques" && it.key() == "mtp_angle"
                             ? " (the static optimization constrains six coordinates, Section 4.3; the MTP carries no torque)"
                             : ""));
        continue;
      }
      given[static_cast<std::size_t>(*c)] = true;
      readSeries(it.value(), cp, n, timeOk, scale, target[static_cast<std::size_t>(*c)], err);
    }
  };
  readBlock("coordinates", kNumCoords, angleScale, r.trial.coordinates_rad, "coordinate", coordGiven);
  readBlock("speeds", kNumCoords, angleScale, r.trial.speeds_rad_s, "coordinate", speedGiven);
  readBlock("torques", kNumTorqueCoords, 1.0, r.trial.torques_Nm, "torque coordinate", unusedGiven);

  // Physical plausibility limits (docs/api.md): far beyond human motion, they keep every computed
  // quantity finite.
  auto limit = [&](const auto& series, const char* block, int count, double maxAbs, const char* unit) {
    for (int c = 0; c < count; ++c) {
      const auto& v = series[static_cast<std::size_t>(c)];
      for (std::size_t i = 0; i < v.size(); ++i)
        if (std::abs(v[i]) > maxAbs) {
          std::ostringstream m;
          m << "magnitude above the limit of " << maxAbs << " " << unit;
          err.add(std::string("/") + block + "/" + std::string(kCoordIds[static_cast<std::size_t>(c)]) + "/" + std::to_string(i), m.str());
        }
    }
  };
  limit(r.trial.speeds_rad_s, "speeds", kNumCoords, kMaxSpeed_rad_s, "rad/s");
  limit(r.trial.torques_Nm, "torques", kNumTorqueCoords, kMaxTorque_Nm, "N m");
  if (timeOk)
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(r.trial.time_s[i]) > kMaxAbsTime_s) {
        err.add("/time/" + std::to_string(i), "magnitude above the limit of 1e6 s");
        timeOk = false;
      } else if (i > 0 && r.trial.time_s[i] - r.trial.time_s[i - 1] < kMinTimeStep_s) {
        err.add("/time/" + std::to_string(i), "time step below the limit of 1e-6 s");
        timeOk = false;
      }
    }

  // Speeds for coordinates the trial does not give, and speeds that cannot be derived.
  for (int c = 0; c < kNumCoords; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    if (speedGiven[uc] && !coordGiven[uc])
      err.add("/speeds/" + std::string(kCoordIds[uc]),
              "speed given for a coordinate that /coordinates does not give (an absent coordinate is zero)");
    if (timeOk && n == 1 && r.trial.coordinates_rad[uc].size() == 1 && !speedGiven[uc])
      err.add("/speeds/" + std::string(kCoordIds[uc]),
              "missing: with a single frame the speed of a given coordinate cannot be derived from the coordinates");
  }
  // Range of every given coordinate, in the joint convention (film angles are converted first).
  if (timeOk) {
    for (int c = 0; c < kNumCoords; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      const auto& q = r.trial.coordinates_rad[uc];
      if (q.size() != n) continue;
      const bool film = r.trial.foot_angles == FootAngles::Film && c >= kAnkleAngle;
      const auto& info = model.coordinates[uc];
      for (std::size_t i = 0; i < n; ++i) {
        const std::string ptr = "/coordinates/" + std::string(kCoordIds[uc]) + "/" + std::to_string(i);
        if (film && !(std::abs(q[i]) < 0.5 * kPi)) {
          err.add(ptr, "a film-plane angle must lie strictly between -90 and 90 degrees");
          continue;
        }
        const double v = toJointAngle(model, r.trial.foot_angles, c, q[i]);
        if (v < info.min_rad || v > info.max_rad) {
          std::ostringstream m;
          m << "outside the model's range of " << info.id << ": " << v << " rad";
          if (r.degrees || film) m << " (given " << (r.degrees ? q[i] * 180.0 / kPi : q[i]) << (r.degrees ? " deg" : " rad") << (film ? ", film-plane" : "") << ")";
          m << " is not in [" << info.min_rad << ", " << info.max_rad << "] rad";
          err.add(ptr, m.str());
        }
      }
    }
  }
  // outputs
  const Stage stage = endpointStage(endpoint);
  if (const auto o = doc.find("outputs"); o != doc.end()) {
    if (!o->is_array()) err.add("/outputs", "must be an array of quantity names");
    else {
      std::set<int> chosen;
      for (std::size_t i = 0; i < o->size(); ++i) {
        const std::string ptr = "/outputs/" + std::to_string(i);
        const json& v = (*o)[i];
        int found = -1;
        if (v.is_string())
          for (int q = 0; q < kNumQuantities; ++q)
            if (kQuantityNames[static_cast<std::size_t>(q)] == v.get<std::string>()) found = q;
        if (found < 0) {
          std::string shown = v.dump(-1, ' ', false, json::error_handler_t::replace);
          if (shown.size() > 64) shown = shown.substr(0, 60) + " ...";
          err.add(ptr, "unknown quantity " + shown);
          continue;
        }
        if (quantityStage(static_cast<Quantity>(found)) > stage) {
          err.add(ptr, "\"" + std::string(kQuantityNames[static_cast<std::size_t>(found)]) + "\" is not computed by " +
                           std::string(endpointPath(endpoint)));
          continue;
        }
        chosen.insert(found);
      }
      for (int q : chosen) r.outputs.push_back(static_cast<Quantity>(q));
    }
  } else if (endpoint == Endpoint::Forces) {
    r.outputs = {Quantity::DynamicForce, Quantity::Force, Quantity::Activation};
  } else {
    for (int q = 0; q < kNumQuantities; ++q)
      if (quantityStage(static_cast<Quantity>(q)) <= stage) r.outputs.push_back(static_cast<Quantity>(q));
  }
  // options
  if (const auto o = doc.find("options"); o != doc.end()) decodeOptions(*o, r, err);
  // torques are what /forces needs
  if (endpoint == Endpoint::Forces) {
    bool any = false;
    for (const auto& t : r.trial.torques_Nm) any = any || !t.empty();
    const auto t = doc.find("torques");
    if (t == doc.end())
      err.add("/torques", "missing: /forces needs joint torques (N m) for at least one of " + keyList(coordKeys(kNumTorqueCoords)));
    else if (t->is_object() && t->empty())
      err.add("/torques", "is empty: give the torque (N m) of at least one of " + keyList(coordKeys(kNumTorqueCoords)));
    (void)any;
  }
  if (err.any()) err.raise();
  return r;
}

// -------------------------------------------------------------------------------------------------
// Responses
// -------------------------------------------------------------------------------------------------
namespace {

// Responses are large (the bundled trial's /muscle-state answer holds ~40 000 numbers; a 100 000-frame
// trial's tens of MB), so they are written straight into a buffer with the shortest round-trip formatting
// of each double (std::to_chars), handed to the sink whenever it holds kFlushBytes, never built whole.
class JsonWriter {
 public:
  static constexpr std::size_t kFlushBytes = 64 * 1024;
  explicit JsonWriter(const ResponseSink& sink) : sink_(sink) { out_.reserve(kFlushBytes + 4096); }
  void beginObject() { sep(); out_ += '{'; first_ = true; }
  void endObject() { out_ += '}'; first_ = false; maybeFlush(); }
  void beginArray() { sep(); out_ += '['; first_ = true; }
  void endArray() { out_ += ']'; first_ = false; maybeFlush(); }
  void key(std::string_view k) {
    sep();
    writeString(k);
    out_ += ':';
    first_ = true;  // the value follows without a comma
  }
  void value(double v) {
    sep();
    if (!std::isfinite(v)) { out_ += "null"; return; }  // unreachable: compute() rejects non-finite results
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
  }
  void value(int v) { value(static_cast<double>(v)); }
  void value(std::size_t v) { sep(); out_ += std::to_string(v); }
  void value(std::string_view s) { sep(); writeString(s); }
  void value(const char* s) { value(std::string_view(s)); }
  void value(bool b) { sep(); out_ += b ? "true" : "false"; }
  template <class F>
  void series(std::size_t n, F&& f) {
    beginArray();
    for (std::size_t i = 0; i < n; ++i) {
      value(f(i));
      if (out_.size() >= kFlushBytes) flush();
    }
    endArray();
  }
  void finish() { flush(); }

 private:
  void maybeFlush() {
    if (out_.size() >= kFlushBytes) flush();
  }
  void flush() {
    if (out_.empty()) return;
    if (!sink_(std::string_view(out_))) throw ResponseAborted();
    out_.clear();
  }
  void sep() {
    if (!first_) out_ += ',';
    first_ = false;
  }
  void writeString(std::string_view s) { out_ += jsonString(s); }
  const ResponseSink& sink_;
  std::string out_;
  bool first_ = true;
};

struct Warning {
  std::string code, message;
  const std::string* muscle = nullptr;
  std::vector<std::size_t> frames;
  bool hasFrames = false;
};

}  // namespace

void writeResponse(const Model& model, const Request& req, const ComputeResult& res, const ResponseSink& sink) {
  const std::size_t n = res.frames;
  JsonWriter w(sink);
  std::vector<Warning> warnings;
  w.beginObject();
  w.key("endpoint");
  w.value(endpointPath(req.endpoint));
  w.key("model");
  w.beginObject();
  w.key("name");
  w.value(model.name);
  w.key("muscles");
  w.value(model.muscles.size());
  w.endObject();
  w.key("time");
  w.series(n, [&](std::size_t i) { return req.trial.time_s[i]; });

  w.key("units");
  w.beginObject();
  w.key("time"); w.value("s");
  w.key("coordinates"); w.value("rad");
  w.key("speeds"); w.value("rad/s");
  for (Quantity q : req.outputs) {
    w.key(quantityName(q));
    w.value(quantityUnit(q));
  }
  if (req.endpoint == Endpoint::Forces) {
    w.key("frames.objective"); w.value("1");
    w.key("frames.max_activation"); w.value("1");
    w.key("frames.residuals"); w.value("N m");
    if (req.options.reserves.enabled) { w.key("frames.reserve_torques"); w.value("N m"); }
  }
  w.endObject();

  // Coordinates and speeds as computed (joint convention), with the patella angle theta5.
  const auto jointSeries = [&](const char* key, auto&& value, const std::vector<double>& patella) {
    w.key(key);
    w.beginObject();
    for (int c = 0; c < kNumCoords; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      w.key(kCoordIds[uc]);
      w.series(n, [&](std::size_t i) { return value(res.prepared.frames[i], uc); });
    }
    w.key("patella_angle");
    w.series(n, [&](std::size_t i) { return patella[i]; });
    w.endObject();
  };
  jointSeries("coordinates", [](const FrameCoordinates& f, std::size_t c) { return f.q_rad[c]; }, res.patella_rad);
  jointSeries("speeds", [](const FrameCoordinates& f, std::size_t c) { return f.qdot_rad_s[c]; }, res.patella_rad_s);
  if (res.prepared.anySpeedDerived()) {
    std::size_t count = 0;
    w.key("speeds_derived");
    w.beginObject();
    w.key("coordinates");
    w.beginArray();
    for (int c = 0; c < kNumCoords; ++c)
      if (res.prepared.speed_derived[static_cast<std::size_t>(c)]) {
        w.value(kCoordIds[static_cast<std::size_t>(c)]);
        ++count;
      }
    w.endArray();
    w.key("method");
    w.value(kDerivedSpeedMethod);
    w.endObject();
    warnings.push_back({"speeds_derived", "speeds of " + std::to_string(count) +
                                              " coordinate(s) were not given and were derived from the coordinates (see speeds_derived)", nullptr, {}, false});
  }

  w.key("muscles");
  w.beginObject();
  std::size_t slot = 0;
  const std::size_t nslots = res.slots.size();
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const Muscle& mu = model.muscles[m];
    w.key(mu.id);
    w.beginObject();
    for (Quantity q : req.outputs) {
      w.key(quantityName(q));
      if (q == Quantity::MomentArms || q == Quantity::MomentVectors) {
        w.beginObject();
        for (; slot < nslots && res.slots[slot].muscle == m && res.slots[slot].quantity == q; ++slot) {
          const int c = res.slots[slot].component;
          const auto uc = static_cast<std::size_t>(c);
          w.key(q == Quantity::MomentArms ? kCoordIds[uc] : (c < 5 ? kMomentVectorKeys[uc] : kSubtalarMomentKey));
          const double* v = res.series(slot);
          w.series(n, [v](std::size_t i) { return v[i]; });
        }
        w.endObject();
      } else if (q == Quantity::State) {
        const double* v = res.series(slot++);
        w.series(n, [v](std::size_t i) { return toString(static_cast<FiberState>(static_cast<int>(v[i]))); });
      } else {
        const double* v = res.series(slot++);
        w.series(n, [v](std::size_t i) { return v[i]; });
      }
    }
    w.endObject();
    // Warnings of the muscle-state stage, per muscle with the frames concerned.
    if (req.endpoint != Endpoint::Geometry && !res.flags.empty()) {
      Warning strain{"tendon_strain_high", "tendon strain at or above " +
                                               std::to_string(static_cast<int>(std::lround(100 * model.mt.tendon_strain_warning))) +
                                               " % (StatMusc's limit)", &mu.id, {}, true};
      Warning velocity{"fiber_velocity_above_max", "fiber shortening velocity at or above V^max = 10 L_o^M/s: dynamic force set to 0", &mu.id, {}, true};
      Warning unconverged{"equilibrium_not_converged", "fiber-tendon equilibrium residual above 1e-9 F_o^M: values are the solver's last iterate", &mu.id, {}, true};
      Warning stretched{"overstretched", "musculotendon longer than L_s^T + 1.6 L_o^M cos(alpha_0): passive force only (the thesis would report zero)", &mu.id, {}, true};
      const std::uint8_t* fl = res.flags.data() + m * n;
      for (std::size_t i = 0; i < n; ++i) {
        if (fl[i] & kFlagStrain) strain.frames.push_back(i);
        if (fl[i] & kFlagVelocity) velocity.frames.push_back(i);
        if (fl[i] & kFlagUnconverged) unconverged.frames.push_back(i);
        if (fl[i] & kFlagOverstretched) stretched.frames.push_back(i);
      }
      for (Warning* x : {&strain, &velocity, &unconverged, &stretched})
        if (!x->frames.empty()) warnings.push_back(std::move(*x));
    }
  }
  w.endObject();

  w.key("frames");
  w.beginObject();
  if (req.endpoint == Endpoint::Forces && n > 0) {
    const auto& fs = res.summary;
    w.key("status");
    w.series(n, [&](std::size_t i) { return toString(fs[i].status); });
    w.key("objective");
    w.series(n, [&](std::size_t i) { return fs[i].objective; });
    w.key("iterations");
    w.series(n, [&](std::size_t i) { return static_cast<std::size_t>(fs[i].iterations); });
    w.key("max_activation");
    w.series(n, [&](std::size_t i) { return fs[i].max_activation; });
    const auto perRow = [&](const char* key, std::array<double, kNumTorqueCoords> FrameSummary::*member) {
      w.key(key);
      w.beginObject();
      for (int r = 0; r < res.rows; ++r) {
        const auto ur = static_cast<std::size_t>(r);
        w.key(kCoordIds[static_cast<std::size_t>(res.row_coord[ur])]);
        w.series(n, [&](std::size_t i) { return (fs[i].*member)[ur]; });
      }
      w.endObject();
    };
    perRow("residuals", &FrameSummary::residual_Nm);
    if (req.options.reserves.enabled) perRow("reserve_torques", &FrameSummary::reserve_torque_Nm);
    std::vector<std::size_t> infeasible, other, reserved;
    for (std::size_t i = 0; i < n; ++i) {
      const FrameStatus s = fs[i].status;
      if (s == FrameStatus::Infeasible) infeasible.push_back(i);
      else if (s != FrameStatus::Optimal) other.push_back(i);
      if (req.options.reserves.enabled)
        for (int r = 0; r < res.rows; ++r)
          if (std::abs(fs[i].reserve_torque_Nm[static_cast<std::size_t>(r)]) > 1e-3) {
            reserved.push_back(i);
            break;
          }
    }
    if (!infeasible.empty())
      warnings.push_back({"infeasible_frames", std::to_string(infeasible.size()) +
                                                   " frame(s) cannot meet their torques with muscle forces within 0 <= F <= F^dyn: "
                                                   "forces achieve the nearest achievable torque, residuals give the shortfall",
                          nullptr, infeasible, true});
    if (!other.empty())
      warnings.push_back({"unsolved_frames", std::to_string(other.size()) + " frame(s) did not reach optimality (see frames.status)", nullptr, other, true});
    if (!reserved.empty())
      warnings.push_back({"reserves_used", std::to_string(reserved.size()) + " frame(s) use more than 1e-3 N m of reserve torque (see frames.reserve_torques)", nullptr, reserved, true});
  }
  w.endObject();
  if (req.endpoint != Endpoint::Forces && req.options_given)
    warnings.push_back({"options_ignored", "options only affect /forces", nullptr, {}, false});
  w.key("warnings");
  w.beginArray();
  for (const Warning& x : warnings) {
    w.beginObject();
    w.key("code");
    w.value(x.code);
    w.key("message");
    w.value(x.message);
    if (x.muscle) { w.key("muscle"); w.value(*x.muscle); }
    if (x.hasFrames) {
      w.key("frames");
      w.beginArray();
      for (std::size_t f : x.frames) {
        w.value(f);
      }
      w.endArray();
    }
    w.endObject();
  }
  w.endArray();
  w.endObject();
  w.finish();
}

std::string encodeResponse(const Model& model, const Request& request, const ComputeResult& result) {
  std::string out;
  out.reserve(256 + result.frames * (result.slots.size() + 30) * 20);
  writeResponse(model, request, result, [&out](std::string_view piece) {
    out += piece;
    return true;
  });
  return out;
}

std::string encodeProblem(const Problem& p) {
  ordered_json j;
  j["type"] = "about:blank";
  j["title"] = p.title;
  j["status"] = p.status;
  if (!p.detail.empty()) j["detail"] = p.detail;
  ordered_json errs = ordered_json::array();
  for (const auto& e : p.errors) errs.push_back({{"pointer", e.pointer}, {"message", e.message}});
  j["errors"] = errs;
  // Messages may quote the request (a path, a key): never let a stray byte turn a 4xx into a 500.
  return j.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

std::string encodeModel(const Model& m) {
  ordered_json j;
  j["name"] = m.name;
  j["description"] = m.description;
  ordered_json coords = ordered_json::array();
  for (const auto& c : m.coordinates) coords.push_back({{"id", c.id}, {"range_rad", {c.min_rad, c.max_rad}}});
  j["coordinates"] = coords;
  j["torque_coordinates"] = coordKeys(kNumTorqueCoords);
  ordered_json ms = ordered_json::array();
  for (const auto& mu : m.muscles) {
    ordered_json x;
    x["number"] = mu.number;
    x["id"] = mu.id;
    x["name"] = mu.name;
    x["max_isometric_force_N"] = mu.params.max_isometric_force_N;
    x["optimal_fiber_length_m"] = mu.params.optimal_fiber_length_m;
    x["pennation_angle_rad"] = mu.params.pennation_angle_rad;
    x["tendon_slack_length_m"] = mu.params.tendon_slack_length_m;
    std::vector<std::string> crossed;
    for (int c = 0; c < kNumCoords; ++c)
      if (mu.crosses[static_cast<std::size_t>(c)]) crossed.emplace_back(kCoordIds[static_cast<std::size_t>(c)]);
    x["coordinates"] = crossed;
    x["path_points"] = mu.path.size();
    ms.push_back(x);
  }
  j["muscles"] = ms;
  return j.dump();
}

std::string encodeHealth(const Model& m, std::size_t threads, std::string_view status) {
  ordered_json j;
  j["status"] = status;
  j["model"] = m.name;
  j["muscles"] = m.muscles.size();
  j["threads"] = threads;
  return j.dump();
}

}  // namespace lemmm::server
