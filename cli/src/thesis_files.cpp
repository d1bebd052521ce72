#include "thesis_files.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "file_output.hpp"
#include "lemmm/formats/thesis.hpp"

namespace lemmm::cli {
namespace {

using service::ComputeResult;
using service::Quantity;
using service::SideResult;

// The slot of (muscle, quantity, component) in the result, or -1 when the muscle has no such series.
long findSlot(const ComputeResult& res, std::size_t muscle, Quantity q, int component) {
  for (std::size_t s = 0; s < res.slots.size(); ++s) {
    const service::SeriesSlot& slot = res.slots[s];
    if (slot.muscle == muscle && slot.quantity == q && (q != Quantity::MomentVectors || slot.component == component)) return static_cast<long>(s);
  }
  return -1;
}

int componentIndex(std::string_view key) {
  const auto it = std::find_if(kMomentComponents.begin(), kMomentComponents.end(), [&](const MomentComponent& m) { return m.key == key; });
  if (it == kMomentComponents.end()) throw std::logic_error("kThesisOutputSeries names an unknown moment component");
  return static_cast<int>(it - kMomentComponents.begin());
}

// theta.csv: theta1..theta8, the coordinates as computed (joint convention) and the patella angle.
std::string thetaFile(const service::Request& req, const ComputeResult& res) {
  std::vector<std::string> ids;
  std::vector<std::pair<const SideResult*, int>> columns;  // coordinate index, -1: the patella angle
  for (const SideResult& side : res.sides)
    for (std::string_view c : formats::kThesisThetaColumns) {
      ids.push_back(sideKeyed(c, side.side, req.suffixed));
      const auto index = coordIndex(c);
      columns.emplace_back(&side, index ? *index : -1);
    }
  return formats::writeThesisOutputCsv(req.trial().time_s, ids, [&](std::size_t col, std::size_t f) {
    const auto& [side, c] = columns[col];
    return c < 0 ? side->patella_rad[f] : side->prepared.frames[f].q_rad[static_cast<std::size_t>(c)];
  });
}

std::string muscleFile(const Model& model, const service::Request& req, const ComputeResult& res, const formats::ThesisOutputSeries& file,
                       Quantity q) {
  const int component = file.component.empty() ? 0 : componentIndex(file.component);
  std::vector<std::string> ids;
  std::vector<std::pair<const SideResult*, long>> columns;  // slot -1: the muscle has no such series (0, as the tables)
  for (const SideResult& side : res.sides)
    for (int number = file.first_muscle; number <= file.last_muscle; ++number) {
      const auto m = static_cast<std::size_t>(number - 1);
      ids.push_back(sideKeyed(model.muscles.at(m).id, side.side, req.suffixed));
      columns.emplace_back(&side, findSlot(res, m, q, component));
    }
  return formats::writeThesisOutputCsv(req.trial().time_s, ids, [&](std::size_t col, std::size_t f) {
    const auto& [side, slot] = columns[col];
    return slot < 0 ? 0.0 : res.series(*side, static_cast<std::size_t>(slot))[f];
  });
}

}  // namespace

std::vector<Quantity> thesisQuantities(service::Endpoint endpoint) {
  std::set<Quantity> qs;
  for (const formats::ThesisOutputSeries& s : formats::kThesisOutputSeries)
    if (const auto q = service::quantityFromName(s.quantity); q && service::quantityStage(*q) <= service::endpointStage(endpoint)) qs.insert(*q);
  return {qs.begin(), qs.end()};
}

void writeThesisFiles(const Model& model, const service::Request& req, const ComputeResult& res, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const formats::ThesisOutputSeries& s : formats::kThesisOutputSeries) {
    std::string text;
    if (s.quantity == "coordinates") {
      text = thetaFile(req, res);
    } else {
      const auto q = service::quantityFromName(s.quantity);
      if (!q) throw std::logic_error("kThesisOutputSeries names an unknown quantity");
      if (std::find(req.outputs.begin(), req.outputs.end(), *q) == req.outputs.end()) continue;  // not computed by this command
      text = muscleFile(model, req, res, s, *q);
    }
    OutputFile out(dir / (std::string(s.file) + ".csv"));
    out.write(text);
    out.commit();
  }
}

}  // namespace lemmm::cli
