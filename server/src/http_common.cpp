// What the pre-routing handler and the routes share: problem answers, closing after a response, the
// bearer token, and reading a body under the size, time and memory limits.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>

#include "http_context.hpp"
#include "lemmm/service/response_writer.hpp"
#include "routes.hpp"

namespace lemmm::server {

RequestScope& requestScope() {
  thread_local RequestScope scope;
  return scope;
}

void sendProblem(httplib::Response& res, const Problem& p) {
  res.status = p.status;
  Problem sent = p;
  sent.instance = requestScope().id;  // the request id: the same as X-Request-Id and the log line's
  res.set_content(encodeProblem(sent), kProblemJson);
}

void sendProblem(httplib::Response& res, ProblemKind kind, std::string detail) { sendProblem(res, makeProblem(kind, std::move(detail))); }

void refuseMethod(const httplib::Request& req, httplib::Response& res) {
  if (const Route* r = findRoute(req.path)) {
    res.set_header("Allow", std::string(r->allow()));
    sendProblem(res, ProblemKind::MethodNotAllowed, req.method + " is not supported on " + req.path);
  } else {
    sendProblem(res, ProblemKind::NotFound, req.method + " " + req.path + ": no such resource (see GET /openapi.yaml)");
  }
}

// Sends the response already in res.body, then closes the connection: cpp-httplib 0.11 keeps a connection
// alive whatever the handler says, and closes it only when a content provider fails. Used when the
// request's body was not (completely) read, so that its remaining bytes can never be taken for a request:
// after the response, a lingering close lets a client still sending finish and read it (http_linger.cpp).
void closeAfterResponse(httplib::Response& res, const LingerLimits* linger) {
  if (res.body.empty() || res.content_length_ > 0 || res.is_chunked_content_provider_) return;
  auto body = std::make_shared<std::string>(std::move(res.body));
  res.body.clear();
  const std::string type = res.get_header_value("Content-Type");
  res.headers.erase("Content-Type");
  res.set_header("Connection", "close");
  const Connection connection = requestScope().connection;
  const std::optional<LingerLimits> limits = linger ? std::optional<LingerLimits>(*linger) : std::nullopt;
  res.set_content_provider(body->size(), type, [body, connection, limits](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
    if (sink.write(body->data() + offset, length) && limits)
      requestScope().lingered_bytes = lingerAndDiscard(findConnectionSocket(connection), *limits).bytes;
    return false;  // "failed": the connection is closed once the (complete) response is out
  });
}

namespace {

bool constantTimeEquals(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const auto y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff = static_cast<unsigned char>(diff | (x ^ y));
  }
  return diff == 0;
}

}  // namespace

void finishResponse(const HttpContext& ctx, httplib::Response& res) {
  // A drain closes kept-alive connections after their current request: nothing unread, nothing to linger on.
  if (requestScope().close) {
    const LingerLimits linger{.idle = std::chrono::seconds(ctx.cfg.read_timeout_s)};
    closeAfterResponse(res, &linger);
  } else if (ctx.metrics.draining()) {
    closeAfterResponse(res, nullptr);
  }
}

bool isAuthorized(const HttpContext& ctx, const httplib::Request& req) {
  if (ctx.cfg.auth_token.empty()) return true;
  const std::string h = req.get_header_value("Authorization");
  if (h.size() < 7 || strncasecmp(h.c_str(), "Bearer ", 7) != 0) return false;
  return constantTimeEquals(std::string_view(h).substr(7), ctx.cfg.auth_token);
}

void refuseUnauthorized(httplib::Response& res, bool token_sent) {
  res.set_header("WWW-Authenticate", token_sent ? "Bearer realm=\"lemmm\", error=\"invalid_token\"" : "Bearer realm=\"lemmm\"");
  sendProblem(res, ProblemKind::Unauthorized,
              token_sent ? "the bearer token is not valid for this server"
                         : "this server requires \"Authorization: Bearer <token>\" on every route but the probes and the web app");
}

bool isJsonContentType(const std::string& ct) {
  // "application/json" with optional parameters (charset).
  const std::string base = ct.substr(0, ct.find(';'));
  std::string trimmed;
  for (char c : base)
    if (c != ' ' && c != '\t') trimmed += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return trimmed == "application/json";
}

bool declaresBody(const httplib::Request& req) {
  if (req.has_header("Transfer-Encoding")) return true;
  const std::string cl = req.get_header_value("Content-Length");
  return !cl.empty() && cl != "0";
}

bool BodyBudget::take(std::uint64_t n) {
  std::uint64_t cur = used_.load();
  do {
    if (cur + n > cap_) return false;
  } while (!used_.compare_exchange_weak(cur, cur + n));
  held_ += n;
  return true;
}

BodyRead readBody(const httplib::Request& req, const httplib::ContentReader& reader, std::size_t limit, Clock::time_point deadline, BodyBudget* keep,
                  std::vector<RequestPart>* parts) {
  BodyRead r;
  const std::string declared = req.get_header_value("Content-Length");
  if (!declared.empty() && std::strtoull(declared.c_str(), nullptr, 10) > limit) {
    r.too_large = true;  // cpp-httplib refuses to read it; the connection is closed after the answer
    return r;
  }
  if (keep && !declared.empty()) {
    const std::size_t n = std::strtoull(declared.c_str(), nullptr, 10);
    if (!keep->take(n)) {
      r.over_budget = true;
      return r;
    }
    if (!(parts && req.is_multipart_form_data())) r.body.reserve(n);
  }
  const bool chunked = declared.empty();
  const bool multipart = parts && req.is_multipart_form_data();
  r.multipart = multipart;
  std::size_t total = 0;
  // Bytes arrive for the body, or for the current part of a multipart body.
  const auto receive = [&](const char* data, std::size_t n) {
    if (Clock::now() > deadline) {
      r.late = true;
      return false;
    }
    total += n;
    if (total > limit) {
      // A chunked (or compressed) body over the limit: reading stops; the 413 is answered, and the
      // lingering close after it discards what the client still sends.
      std::string().swap(r.body);
      if (parts) parts->clear();
      r.too_large = true;
      return false;
    }
    if (keep) {
      if (chunked && !keep->take(n)) {
        std::string().swap(r.body);
        r.over_budget = true;
        return false;
      }
      if (!multipart)
        r.body.append(data, n);
      else if (!parts->empty() && !r.too_many_parts)
        parts->back().content.append(data, n);
    }
    return true;
  };
  if (multipart) {
    r.complete = reader(
        [&](const httplib::MultipartFormData& header) {
          if (parts->size() >= kMaxRequestParts)
            r.too_many_parts = true;
          else
            parts->push_back(RequestPart{header.name, header.filename, {}});
          return true;
        },
        receive);
  } else {
    r.complete = reader(receive);
  }
  requestScope().body_bytes = total;
  return r;
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}

}  // namespace lemmm::server
