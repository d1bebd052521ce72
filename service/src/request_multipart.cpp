// A request of parts (multipart/form-data, or files given to the command line) into a Request: OpenSim
// Storage files or the thesis' input file read by lemmm_formats, then the checks every trial passes
// (trial_checks.cpp), and the options part decoded as a JSON body's keys.
#include <algorithm>
#include <map>
#include <set>

#include "lemmm/formats/storage.hpp"
#include "lemmm/formats/thesis.hpp"
#include "lemmm/formats/trial_assembly.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "request_json.hpp"

namespace lemmm::service {
namespace {

using namespace decoding;

ProblemItem fileProblem(const formats::FormatError& e) {
  std::string where;
  if (e.line()) where = "line " + std::to_string(e.line()) + (e.column() ? ", column " + std::to_string(e.column()) : "") + ": ";
  return ProblemItem{ItemCode::FileFormat, "/" + e.part(), where + e.message(), e.part(), e.line(), e.column()};
}

[[noreturn]] void refuseFile(const formats::FormatError& e) {
  ProblemList problems;
  problems.add(fileProblem(e));
  problems.raise();
}

// How a file trial names its series in problems: the part and the column of the file.
struct FileSeriesNames {
  bool suffixed = false;
  std::string operator()(SeriesBlock block, int coord, Side side) const {
    const std::string key = seriesKey(coord, side, suffixed);
    return block == SeriesBlock::Torques ? "/kinetics/" + key + "_moment" : "/kinematics/" + key;
  }
};
struct ThesisSeriesNames {
  std::string operator()(SeriesBlock block, int coord, Side) const {
    static constexpr const char* kBlocks[] = {"/thesis/coordinates/", "/thesis/speeds/", "/thesis/torques/"};
    return kBlocks[static_cast<int>(block)] + std::string(kCoordIds[coord]);
  }
};

void markGiven(TrialDraft& d, Side side) {
  const Trial& t = d.trials[index(side)];
  for (int c = 0; c < kNumCoords; ++c) {
    d.coordinate_given[index(side)][c] = !t.coordinates_rad[c].empty();
    d.speed_given[index(side)][c] = !t.speeds_rad_s[c].empty();
  }
  for (int c = 0; c < kNumTorqueCoords; ++c) d.torque_given[index(side)][c] = !t.torques_Nm[c].empty();
  d.present[index(side)] = true;
}

void finishDraft(TrialDraft& d, const RequestLimits& limits, const char* part) {
  d.frames = d.time_s.size();
  d.time_ok = d.frames > 0;  // the readers refuse times that do not increase
  if (d.frames > limits.max_frames)
    throw RequestError(
        makeProblem(ProblemKind::TooManyFrames,
                    "The trial has " + std::to_string(d.frames) + " frames; this server computes at most " + std::to_string(limits.max_frames) +
                        " per request (--max-frames). Split the trial into shorter pieces.",
                    {ProblemItem{ItemCode::TooManyFrames, std::string("/") + part, "has " + std::to_string(d.frames) + " rows", part, 0, 0}}));
  for (Trial& t : d.trials) {
    t.time_s = d.time_s;
    t.foot_angles = d.foot_angles;
  }
}

// The trial of the kinematics and kinetics parts.
TrialDraft draftFromStorage(const RequestPart& kinematics, const RequestPart* kinetics, const RequestLimits& limits,
                            std::vector<std::string>& ignored) {
  try {
    const formats::StorageTable ik = formats::readStorage(kinematics.content, "kinematics");
    std::optional<formats::StorageTable> id;
    if (kinetics) id = formats::readStorage(kinetics->content, "kinetics");
    const formats::AssembledTrial a = formats::assembleTrial(ik, id ? &*id : nullptr);
    TrialDraft d;
    d.time_s = a.time_s;
    d.suffixed = a.suffixed;
    for (Side s : kSides)
      if (a.sides[index(s)]) {
        d.trials[index(s)] = formats::toTrial(a, s);
        markGiven(d, s);
      }
    ignored = a.ignored_columns;
    finishDraft(d, limits, "kinematics");
    return d;
  } catch (const formats::FormatError& e) {
    refuseFile(e);
  }
}

TrialDraft draftFromThesis(const RequestPart& thesis, const RequestLimits& limits) {
  try {
    TrialDraft d;
    d.trials[0] = formats::readThesisInput(thesis.content);
    d.time_s = d.trials[0].time_s;
    d.foot_angles = d.trials[0].foot_angles;
    markGiven(d, Side::Right);
    finishDraft(d, limits, "thesis");
    return d;
  } catch (const formats::FormatError& e) {
    refuseFile(e);
  }
}

// The options part: a JSON object with the body's keys options, outputs, events and subject, parsed.
json parseOptionsPart(const RequestPart& part, const RequestLimits& limits, Errors& err) {
  json doc = parseDocument(part.content, limits);
  if (!doc.is_object()) {
    err.add(ItemCode::WrongType, "/options", "the options part must be a JSON object with the keys options, outputs, events and subject");
    return json::object();
  }
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (it.key() != "options" && it.key() != "outputs" && it.key() != "events" && it.key() != "subject")
      err.add(ItemCode::UnknownKey, childPointer("", it.key()), "unknown key of the options part; it takes options, outputs, events and subject");
  return doc;
}

const RequestPart* findPart(const std::vector<RequestPart>& parts, std::string_view name) {
  const auto it = std::find_if(parts.begin(), parts.end(), [&](const RequestPart& p) { return p.name == name; });
  return it == parts.end() ? nullptr : &*it;
}

}  // namespace

struct DecodedOptions::Impl {
  json doc;          // the options part, parsed (null: none); its events are checked against each trial
  Request settings;  // its outputs, options and subject (and the subject part's)
};

DecodedOptions::DecodedOptions() = default;
DecodedOptions::~DecodedOptions() = default;
DecodedOptions::DecodedOptions(DecodedOptions&&) noexcept = default;
DecodedOptions& DecodedOptions::operator=(DecodedOptions&&) noexcept = default;

DecodedOptions decodeOptions(Endpoint endpoint, const std::vector<RequestPart>& parts, const RequestLimits& limits) {
  Errors err;
  for (const RequestPart& p : parts)
    if (p.name != "options" && p.name != "subject")
      err.add(ItemCode::UnknownPart, "/" + p.name, "not an options part; decodeOptions takes the options and subject parts");
  auto impl = std::make_unique<DecodedOptions::Impl>();
  impl->settings.endpoint = endpoint;
  if (const RequestPart* o = findPart(parts, "options")) impl->doc = parseOptionsPart(*o, limits, err);
  // The events alone: both legs present, suffixed if any key is (each trial checks them against its legs).
  TrialDraft both;
  both.present = {true, true};
  if (impl->doc.is_object())
    if (const auto e = impl->doc.find("events"); e != impl->doc.end() && e->is_object())
      for (auto it = e->begin(); it != e->end(); ++it) both.suffixed = both.suffixed || splitSideSuffix(it.key()).side.has_value();
  decodeRequestKeys(impl->doc, impl->settings, both, err);
  checkSolverAllowed(impl->settings, limits, err);
  if (const RequestPart* s = findPart(parts, "subject")) decodeSubjectText(s->content, "/subject", impl->settings, err);
  if (err.any()) err.raise();
  DecodedOptions out;
  out.impl_ = std::move(impl);
  return out;
}

Request decodeParts(const Model& model, Endpoint endpoint, const std::vector<RequestPart>& parts, const RequestLimits& limits) {
  return decodeParts(model, endpoint, parts, limits, nullptr);
}

Request decodeParts(const Model& model, Endpoint endpoint, const std::vector<RequestPart>& parts, const RequestLimits& limits,
                    const DecodedOptions* pre) {
  static const std::set<std::string> known = {"kinematics", "kinetics", "options", "thesis", "subject"};
  Errors err;
  std::map<std::string, const RequestPart*> byName;
  if (parts.size() > kMaxRequestParts) {
    err.add(ItemCode::OutOfRange, "", "at most " + std::to_string(kMaxRequestParts) + " parts are accepted, got " + std::to_string(parts.size()));
    err.raise();
  }
  for (const RequestPart& p : parts) {
    if (pre && (p.name == "options" || p.name == "subject"))
      err.add(ItemCode::Conflict, "/" + p.name, "the options were decoded already (decodeOptions): give the trial's parts only");
    else if (!known.count(p.name))
      err.add(ItemCode::UnknownPart, "/" + p.name, "unknown part; a request takes kinematics, kinetics, options, thesis and subject");
    else if (!byName.emplace(p.name, &p).second)
      err.add(ItemCode::DuplicatePart, "/" + p.name, "this part is given twice");
  }
  const auto part = [&](const char* name) -> const RequestPart* {
    const auto it = byName.find(name);
    return it == byName.end() ? nullptr : it->second;
  };
  if (part("thesis") && (part("kinematics") || part("kinetics")))
    err.add(ItemCode::Conflict, "/thesis", "give either the thesis' input file or OpenSim's kinematics and kinetics files, not both");
  else if (!part("thesis") && !part("kinematics"))
    err.add(ItemCode::Missing, "/kinematics", "missing: a request of parts needs kinematics (an IK .mot file) or thesis (the thesis' input file)");
  else if (endpoint == Endpoint::Forces && part("kinematics") && !part("kinetics"))
    err.add(ItemCode::Missing, "/kinetics", "missing: /forces needs kinetics (an ID .sto file of <coordinate>_moment columns)");
  if (err.any()) err.raise();

  Request r;
  r.endpoint = endpoint;
  TrialDraft draft =
      part("thesis") ? draftFromThesis(*part("thesis"), limits) : draftFromStorage(*part("kinematics"), part("kinetics"), limits, r.ignored_columns);
  if (part("thesis"))
    checkTrial(model, draft, ThesisSeriesNames{}, err);
  else
    checkTrial(model, draft, FileSeriesNames{draft.suffixed}, err);
  if (pre) {
    r.outputs = pre->impl_->settings.outputs;
    r.options = pre->impl_->settings.options;
    r.options_given = pre->impl_->settings.options_given;
    r.subject = pre->impl_->settings.subject;
    if (const auto e = pre->impl_->doc.find("events"); pre->impl_->doc.is_object() && e != pre->impl_->doc.end()) decodeEvents(*e, draft, err);
  } else {
    const RequestPart* o = part("options");
    const json doc = o ? parseOptionsPart(*o, limits, err) : json();
    decodeRequestKeys(doc, r, draft, err);
    checkSolverAllowed(r, limits, err);
    if (const RequestPart* s = part("subject")) decodeSubjectText(s->content, "/subject", r, err);
  }
  if (endpoint == Endpoint::Forces) {
    bool any = false;
    for (Side s : kSides)
      for (bool g : draft.torque_given[index(s)]) any = any || g;
    if (!any) err.add(ItemCode::Missing, "/kinetics", "has no <coordinate>_moment column of the model's six torque coordinates");
  }
  if (err.any()) err.raise();
  moveSides(draft, r);
  return r;
}

}  // namespace lemmm::service
