// A request body into a Request: the one parse (json_document.cpp), then the trial's validation, block by
// block, collecting every problem before answering; outputs, options and events are request_options.cpp's.
#include "lemmm/service/request_decoder.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "lemmm/service/trial_checks.hpp"
#include "lemmm/units.hpp"
#include "request_json.hpp"

namespace lemmm::service {
namespace {

using namespace decoding;

// A series key: a coordinate id, unsuffixed (the right leg) or with OpenSim's _r/_l suffix.
struct SeriesKey {
  int coord = -1;
  std::optional<Side> side;  // none: unsuffixed
};
SeriesKey parseSeriesKey(std::string_view key, int ncoords) {
  if (const auto c = coordIndex(key); c && *c < ncoords) return {*c, std::nullopt};
  if (const SideSplit k = splitSideSuffix(key); k.side)
    if (const auto c = coordIndex(k.name); c && *c < ncoords) return {*c, k.side};
  return {};
}

// The trial's validation, block by block, into one Request.
class Decoder {
 public:
  Decoder(const Model& model, Endpoint endpoint, const json& doc, const RequestLimits& limits) : model_(model), doc_(doc), limits_(limits) {
    r_.endpoint = endpoint;
  }

  Request run() {
    if (!doc_.is_object()) {
      err_.add(ItemCode::WrongType, "", "the body must be a JSON object (a trial), got " + typeName(doc_));
      err_.raise();
    }
    topLevelKeys();
    units();
    footAngles();
    time();
    readBlock("coordinates", kNumCoords, angleScale_, &Trial::coordinates_rad, "coordinate", draft_.coordinate_given);
    readBlock("speeds", kNumCoords, angleScale_, &Trial::speeds_rad_s, "coordinate", draft_.speed_given);
    readBlock("torques", kNumTorqueCoords, 1.0, &Trial::torques_Nm, "torque coordinate", draft_.torque_given);
    sides();
    checkTrial(model_, draft_, JsonSeriesNames{draft_.suffixed}, err_);
    decodeRequestKeys(doc_, r_, draft_, err_);
    checkSolverAllowed(r_, limits_, err_);
    if (r_.endpoint == Endpoint::Forces) torquesPresent();
    if (err_.any()) err_.raise();
    moveSides(draft_, r_);
    return std::move(r_);
  }

 private:
  // A numeric series: an array of finite numbers, one per time entry if time is known. Invalid values keep
  // their place (as NaN) so that later checks point at the right index. Returns false if unusable.
  bool readSeries(const json& v, const std::string& ptr, bool lengthKnown, double scale, std::vector<double>& out) {
    if (!v.is_array()) {
      err_.add(ItemCode::WrongType, ptr, "must be an array of numbers, got " + typeName(v));
      return false;
    }
    bool ok = true;
    if (lengthKnown && v.size() != draft_.frames) {
      err_.add(ItemCode::LengthMismatch, ptr,
               "has " + std::to_string(v.size()) + " values but time has " + std::to_string(draft_.frames) +
                   " (every series needs one value per time entry)");
      ok = false;
    }
    out.clear();
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const json& x = v[i];
      const bool number = x.is_number();
      const std::string what = !number ? "must be a number, got " + typeName(x) : !std::isfinite(x.get<double>()) ? "must be a finite number" : "";
      if (!what.empty()) {
        err_.add(number ? ItemCode::Overflow : ItemCode::NotANumber, ptr + "/" + std::to_string(i), what);
        ok = false;
        out.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      out.push_back(x.get<double>() * scale);
    }
    return ok;
  }

  void topLevelKeys() {
    static const std::set<std::string> known = {"time",    "units",   "foot_angles", "coordinates", "speeds",
                                                "torques", "outputs", "options",     "events",      "subject"};
    for (auto it = doc_.begin(); it != doc_.end(); ++it)
      if (!known.count(it.key()))
        err_.add(ItemCode::UnknownKey, childPointer("", it.key()),
                 "unknown key; a trial has time, units, foot_angles, coordinates, speeds, torques, outputs, options, events, subject");
  }

  void units() {
    const auto u = doc_.find("units");
    if (u == doc_.end()) return;
    if (!u->is_object()) {
      err_.add(ItemCode::WrongType, "/units", "must be an object like {\"angle\": \"rad\"}");
      return;
    }
    for (auto it = u->begin(); it != u->end(); ++it) {
      const std::string ptr = childPointer("/units", it.key());
      if (it.key() != "angle") {
        err_.add(ItemCode::UnknownKey, ptr, "unknown key; units has only \"angle\" (torques are N m, time s)");
        continue;
      }
      const std::string a = it.value().is_string() ? it.value().get<std::string>() : "";
      if (a == "rad")
        angleScale_ = 1.0;
      else if (a == "deg") {
        angleScale_ = kRadPerDeg;
        draft_.degrees = true;
      } else
        err_.add(it.value().is_string() ? ItemCode::InvalidValue : ItemCode::WrongType, ptr, "must be \"rad\" or \"deg\"");
    }
  }

  void footAngles() {
    const auto f = doc_.find("foot_angles");
    if (f == doc_.end()) return;
    const std::string a = f->is_string() ? f->get<std::string>() : "";
    if (a == "joint")
      draft_.foot_angles = FootAngles::Joint;
    else if (a == "film")
      draft_.foot_angles = FootAngles::Film;
    else
      err_.add(f->is_string() ? ItemCode::InvalidValue : ItemCode::WrongType, "/foot_angles",
               "must be \"joint\" (theta6..theta8, the default) or \"film\" (film-plane angles, Eqs. 4.1-4.3)");
  }

