// The body's one parse under limits, and the refusals of bodies that do not parse, each pointing at the
// place to blame.
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <set>
#include <unordered_set>

#include "request_json.hpp"

namespace lemmm::service::decoding {

std::string escapePointerToken(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string childPointer(std::string_view parent, std::string_view key) {
  std::string p(parent);
  p.push_back('/');
  p.append(escapePointerToken(key));
  return p;
}

void refuse(ProblemKind kind, ItemCode code, std::string detail, std::string pointer, std::string message) {
  throw RequestError(makeProblem(kind, std::move(detail), {ProblemItem{code, std::move(pointer), std::move(message)}}));
}

std::string typeName(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string keyList(int ncoords) {
  std::string s;
  for (int i = 0; i < ncoords; ++i) s += (s.empty() ? "" : ", ") + std::string(kCoordIds[i]);
  return s;
}

namespace {

constexpr int kMaxDepth = 32;  // a trial nests 4 deep; deeper bodies are refused before they cost anything

// The body as the parser sees it in the refusal pass: every number beyond the range of double (a valid JSON
// number token whose strtod is infinite, nlohmann's out_of_range.406) reads as 0 followed by blanks, so
// that the parse goes on past it and every byte keeps its offset (the parser's messages quote lines and
// columns). Strings are passed through untouched.
class OverflowFilter {
 public:
  explicit OverflowFilter(std::string_view text) : s_(text) {}
  [[nodiscard]] bool atEnd() const noexcept { return i_ >= s_.size(); }
  // The character at the read position, worked out when the parser reads it (not before: a replaced
  // number is counted only once the parser has reached it, so that the next number it reports is that one).
  char current() {
    if (!loaded_) {
      load();
      loaded_ = true;
    }
    return cur_;
  }
  void advance() {
    if (!loaded_) load();  // every position passes through load(), in order (the string state depends on it)
    ++i_;
    loaded_ = false;
  }
  // Numbers that were replaced and not yet claimed (the next number the parser reports is one).
  bool claimOverflow() {
    if (pending_ == 0) return false;
    --pending_;
    return true;
  }

  // The input iterator the parser reads through.
  class Iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = char;
    explicit Iterator(OverflowFilter* f) : f_(f) {}
    char operator*() const { return f_->current(); }  // NOLINT: the filter is the iterator's state
    Iterator& operator++() {
      f_->advance();
      return *this;
    }
    // Only "not at the end" is ever asked.
    bool operator==(const Iterator&) const { return f_->atEnd(); }
    bool operator!=(const Iterator& o) const { return !(*this == o); }

   private:
    OverflowFilter* f_;
  };

 private:
  static bool numberChar(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E'; }
  // -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
  static bool jsonNumber(std::string_view t) {
    std::size_t k = 0;
    const auto digits = [&] {
      const std::size_t start = k;
      while (k < t.size() && t[k] >= '0' && t[k] <= '9') ++k;
      return k > start;
    };
    if (k < t.size() && t[k] == '-') ++k;
    if (k < t.size() && t[k] == '0')
      ++k;
    else if (!digits())
      return false;
    if (k < t.size() && t[k] == '.' && (++k, !digits())) return false;
    if (k < t.size() && (t[k] == 'e' || t[k] == 'E')) {
      ++k;
      if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
      if (!digits()) return false;
    }
    return k == t.size();
  }
  void load() {
    if (atEnd()) return;
    const char c = s_[i_];
    cur_ = c;
    if (i_ < blankUntil_) {
      cur_ = ' ';
    } else if (inString_) {
      if (escape_)
        escape_ = false;
      else if (c == '\\')
        escape_ = true;
      else if (c == '"')
        inString_ = false;
    } else if (c == '"') {
      inString_ = true;
    } else if (i_ >= tokenEnd_ && (c == '-' || (c >= '0' && c <= '9'))) {
      std::size_t j = i_;
      while (j < s_.size() && numberChar(s_[j])) ++j;
      tokenEnd_ = j;
      const std::string token(s_.substr(i_, j - i_));
      if (jsonNumber(token) && !std::isfinite(std::strtod(token.c_str(), nullptr))) {
        cur_ = '0';
        blankUntil_ = j;
        ++pending_;
      }
    }
  }
  std::string_view s_;
  std::size_t i_ = 0;
  bool loaded_ = false;
  char cur_ = 0;
  bool inString_ = false, escape_ = false;
  std::size_t blankUntil_ = 0;  // positions below it read as blanks (the rest of a replaced number)
  std::size_t tokenEnd_ = 0;    // end of the number token being read
  std::size_t pending_ = 0;
};

// The refusal pass over a body that the fast parse refused (or found a duplicate key or deep nesting in):
// one parse through an OverflowFilter, tracking the JSON pointer of the value being read, so that every
// refusal points at its place: each number beyond double range and each repeated key (422, in body
// order), where the syntax breaks (400) and where the nesting passes kMaxDepth (400).
class PointerTracker : public nlohmann::json_sax<json> {
 public:
  explicit PointerTracker(OverflowFilter& filter) : filter_(filter) {}
  std::string message;    // of the parse error
  bool overflow = false;  // the parse error is a number beyond double range that the filter did not replace
  bool tooDeep = false;
  std::string tooDeepAt;  // pointer where nesting exceeds kMaxDepth
  ProblemList problems;   // overflows and duplicate keys

  [[nodiscard]] std::string pointer() const {
    std::string p;
    for (const auto& f : stack_) {
      if (f.array ? f.count == 0 : !f.hasKey) break;
      p.push_back('/');
      p.append(f.array ? std::to_string(f.count - 1) : escapePointerToken(f.key));
    }
    return p;
  }

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return number(); }
  bool number_unsigned(number_unsigned_t) override { return number(); }
  bool number_float(number_float_t, const string_t&) override { return number(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool key(string_t& k) override {
    Frame& f = stack_.back();
    f.key = k;
    f.hasKey = true;
    if (!f.keys.insert(k).second) problems.add(ItemCode::DuplicateKey, pointer(), "duplicate key: this key appears earlier in the same object");
    return true;
  }
  bool end_object() override {
    stack_.pop_back();
    return true;
  }
  bool end_array() override {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& ex) override {
    overflow = ex.id == 406;
    message = ex.what();
    value();  // the failing value was not reported: count it, so that the pointer names it
    return false;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t count = 0;  // elements seen so far (arrays)
    std::string key;        // current key (objects)
    bool hasKey = false;
    std::set<std::string> keys;
  };
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().count;
    return true;
  }
  bool number() {
    value();
    if (filter_.claimOverflow()) problems.add(ItemCode::Overflow, pointer(), "must be a finite number (overflows double precision)");
    return true;
  }
  bool open(bool array) {
    value();
    if (stack_.size() >= static_cast<std::size_t>(kMaxDepth)) {
      tooDeep = true;
      tooDeepAt = pointer();
      return false;
    }
    stack_.push_back({array, 0, {}, false, {}});
    return true;
  }
  OverflowFilter& filter_;
  std::vector<Frame> stack_;
};

struct TooDeep {};
struct TooManyValues {};

// A body that the fast parse refused, found a repeated key in or nested too deeply: one refusal pass, then
// 400 for nesting or syntax (the first place the parser cannot go past), else 422 listing every number
// beyond double range and every repeated key (at most kMaxReportedErrors, all counted).
[[noreturn]] void refuseWithPointers(std::string_view body, const std::string& firstError) {
  OverflowFilter filter(body);
  PointerTracker tracker(filter);
  const bool parsed = json::sax_parse(OverflowFilter::Iterator(&filter), OverflowFilter::Iterator(&filter), &tracker);
  if (tracker.tooDeep)
    refuse(ProblemKind::JsonTooDeep, ItemCode::TooDeep,
           "The request body nests arrays or objects more than " + std::to_string(kMaxDepth) + " deep; a trial nests at most 4 deep.",
           tracker.tooDeepAt, "nesting deeper than " + std::to_string(kMaxDepth) + " levels starts here");
  if (!parsed)
    refuse(ProblemKind::MalformedJson, ItemCode::Syntax,
           std::string("The request body is not valid JSON: ") + (tracker.overflow || tracker.message.empty() ? firstError : tracker.message),
           tracker.pointer(), "not valid JSON here: " + tracker.message);
  const ProblemList& p = tracker.problems;
  std::size_t overflows = 0;
  for (const ProblemItem& item : p.items()) overflows += item.code == ItemCode::Overflow;
  std::string detail = overflows == 0 ? "The request body repeats a key in an object; which value was meant is ambiguous (RFC 8259 section 4)."
                       : overflows == p.items().size()
                           ? std::to_string(p.count()) + " number(s) in the body beyond the range of double precision"
                           : std::to_string(p.count()) + " problems in the body: numbers beyond the range of double precision and repeated keys";
  if (p.count() > p.items().size()) detail += " (the first " + std::to_string(p.items().size()) + " are listed)";
  throw RequestError(makeProblem(ProblemKind::InvalidTrial, std::move(detail), p.items()));
}

}  // namespace

// The one fast parse of a body. Duplicate keys would silently lose a value (nlohmann keeps the last): they
// are refused (422), found cheaply during the parse; deep nesting is refused (400) before it can cost stack
// or time. The document is also held to a budget of values, what a trial of limits.max_frames frames can
// hold, so that a body of many tiny values cannot make the parsed document ten times its size. A body the
// fast parse refuses gets one refusal pass (refuseWithPointers), however many problems it has.
json parseDocument(std::string_view body, const RequestLimits& limits) {
  bool duplicateKey = false;
  std::vector<std::unordered_set<std::string>> objectKeys;
  const std::size_t valueBudget = limits.max_frames * (2 * kNumCoords + kNumTorqueCoords + 1) + 4096;
  std::size_t values = 0;
  const auto count = [&] {
    if (++values > valueBudget) throw TooManyValues{};
  };
  const json::parser_callback_t guard = [&](int depth, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start:
        if (depth >= kMaxDepth) throw TooDeep{};
        count();
        objectKeys.emplace_back();
        break;
      case json::parse_event_t::array_start:
        if (depth >= kMaxDepth) throw TooDeep{};
        count();
        break;
      case json::parse_event_t::value: count(); break;
      case json::parse_event_t::key:
        if (!objectKeys.back().insert(parsed.get_ref<const std::string&>()).second) duplicateKey = true;
        break;
      case json::parse_event_t::object_end: objectKeys.pop_back(); break;
      default: break;
    }
    return true;
  };
  json doc;
  try {
    doc = json::parse(body.begin(), body.end(), guard);
  } catch (const TooDeep&) {
    refuseWithPointers(body, "");
  } catch (const TooManyValues&) {
    refuse(ProblemKind::TooManyValues, ItemCode::TooManyValues,
           "The request body holds more than " + std::to_string(valueBudget) + " JSON values, more than a trial of " +
               std::to_string(limits.max_frames) + " frames (--max-frames) can hold. Split the trial into shorter pieces.",
           "", "more than " + std::to_string(valueBudget) + " values");
  } catch (const json::exception& e) {
    refuseWithPointers(body, e.what());
  }
  if (duplicateKey) refuseWithPointers(body, "");
  // nlohmann's lexer takes a NUL byte for the end of the input: a body that parsed but holds one had
  // bytes after it silently dropped. (A NUL inside a string or between tokens is a parse error above,
  // with its pointer; JSON text never holds a raw NUL.)
  if (const auto nul = body.find('\0'); nul != std::string_view::npos)
    refuse(ProblemKind::MalformedJson, ItemCode::Syntax,
           "The request body holds a NUL byte at offset " + std::to_string(nul) + "; JSON text cannot contain one.", "",
           "not valid JSON: NUL byte at offset " + std::to_string(nul));
  if (const auto t = doc.is_object() ? doc.find("time") : doc.end();
      doc.is_object() && t != doc.end() && t->is_array() && t->size() > limits.max_frames)
    refuse(ProblemKind::TooManyFrames, ItemCode::TooManyFrames,
           "The trial has " + std::to_string(t->size()) + " frames; this server computes at most " + std::to_string(limits.max_frames) +
               " per request (--max-frames). Split the trial into shorter pieces.",
           "/time", "has " + std::to_string(t->size()) + " frames, above the limit of " + std::to_string(limits.max_frames));
  return doc;
}

}  // namespace lemmm::service::decoding
