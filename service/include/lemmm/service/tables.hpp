#pragma once
// One quantity of a computed request as a table (docs/api.md, "Tables"): CSV or an OpenSim Storage file,
// rows the frames' times, columns the muscles (ids, suffixed for two legs). The server negotiates the
// format (server/src/negotiate.cpp), the command line takes it from its flags; both choose the quantity
// with parseTableChoice.
#include <optional>
#include <string>
#include <string_view>

#include "lemmm/service/api.hpp"
#include "lemmm/service/provenance.hpp"

namespace lemmm::service {

enum class ResponseFormat : std::uint8_t { Json, Csv, Storage };

struct TableChoice {
  Quantity quantity = Quantity::Force;
  int component = 0;  // moment_arms: the coordinate; moment_vectors: the index into kMomentComponents
};

// The quantity of a table as its caller names it: quantity (default: force for /forces, mt_length for
// /geometry, static_force for /muscle-state), coordinate (moment_arms only) and component (moment_vectors
// only).
struct TableParameters {
  std::string_view quantity, coordinate, component;
};
// How the caller names a parameter in messages: `label` leads a message ("query parameter quantity",
// "--quantity"), `ask` asks for one ("?coordinate=", "--coordinate").
struct ParameterNames {
  std::string (*label)(std::string_view parameter);
  std::string (*ask)(std::string_view parameter);
};
// Throws RequestError: a 422 whose one item names the parameter (no pointer: it is not in the body).
TableChoice parseTableChoice(Endpoint endpoint, const TableParameters& parameters, const ParameterNames& names);
// Throws the same RequestError, about `parameter`.
[[noreturn]] void badTableParameter(const ParameterNames& names, std::string_view parameter, const std::string& message,
                                    ItemCode code = ItemCode::InvalidValue);

// The table of a computed request (whose outputs hold the chosen quantity). With `provenance`, a Storage
// table's header carries the meta block as lemmm_* key=value lines (readStorage keeps them in
// StorageTable::header); CSV has no place for it (the server sends it as X-Lemmm-Meta instead).
std::string encodeTable(const Model& model, const Request& request, const ComputeResult& result, ResponseFormat format, const TableChoice& table,
                        const Provenance* provenance = nullptr);

}  // namespace lemmm::service