  void time() {
    const auto t = doc_.find("time");
    if (t == doc_.end()) {
      err_.add(ItemCode::Missing, "/time", "missing: a trial needs \"time\", an array of strictly increasing times in seconds");
      return;
    }
    if (!readSeries(*t, "/time", false, 1.0, draft_.time_s)) return;
    draft_.frames = draft_.time_s.size();
    draft_.time_ok = true;
    if (draft_.frames == 0) {
      err_.add(ItemCode::Empty, "/time", "is empty: a trial needs at least one frame");
      draft_.time_ok = false;
    }
    const auto& ts = draft_.time_s;
    for (std::size_t i = 1; i < ts.size(); ++i)
      if (!(ts[i] > ts[i - 1])) {
        err_.add(ItemCode::NotIncreasing, "/time/" + std::to_string(i),
                 "time must be strictly increasing (" + std::to_string(ts[i]) + " s follows " + std::to_string(ts[i - 1]) + " s)");
        draft_.time_ok = false;
      }
  }

  template <std::size_t N>
  void readBlock(const char* key, int ncoords, double scale, std::array<std::vector<double>, N> Trial::*series, const char* what,
                 TrialDraft::Given& given) {
    const auto b = doc_.find(key);
    if (b == doc_.end()) return;
    const std::string ptr = std::string("/") + key;
    if (!b->is_object()) {
      err_.add(ItemCode::WrongType, ptr, std::string("must be an object keyed by ") + what);
      return;
    }
    for (auto it = b->begin(); it != b->end(); ++it) {
      const std::string cp = childPointer(ptr, it.key());
      const SeriesKey k = parseSeriesKey(it.key(), ncoords);
      if (k.coord < 0) {
        err_.add(ItemCode::UnknownKey, cp,
                 "unknown " + std::string(what) + "; expected one of " + keyList(ncoords) + " (optionally with OpenSim's _r or _l suffix)" +
                     (std::string(key) == "torques" && parseSeriesKey(it.key(), kNumCoords).coord == kMtpAngle
                          ? " (the static optimization constrains six coordinates, Section 4.3; the MTP carries no torque)"
                          : ""));
        continue;
      }
      if (k.side)
        anySuffixed_ = anySuffixed_ ? anySuffixed_ : std::optional<std::string>(cp);
      else
        anyUnsuffixed_ = anyUnsuffixed_ ? anyUnsuffixed_ : std::optional<std::string>(cp);
      const Side side = k.side.value_or(Side::Right);
      draft_.present[index(side)] = true;
      given[index(side)][k.coord] = true;
      readSeries(it.value(), cp, draft_.time_ok, scale, (draft_.trials[index(side)].*series)[k.coord]);
    }
  }

  // Which sides the request has, and one naming convention for all of its keys.
  void sides() {
    if (anySuffixed_ && anyUnsuffixed_)
      err_.add(ItemCode::Conflict, *anySuffixed_,
               "mixes OpenSim's _r/_l names with unsuffixed ones (such as " + anyUnsuffixed_->substr(anyUnsuffixed_->rfind('/') + 1) +
                   ", the right leg): use one naming for every coordinate and torque");
    draft_.suffixed = anySuffixed_.has_value() && !anyUnsuffixed_;
    if (!draft_.present[0] && !draft_.present[1]) draft_.present[0] = true;  // no series at all: the right leg, all zero
    for (Trial& t : draft_.trials) {
      t.time_s = draft_.time_s;
      t.foot_angles = draft_.foot_angles;
    }
  }

  // Torques are what /forces needs.
  void torquesPresent() {
    const auto t = doc_.find("torques");
    if (t == doc_.end())
      err_.add(ItemCode::Missing, "/torques", "missing: /forces needs joint torques (N m) for at least one of " + keyList(kNumTorqueCoords));
    else if (t->is_object() && t->empty())
      err_.add(ItemCode::Empty, "/torques", "is empty: give the torque (N m) of at least one of " + keyList(kNumTorqueCoords));
  }

  const Model& model_;
  const json& doc_;
  const RequestLimits& limits_;
  Request r_;
  Errors err_;
  TrialDraft draft_;
  double angleScale_ = 1.0;
  std::optional<std::string> anySuffixed_, anyUnsuffixed_;  // the first such key's pointer
};

}  // namespace

ModelQuery decodeModelQuery(std::string_view body) {
  const json doc = parseDocument(body, RequestLimits{});
  Errors err;
  Request r;
  ModelQuery q;
  if (!doc.is_object()) {
    err.add(ItemCode::WrongType, "", "the body must be an object {\"subject\": {...}, \"side\": \"r\"}");
    err.raise();
  }
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() == "subject") {
      decodeSubject(it.value(), r, err);
    } else if (it.key() == "side") {
      const std::string s = it.value().is_string() ? it.value().get<std::string>() : "";
      if (s == "r" || s == "l")
        q.side = s == "r" ? Side::Right : Side::Left;
      else
        err.add(it.value().is_string() ? ItemCode::InvalidValue : ItemCode::WrongType, "/side", "must be \"r\" or \"l\"");
    } else {
      err.add(ItemCode::UnknownKey, childPointer("", it.key()), "unknown key; POST /model takes subject and side");
    }
  }
  if (!doc.contains("subject")) err.add(ItemCode::Missing, "/subject", "missing: POST /model derives the model of a subject");
  if (err.any()) err.raise();
  q.subject = std::move(*r.subject);
  return q;
}

Request decodeRequest(const Model& model, Endpoint endpoint, std::string_view body, const RequestLimits& limits) {
  const json doc = parseDocument(body, limits);
  return Decoder(model, endpoint, doc, limits).run();
}

}  // namespace lemmm::service
