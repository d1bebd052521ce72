// A request's outputs and options (docs/api.md): which quantities the response carries, and the
// static optimization's criterion, solver and reserves.
#include <cmath>
#include <limits>
#include <set>

#include "request_json.hpp"

namespace lemmm::service::decoding {
namespace {

void outputs(const json& doc_, Request& r_, Errors& err_) {
  const Stage stage = endpointStage(r_.endpoint);
  const auto o = doc_.find("outputs");
  if (o == doc_.end()) {
    if (r_.endpoint == Endpoint::Forces)
      r_.outputs = {Quantity::DynamicForce, Quantity::Force, Quantity::Activation};
    else
      for (int q = 0; q < kNumQuantities; ++q)
        if (quantityStage(static_cast<Quantity>(q)) <= stage) r_.outputs.push_back(static_cast<Quantity>(q));
    return;
  }
  if (!o->is_array()) {
    err_.add(ItemCode::WrongType, "/outputs", "must be an array of quantity names");
    return;
  }
  std::set<Quantity> chosen;
  for (std::size_t i = 0; i < o->size(); ++i) {
    const std::string ptr = "/outputs/" + std::to_string(i);
    const json& v = (*o)[i];
    const auto q = v.is_string() ? quantityFromName(v.get<std::string>()) : std::nullopt;
    if (!q) {
      std::string shown = v.dump(-1, ' ', false, json::error_handler_t::replace);
      if (shown.size() > 64) shown = shown.substr(0, 60) + " ...";
      err_.add(v.is_string() ? ItemCode::InvalidValue : ItemCode::WrongType, ptr, "unknown quantity " + shown);
    } else if (quantityStage(*q) > stage) {
      std::string message(1, '"');  // (built piecewise: GCC 12 misreads "..." + std::string as overlapping)
      message.append(quantityName(*q)).append("\" is not computed by ").append(endpointPath(r_.endpoint));
      err_.add(ItemCode::NotComputed, ptr, message);
    } else {
      chosen.insert(*q);
    }
  }
  r_.outputs.assign(chosen.begin(), chosen.end());
}

void criterion(const json& v, const std::string& ptr, Request& r_, Errors& err_) {
  if (!v.is_object()) {
    err_.add(ItemCode::WrongType, ptr, "must be an object like {\"type\": \"activation\", \"exponent\": 2}");
    return;
  }
  Criterion& c = r_.options.criterion;
  bool exponentGiven = false;
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string cp = childPointer(ptr, it.key());
    if (it.key() == "type") {
      const std::string t = it.value().is_string() ? it.value().get<std::string>() : "";
      if (t == "activation")
        c.type = CriterionType::Activation;
      else if (t == "stress")
        c.type = CriterionType::Stress;
      else if (t == "minmax")
        c.type = CriterionType::MinMax;
      else
        err_.add(it.value().is_string() ? ItemCode::InvalidValue : ItemCode::WrongType, cp,
                 "must be one of \"activation\" (sum (F/F^dyn)^p, the thesis' Eq. 4.39), \"stress\" (sum (F/F_o^M)^p) or \"minmax\" (minimise the "
                 "largest F/F^dyn)");
    } else if (it.key() == "exponent") {
      exponentGiven = true;
      constexpr RequestBound b = bounds::kCriterionExponent;
      const std::string range = "from " + boundText(b.min) + " to " + boundText(b.max);
      if (!it.value().is_number() || !std::isfinite(it.value().get<double>())) {
        err_.add(it.value().is_number() ? ItemCode::Overflow : ItemCode::WrongType, cp, "must be a number " + range);
        continue;
      }
      const double p = it.value().get<double>();
      if (!b.contains(p))
        err_.add(ItemCode::OutOfRange, cp, "must be " + range + " (got " + it.value().dump() + ")");
      else
        c.exponent = p;
    } else {
      err_.add(ItemCode::UnknownKey, cp, "unknown key; criterion takes \"type\" and \"exponent\"");
    }
  }
  if (exponentGiven && c.type == CriterionType::MinMax) err_.add(ItemCode::Conflict, ptr + "/exponent", "does not apply to the \"minmax\" criterion");
}

void reserves(const json& v, const std::string& ptr, Request& r_, Errors& err_) {
  ReserveOptions& res = r_.options.reserves;
  if (v.is_boolean()) {
    res.enabled = v.get<bool>();
    return;
  }
  if (!v.is_object()) {
    err_.add(ItemCode::WrongType, ptr, "must be true, false or an object {\"optimal_torque_Nm\": 1.0}");
    return;
  }
  res.enabled = true;
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string cp = childPointer(ptr, it.key());
    if (it.key() == "optimal_torque_Nm") {
      const double t = it.value().is_number() ? it.value().get<double>() : -1.0;
      constexpr RequestBound b = bounds::kReserveOptimalTorque_Nm;
      if (!(std::isfinite(t) && b.contains(t)))
        err_.add(it.value().is_number() ? ItemCode::OutOfRange : ItemCode::WrongType, cp,
                 "must be a number from " + boundText(b.min) + " to " + boundText(b.max) + " (N m)");
      else
        res.optimal_torque_Nm = t;
    } else if (it.key() == "enabled") {
      if (!it.value().is_boolean())
        err_.add(ItemCode::WrongType, cp, "must be true or false");
      else
        res.enabled = it.value().get<bool>();
    } else {
      err_.add(ItemCode::UnknownKey, cp, "unknown key; reserves take \"enabled\" and \"optimal_torque_Nm\"");
    }
  }
}

