// Content negotiation of the compute endpoints (docs/api.md, "Tables"): the Accept header and ?format=
// choose JSON, CSV or Storage; the table's quantity is the service's parseTableChoice of the query.
#include "negotiate.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace lemmm::server {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The query parameters as messages name them: a 422's item points at the whole request (a pointer reaches
// into the body only) and names the parameter.
std::string queryLabel(std::string_view p) { return "query parameter " + std::string(p); }
std::string queryAsk(std::string_view p) { return "?" + std::string(p) + "="; }
constexpr ParameterNames kQueryNames{queryLabel, queryAsk};

[[noreturn]] void badParameter(std::string_view name, const std::string& message, ItemCode code = ItemCode::InvalidValue) {
  badTableParameter(kQueryNames, name, message, code);
}

// The best format an Accept header allows: the highest q; among equal q, JSON before CSV before Storage.
std::optional<ResponseFormat> fromAccept(std::string_view accept) {
  struct Offer {
    ResponseFormat format;
    const char* type;
    const char* group;
  };
  static constexpr Offer kOffers[] = {{ResponseFormat::Json, "application/json", "application/*"},
                                      {ResponseFormat::Csv, "text/csv", "text/*"},
                                      {ResponseFormat::Storage, "text/x-opensim-storage", "text/*"}};
  std::optional<ResponseFormat> best;
  double bestQ = 0.0;
  std::size_t pos = 0;
  while (pos <= accept.size()) {
    const std::size_t comma = std::min(accept.find(',', pos), accept.size());
    const std::string_view range = accept.substr(pos, comma - pos);
    pos = comma + 1;
    const std::size_t semi = range.find(';');
    const std::string type = lower(trim(range.substr(0, semi)));
    double q = 1.0;
    if (semi != std::string_view::npos) {
      const std::string params = lower(range.substr(semi + 1));
      if (const auto at = params.find("q="); at != std::string::npos) q = std::atof(params.c_str() + at + 2);
    }
    for (const Offer& o : kOffers)
      if ((type == o.type || type == o.group || type == "*/*") && q > bestQ) {
        best = o.format;
        bestQ = q;
      }
  }
  return best;
}

}  // namespace

Negotiated negotiate(Endpoint endpoint, std::string_view accept, std::string_view format, std::string_view quantity, std::string_view coordinate,
                     std::string_view component) {
  Negotiated n;
  if (!format.empty()) {
    if (format == "json")
      n.format = ResponseFormat::Json;
    else if (format == "csv")
      n.format = ResponseFormat::Csv;
    else if (format == "sto")
      n.format = ResponseFormat::Storage;
    else
      badParameter("format", "must be json, csv or sto");
  } else if (!trim(accept).empty()) {
    const auto f = fromAccept(accept);
    if (!f)
      throw RequestError(makeProblem(ProblemKind::NotAcceptable,
                                     "the compute endpoints answer application/json, text/csv or text/x-opensim-storage; the "
                                     "request's Accept (\"" +
                                         std::string(accept) + "\") allows none of them"));
    n.format = *f;
  }
  if (n.format == ResponseFormat::Json) {
    if (!quantity.empty() || !coordinate.empty() || !component.empty())
      badParameter(!quantity.empty() ? "quantity" : (!coordinate.empty() ? "coordinate" : "component"),
                   "applies to the table formats only (Accept: text/csv or text/x-opensim-storage, or ?format=csv|sto)", ItemCode::Conflict);
    return n;
  }
  n.table = parseTableChoice(endpoint, {quantity, coordinate, component}, kQueryNames);
  return n;
}

}  // namespace lemmm::server
