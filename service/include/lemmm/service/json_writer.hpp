#pragma once
// The server's JSON output layer (no parser, no DOM): string escaping, shortest round-trip numbers and a
// streaming writer. Responses, problem documents, the model description and the log lines all go through
// it. (Reading JSON is request_decoder.cpp's job.)
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lemmm::service {

// A JSON string literal of `s`, with bytes that are not valid UTF-8 replaced by U+FFFD.
std::string jsonString(std::string_view s);
// The shortest text that reads back as exactly v (std::to_chars), with the exponent written without
// padding ("1e-9", not "1e-09"): for numbers quoted in prose. JSON output uses JsonWriter::value.
std::string formatNumber(double v);
// JSON text (as jsonString writes it: valid UTF-8) with every non-ASCII character written as a \uXXXX
// escape (a surrogate pair above U+FFFF): the same value, safe in an HTTP header.
std::string asciiJson(std::string_view json);

// Receives output piece by piece (at most ~64 KiB each); returns false to abandon it (the client went
// away), which makes the writer throw ResponseAborted.
using ResponseSink = std::function<bool(std::string_view)>;
class ResponseAborted : public std::runtime_error {
 public:
  ResponseAborted() : std::runtime_error("the response could not be delivered") {}
};

// Writes JSON straight into a buffer, with the shortest round-trip formatting of each double
// (std::to_chars), handing it to the sink whenever it holds kFlushBytes: a response of tens of MB is
// never built whole.
class JsonWriter {
 public:
  static constexpr std::size_t kFlushBytes = 64 * 1024;
  explicit JsonWriter(const ResponseSink& sink);
  void beginObject() { open('{'); }
  void endObject() { close('}'); }
  void beginArray() { open('['); }
  void endArray() { close(']'); }
  void key(std::string_view k);
  void value(double v);  // non-finite values become null (compute() rejects them before they get here)
  void value(int v) { value(static_cast<double>(v)); }
  void value(std::size_t v) {
    sep();
    out_ += std::to_string(v);
  }
  void value(std::string_view s) {
    sep();
    out_ += jsonString(s);
  }
  void value(const char* s) { value(std::string_view(s)); }
  void value(bool b) {
    sep();
    out_ += b ? "true" : "false";
  }
  template <class F>
  void series(std::size_t n, F&& f) {
    beginArray();
    for (std::size_t i = 0; i < n; ++i) {
      value(f(i));
      if (out_.size() >= kFlushBytes) flush();
    }
    endArray();
  }
  // An array of the items of a range, each written by write(item); and an object likewise.
  template <class Range, class F>
  void arrayOf(const Range& items, F&& write) {
    beginArray();
    for (const auto& item : items) write(item);
    endArray();
  }
  template <class F>
  void object(F&& write) {
    beginObject();
    write();
    endObject();
  }
  // A "key": value member.
  template <class T>
  void member(std::string_view k, const T& v) {
    key(k);
    value(v);
  }
  void finish() { flush(); }

 private:
  void open(char bracket) {
    sep();
    out_ += bracket;
    first_ = true;
  }
  void close(char bracket) {
    out_ += bracket;
    first_ = false;
    maybeFlush();
  }
  void maybeFlush() {
    if (out_.size() >= kFlushBytes) flush();
  }
  void flush();
  void sep() {
    if (!first_) out_ += ',';
    first_ = false;
  }
  const ResponseSink& sink_;
  std::string out_;
  bool first_ = true;
};

// Runs write(JsonWriter&) and returns what it wrote, as one string.
std::string writeToString(const std::function<void(JsonWriter&)>& write, std::size_t reserve = 256);

}  // namespace lemmm::service