// The code of a problem checkGaitEvents (the core) found: too few heel strikes, events out of order, or
// toe-offs that do not fit between the heel strikes.
ItemCode gaitEventCode(const GaitEventProblem& p) {
  switch (p.kind) {
    case GaitEventProblem::Kind::TooFew: return ItemCode::Missing;
    case GaitEventProblem::Kind::NotFinite: return ItemCode::WrongType;
    case GaitEventProblem::Kind::NotIncreasing: return ItemCode::NotIncreasing;
    case GaitEventProblem::Kind::Conflict: break;
  }
  return ItemCode::Conflict;
}

}  // namespace

void decodeOptions(const json& o, Request& r_, Errors& err_) {
  if (!o.is_object()) {
    err_.add(ItemCode::WrongType, "/options", "must be an object");
    return;
  }
  r_.options_given = !o.empty();
  for (auto it = o.begin(); it != o.end(); ++it) {
    const std::string ptr = childPointer("/options", it.key());
    if (it.key() == "criterion") {
      criterion(it.value(), ptr, r_, err_);
    } else if (it.key() == "solver") {
      const std::string s = it.value().is_string() ? it.value().get<std::string>() : "";
      if (s == "dual_newton")
        r_.options.solver = SolverKind::DualNewton;
      else if (s == "ipopt")
        r_.options.solver = SolverKind::Ipopt;
      else
        err_.add(it.value().is_string() ? ItemCode::InvalidValue : ItemCode::WrongType, ptr,
                 "must be \"dual_newton\" (default) or \"ipopt\" (reference)");
    } else if (it.key() == "reserves") {
      reserves(it.value(), ptr, r_, err_);
    } else {
      err_.add(ItemCode::UnknownKey, ptr, "unknown option; /forces takes \"criterion\", \"solver\" and \"reserves\"");
    }
  }
}

void decodeOutputs(const json& doc, Request& r, Errors& err) { outputs(doc, r, err); }

void decodeRequestKeys(const json& doc, Request& r, TrialDraft& draft, Errors& err) {
  decodeOutputs(doc.is_object() ? doc : json::object(), r, err);
  if (!doc.is_object()) return;
  if (const auto o = doc.find("options"); o != doc.end()) decodeOptions(*o, r, err);
  if (const auto e = doc.find("events"); e != doc.end()) decodeEvents(*e, draft, err);
  if (const auto s = doc.find("subject"); s != doc.end()) decodeSubject(*s, r, err);
}

