#pragma once
// Content negotiation of the compute endpoints (docs/api.md, "Tables"): JSON (the default), or one quantity
// as a table (lemmm/service/tables.hpp).
#include <optional>
#include <string_view>

#include "lemmm/service/tables.hpp"

namespace lemmm::server {

using namespace lemmm::service;  // the server speaks HTTP for the service's types

inline constexpr const char* kCsvType = "text/csv; charset=utf-8";
inline constexpr const char* kStorageType = "text/x-opensim-storage; charset=utf-8";

struct Negotiated {
  ResponseFormat format = ResponseFormat::Json;
  std::optional<TableChoice> table;  // CSV and Storage
};

// From the Accept header (media ranges with q-values; absent: JSON) and the query parameters format
// (json, csv, sto: it wins over Accept), quantity, coordinate and component (parseTableChoice).
// Throws RequestError: 406 when no format the server writes is acceptable, 422 for a bad parameter.
Negotiated negotiate(Endpoint endpoint, std::string_view accept, std::string_view format, std::string_view quantity, std::string_view coordinate,
                     std::string_view component);

}  // namespace lemmm::server
