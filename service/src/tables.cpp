#include "lemmm/service/tables.hpp"

#include <algorithm>

#include "lemmm/formats/storage.hpp"

namespace lemmm::service {

void badTableParameter(const ParameterNames& names, std::string_view parameter, const std::string& message, ItemCode code) {
  ProblemList p;
  p.add(code, "", names.label(parameter) + ": " + message);
  p.raise();
}

TableChoice parseTableChoice(Endpoint endpoint, const TableParameters& in, const ParameterNames& names) {
  const auto bad = [&names](std::string_view parameter, const std::string& message, ItemCode code = ItemCode::InvalidValue) {
    badTableParameter(names, parameter, message, code);
  };
  TableChoice t;
  const std::string qname = !in.quantity.empty()           ? std::string(in.quantity)
                            : endpoint == Endpoint::Forces ? "force"
                                                           : (endpoint == Endpoint::Geometry ? "mt_length" : "static_force");
  const auto q = quantityFromName(qname);
  if (!q) bad("quantity", "unknown quantity \"" + qname + "\"");
  if (quantityStage(*q) > endpointStage(endpoint))
    bad("quantity", "\"" + qname + "\" is not computed by " + std::string(endpointPath(endpoint)), ItemCode::NotComputed);
  if (*q == Quantity::State) bad("quantity", "state is not a number series: ask for it as JSON");
  t.quantity = *q;
  if (*q == Quantity::MomentArms) {
    const auto c = coordIndex(in.coordinate);
    if (!c) bad("coordinate", "moment_arms needs " + names.ask("coordinate") + " one of the model's coordinates");
    t.component = *c;
  } else if (*q == Quantity::MomentVectors) {
    const auto it = std::find_if(kMomentComponents.begin(), kMomentComponents.end(), [&](const MomentComponent& m) { return m.key == in.component; });
    if (it == kMomentComponents.end())
      bad("component", "moment_vectors needs " + names.ask("component") + " hip_x, hip_y, hip_z, knee_z, ankle_z or subtalar_x");
    t.component = static_cast<int>(it - kMomentComponents.begin());
  } else if (!in.coordinate.empty() || !in.component.empty()) {
    bad(!in.coordinate.empty() ? "coordinate" : "component", "applies to moment_arms (coordinate) and moment_vectors (component) only",
        ItemCode::Conflict);
  }
  return t;
}

std::string encodeTable(const Model& model, const Request& req, const ComputeResult& res, ResponseFormat format, const TableChoice& t,
                        const Provenance* provenance) {
  formats::StorageTable table;
  table.name = "lemmm " + std::string(endpointPath(req.endpoint)).substr(1) + " " + std::string(quantityName(t.quantity));
  if (t.quantity == Quantity::MomentArms) table.name += " " + std::string(kCoordIds[t.component]);
  if (t.quantity == Quantity::MomentVectors) table.name += " " + std::string(kMomentComponents[t.component].key);
  table.notes.push_back("Units are S.I. units: " + std::string(quantityName(t.quantity)) + " in " + std::string(quantityUnit(t.quantity)) +
                        ", time in s. Columns are muscles; rows are frames.");
  if (provenance) table.header = metaHeaderLines(*provenance, req);
  table.columns.push_back("time");
  const std::size_t n = res.frames;
  std::vector<const double*> columns;  // null: the muscle has no such series (a moment arm it does not have is 0)
  for (const SideResult& side : res.sides)
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      table.columns.push_back(sideKeyed(model.muscles[m].id, side.side, req.suffixed));
      const double* series = nullptr;
      for (std::size_t s = 0; s < res.slots.size(); ++s)
        if (res.slots[s].muscle == m && res.slots[s].quantity == t.quantity &&
            (t.quantity != Quantity::MomentArms && t.quantity != Quantity::MomentVectors ? true : res.slots[s].component == t.component))
          series = res.series(side, s);
      columns.push_back(series);
    }
  table.rows = n;
  table.values.reserve(n * table.columns.size());
  const std::vector<double>& time = req.trial().time_s;
  for (std::size_t i = 0; i < n; ++i) {
    table.values.push_back(time[i]);
    for (const double* c : columns) table.values.push_back(c ? c[i] : 0.0);
  }
  return format == ResponseFormat::Csv ? formats::writeCsv(table) : formats::writeStorage(table);
}

}  // namespace lemmm::service