void moveSides(TrialDraft& draft, Request& r) {
  for (Side s : kSides)
    if (draft.present[index(s)]) r.sides.push_back(SideRequest{s, std::move(draft.trials[index(s)]), std::move(draft.events[index(s)]), nullptr});
  r.suffixed = draft.suffixed;
}

void checkSolverAllowed(const Request& r, const RequestLimits& limits, Errors& err) {
  if (r.endpoint == Endpoint::Forces && r.options.solver == SolverKind::Ipopt && !limits.allow_ipopt)
    err.add(ItemCode::SolverNotAllowed, "/options/solver",
            "this server does not run the ipopt solver (lemmm-server --solvers); use \"dual_newton\", the default");
}

// Gait events (s): heel_strike and toe_off, unsuffixed for the right leg or with OpenSim's _r/_l suffix.
void decodeEvents(const json& e, TrialDraft& draft, Errors& err) {
  if (!e.is_object()) {
    err.add(ItemCode::WrongType, "/events", "must be an object like {\"heel_strike\": [0.386, 1.373], \"toe_off\": [0.0]} (seconds)");
    return;
  }
  std::array<GaitEvents, 2> events;
  std::array<bool, 2> given{};
  std::array<std::array<std::string, 2>, 2> keyOf;  // [side][0 heel strike, 1 toe off]: the key used, for pointers
  for (auto it = e.begin(); it != e.end(); ++it) {
    const std::string ptr = childPointer("/events", it.key());
    // One suffix at most: heel_strike_l_r is an unknown key, not a left heel strike.
    const SideSplit split = splitSideSuffix(it.key());
    const std::string_view key = split.name;
    const Side side = split.side.value_or(Side::Right);
    const int which = key == "heel_strike" ? 0 : (key == "toe_off" ? 1 : -1);
    if (which < 0) {
      err.add(ItemCode::UnknownKey, ptr, "unknown key; events are heel_strike and toe_off (s), optionally with OpenSim's _r or _l suffix");
      continue;
    }
    if (!draft.present[index(side)]) {
      err.add(ItemCode::Conflict, ptr, std::string("the request has no ") + (side == Side::Right ? "right" : "left") + "-leg coordinates or torques");
      continue;
    }
    if (!it.value().is_array()) {
      err.add(ItemCode::WrongType, ptr, "must be an array of times in seconds");
      continue;
    }
    std::vector<double>& out = which == 0 ? events[index(side)].heel_strike_s : events[index(side)].toe_off_s;
    for (std::size_t i = 0; i < it.value().size(); ++i) {
      const json& v = it.value()[i];
      if (!v.is_number() || !std::isfinite(v.get<double>())) {
        err.add(v.is_number() ? ItemCode::Overflow : ItemCode::NotANumber, ptr + "/" + std::to_string(i), "must be a finite time in seconds");
        out.push_back(std::numeric_limits<double>::quiet_NaN());
      } else {
        out.push_back(v.get<double>());
      }
    }
    given[index(side)] = true;
    keyOf[index(side)][which] = it.key();
  }
  for (Side s : kSides) {
    if (!given[index(s)]) continue;
    const auto& keys = keyOf[index(s)];
    if (keys[0].empty()) {
      err.add(ItemCode::Missing, childPointer("/events", std::string("heel_strike") + (draft.suffixed ? std::string(sideSuffix(s)) : "")),
              "missing: the gait cycle needs at least two heel strikes");
      continue;
    }
    for (const GaitEventProblem& p : checkGaitEvents(events[index(s)])) {
      if (p.kind == GaitEventProblem::Kind::NotFinite) continue;  // reported above
      const std::string& key = p.list == "heel_strike" ? keys[0] : keys[1];
      const std::string ptr = childPointer("/events", key);
      err.add(gaitEventCode(p), p.index ? childPointer(ptr, std::to_string(*p.index)) : ptr, p.message);
    }
    draft.events[index(s)] = std::move(events[index(s)]);
  }
}

