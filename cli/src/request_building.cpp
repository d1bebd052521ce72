// The CLI's one file that speaks nlohmann-json: it only assembles the JSON the server's decoder reads
// (the options part, or a JSON trial's keys); every value is validated by that decoder.
#include "request_building.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lemmm/formats/thesis.hpp"
#include "lemmm/service/request_decoder.hpp"

namespace lemmm::cli {
namespace {

using json = nlohmann::json;

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

json settingValue(const OptionSetting& s) {
  switch (s.kind) {
    case OptionSetting::Kind::String: return s.text;
    case OptionSetting::Kind::Number: return s.numbers.front();
    case OptionSetting::Kind::Numbers: return s.numbers;
    case OptionSetting::Kind::Strings: return s.strings;
    case OptionSetting::Kind::Bool: return s.flag;
  }
  return nullptr;
}

// Sets the value at `pointer`, making objects on the way. `reserves` may be a boolean; setting one of its
// keys turns it into the object form, {"enabled": b, ...}, which means the same.
void setAt(json& doc, const std::string& pointer, json value) {
  json* node = &doc;
  std::size_t at = 1;
  for (;;) {
    if (!node->is_object()) *node = node->is_boolean() ? json{{"enabled", node->get<bool>()}} : json::object();
    const std::size_t slash = pointer.find('/', at);
    const std::string key = pointer.substr(at, slash == std::string::npos ? std::string::npos : slash - at);
    if (slash == std::string::npos) {
      (*node)[key] = std::move(value);
      return;
    }
    node = &(*node)[key];
    at = slash + 1;
  }
}

// Parses an object, or nothing (null) when the text is not JSON or repeats a key in an object: the
// server's decoder then refuses the original text with its own message and pointer.
json parseStrictly(const std::string& text) {
  std::vector<std::set<std::string>> keys;
  bool duplicate = false;
  json doc = json::parse(
      text,
      [&](int, json::parse_event_t event, json& parsed) {
        if (event == json::parse_event_t::object_start)
          keys.emplace_back();
        else if (event == json::parse_event_t::object_end && !keys.empty())
          keys.pop_back();
        else if (event == json::parse_event_t::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
          duplicate = true;
        return true;
      },
      false);
  if (duplicate || doc.is_discarded() || !doc.is_object()) return nullptr;
  return doc;
}

bool isXml(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text[first] == '<';
}

}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read " + path);
  return ss.str();
}

TrialOptions::TrialOptions(const CliConfig& c) : options_file_(c.options_file) {
  limits_.max_frames = formats::kMaxThesisRows;  // the readers' own limit: a batch tool has no request budget
  json overlay = json::object();
  try {
    if (!c.options_file.empty()) {
      options_ = readFile(c.options_file);
      if (!c.settings.empty()) {
        overlay = parseStrictly(options_);
        if (!overlay.is_object()) throw UsageError("--options " + c.options_file + ": not a JSON object without repeated keys");
      }
    }
    if (!c.subject.empty()) {
      const bool inlineJson = c.subject.find_first_not_of(" \t") != std::string::npos && c.subject[c.subject.find_first_not_of(" \t")] == '{';
      subject_ = inlineJson ? c.subject : readFile(c.subject);
      subject_origin_ = inlineJson ? "--subject" : "--subject " + c.subject;
    }
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const UsageError*>(&e)) throw;
    throw UsageError(e.what());
  }
  for (const OptionSetting& s : c.settings) {
    setAt(overlay, s.pointer, settingValue(s));
    origins_.emplace_back(s.pointer, s.origin);
  }
  if (!c.settings.empty()) options_ = overlay.dump();
}

std::vector<service::RequestPart> TrialOptions::extraParts() const {
  std::vector<service::RequestPart> parts;
  if (!options_.empty()) parts.push_back({"options", options_file_.empty() ? "flags" : fileName(options_file_), options_});
  if (!subject_.empty()) parts.push_back({"subject", subject_origin_, subject_});
  return parts;
}

std::string TrialOptions::originOf(const std::string& pointer) const {
  std::string origin;
  for (const auto& [p, flag] : origins_)  // the last flag that set this value or one inside it
    if (pointer.rfind(p, 0) == 0 || p.rfind(pointer + "/", 0) == 0) origin = flag;
  if (!origin.empty()) return origin;
  if (pointer.rfind("/subject", 0) == 0 && !subject_.empty()) return subject_origin_;
  return options_file_.empty() ? "options" : "--options " + options_file_;
}

void TrialOptions::prepare(service::Endpoint endpoint) {
  if (options_.empty() && subject_.empty()) return;
  try {
    decoded_ = service::decodeOptions(endpoint, extraParts(), limits_);
  } catch (const service::RequestError& e) {
    std::string message = "the request options are not valid:";
    for (const service::ProblemItem& item : e.problem().errors) {
      message += "\n  " + (item.part == "subject" ? subject_origin_ : originOf(item.pointer)) + ": ";
      message += item.pointer.empty() ? item.message : item.pointer + ": " + item.message;
    }
    if (e.problem().errors.empty()) message += " " + e.problem().detail;
    throw UsageError(message);
  }
}

std::string TrialOptions::mergeIntoBody(const std::string& body) const {
  json doc = parseStrictly(body);
  if (!doc.is_object()) return body;
  if (!options_.empty()) doc.merge_patch(json::parse(options_, nullptr, false));
  if (!subject_.empty()) doc["subject"] = isXml(subject_) ? json{{"scale_set", subject_}} : json::parse(subject_, nullptr, false);
  return doc.dump();
}

service::Request TrialOptions::decode(const Model& model, service::Endpoint endpoint, const TrialSource& t) const {
  if (!t.json.empty()) {
    const std::string body = readFile(t.json);
    return service::decodeRequest(model, endpoint, options_.empty() && subject_.empty() ? body : mergeIntoBody(body), limits_);
  }
  std::vector<service::RequestPart> parts;
  if (!t.thesis.empty()) {
    parts.push_back({"thesis", fileName(t.thesis), readFile(t.thesis)});
  } else {
    parts.push_back({"kinematics", fileName(t.kinematics), readFile(t.kinematics)});
    if (!t.kinetics.empty()) parts.push_back({"kinetics", fileName(t.kinetics), readFile(t.kinetics)});
  }
  if (decoded_) return service::decodeParts(model, endpoint, parts, limits_, &*decoded_);
  for (service::RequestPart& p : extraParts()) parts.push_back(std::move(p));  // not prepared: decoded with the trial
  return service::decodeParts(model, endpoint, parts, limits_);
}

}  // namespace lemmm::cli