void decodeSubject(const json& v, Request& r, Errors& err) {
  const std::string ptr = "/subject";
  if (!v.is_object()) {
    err.add(ItemCode::WrongType, ptr, "must be an object with one of scale_set (an OpenSim ScaleSet file's text), scale_factors or height_m");
    return;
  }
  Subject s;
  int forms = 0;
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string cp = childPointer(ptr, it.key());
    const json& x = it.value();
    if (it.key() == "scale_set") {
      ++forms;
      if (!x.is_string())
        err.add(ItemCode::WrongType, cp, "must be the text of an OpenSim ScaleSet file");
      else
        readScaleSet(x.get<std::string>(), cp, "", s, err);
    } else if (it.key() == "scale_factors") {
      ++forms;
      s.form = "scale_factors";
      if (!x.is_object()) {
        err.add(ItemCode::WrongType, cp, "must map segments to [sx, sy, sz], e.g. {\"femur_r\": [1.05, 1.1, 1.05]}");
        continue;
      }
      for (auto f = x.begin(); f != x.end(); ++f) {
        const std::string fp = childPointer(cp, f.key());
        if (!f.value().is_array() || f.value().size() != 3 || !f.value()[0].is_number() || !f.value()[1].is_number() || !f.value()[2].is_number()) {
          err.add(ItemCode::WrongType, fp, "must be [sx, sy, sz], three numbers");
          continue;
        }
        setSegmentFactors(s, f.key(), Vec3(f.value()[0].get<double>(), f.value()[1].get<double>(), f.value()[2].get<double>()), fp, err);
      }
    } else if (it.key() == "height_m") {
      ++forms;
      s.form = "height_m";
      const double h = x.is_number() ? x.get<double>() : -1.0;
      constexpr RequestBound b = bounds::kSubjectHeight_m, fb = bounds::kScaleFactor;
      if (!(std::isfinite(h) && b.contains(h))) {
        err.add(x.is_number() ? ItemCode::OutOfRange : ItemCode::WrongType, cp,
                "must be a height in m from " + boundText(b.min) + " to " + boundText(b.max) + " (a uniform factor height / " +
                    boundText(kNominalHeight_m) + " m within [" + boundText(fb.min) + ", " + boundText(fb.max) + "])");
        continue;
      }
      s.height_m = h;
      for (Side side : kSides) s.scales[index(side)] = SegmentScales::uniform(h / kNominalHeight_m);
    } else if (it.key() == "mass_kg") {
      const double m = x.is_number() ? x.get<double>() : -1.0;
      constexpr RequestBound b = bounds::kSubjectMass_kg;
      if (!(std::isfinite(m) && b.contains(m)))
        err.add(x.is_number() ? ItemCode::OutOfRange : ItemCode::WrongType, cp,
                "must be a mass in kg, above " + boundText(b.min) + " and at most " + boundText(b.max));
      else
        s.mass_kg = m;
    } else if (it.key() == "strength") {
      const std::string t = x.is_string() ? x.get<std::string>() : "";
      if (t != "none" && t != "mass")
        err.add(x.is_string() ? ItemCode::InvalidValue : ItemCode::WrongType, cp,
                "must be \"none\" (maximum isometric forces unchanged, OpenSim's default) or \"mass\" (times (mass / 75.16 kg)^(2/3))");
      else
        s.strength = t;
    } else {
      err.add(ItemCode::UnknownKey, cp, "unknown key; a subject takes one of scale_set, scale_factors, height_m, and mass_kg, strength");
    }
  }
  if (forms != 1) err.add(forms == 0 ? ItemCode::Missing : ItemCode::Conflict, ptr, "give exactly one of scale_set, scale_factors and height_m");
  if (s.strength == "mass" && !s.mass_kg) err.add(ItemCode::Missing, childPointer(ptr, "mass_kg"), "missing: strength \"mass\" needs mass_kg");
  finishSubject(s);
  r.subject = std::move(s);
}

void decodeSubjectText(std::string_view text, const std::string& pointer, Request& r, Errors& err) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '<') {
    Subject s;
    readScaleSet(text, pointer, pointer.substr(1), s, err);
    finishSubject(s);
    r.subject = std::move(s);
    return;
  }
  const json doc = parseDocument(text, RequestLimits{});
  decodeSubject(doc, r, err);
}

}  // namespace lemmm::service::decoding
