#include "lemmm/emg_channels.hpp"

#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>

#include "lemmm/errors.hpp"
#include "lemmm/model_io.hpp"

namespace lemmm {
namespace {

using ojson = nlohmann::ordered_json;

// The muscles of a normalised name: the table's entry, else a muscle id's own.
std::optional<std::vector<ChannelTarget>> lookup(const EmgChannelTable& table, const Model& model, const std::string& key) {
  if (key.empty()) return std::nullopt;
  for (const auto& [name, targets] : table.names)
    if (name == key) {
      std::vector<ChannelTarget> out;
      for (const auto& [id, w] : targets) out.push_back({static_cast<std::size_t>(*model.muscleIndex(id)), w});
      return out;
    }
  for (std::size_t m = 0; m < model.muscles.size(); ++m)
    if (normalizedChannelName(model.muscles[m].id) == key) return std::vector<ChannelTarget>{{m, 1.0}};
  return std::nullopt;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool separator(char c) { return c == ' ' || c == '_' || c == '-' || c == '.'; }

}  // namespace

std::string normalizedChannelName(std::string_view name) {
  std::string out;
  for (char c : name)
    if (!separator(c) && !std::isspace(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::shared_ptr<const EmgChannelTable> parseEmgChannelTable(std::string_view text, const Model& model) {
  ojson doc;
  try {
    doc = ojson::parse(text);
  } catch (const ojson::exception& e) {
    throw ModelError("", std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) throw ModelError("", "must be a JSON object");
  auto out = std::make_shared<EmgChannelTable>();
  if (doc.contains("source") && doc["source"].is_string()) out->source = doc["source"].get<std::string>();
  const auto names = doc.find("names");
  if (names == doc.end() || !names->is_object() || names->empty()) throw ModelError("/names", "must map channel names to {muscle id: weight}");
  for (auto it = names->begin(); it != names->end(); ++it) {
    const std::string ptr = "/names/" + it.key();
    if (normalizedChannelName(it.key()) != it.key()) throw ModelError(ptr, "a key must be lower case without spaces, '_', '-' or '.'");
    if (!it.value().is_object() || it.value().empty()) throw ModelError(ptr, "must map muscle ids to weights");
    std::vector<std::pair<std::string, double>> targets;
    double sum = 0.0;
    for (auto m = it.value().begin(); m != it.value().end(); ++m) {
      if (!model.muscleIndex(m.key())) throw ModelError(ptr + "/" + m.key(), "not a muscle id of the model");
      const double w = m.value().is_number() ? m.value().get<double>() : -1.0;
      if (!(w > 0.0 && w <= 1.0)) throw ModelError(ptr + "/" + m.key(), "a weight must be in (0, 1]");
      targets.emplace_back(m.key(), w);
      sum += w;
    }
    if (std::abs(sum - 1.0) > 1e-12) throw ModelError(ptr, "the weights must sum to 1");
    out->names.emplace_back(it.key(), std::move(targets));
  }
  return out;
}

std::shared_ptr<const EmgChannelTable> loadEmgChannelTable(const std::string& path, const Model& model) {
  return parseEmgChannelTable(readDataFile(path, "EMG channel names"), model);
}

std::string defaultEmgChannelTablePath() { return defaultDataDir() + "/emg/channel_names.json"; }

std::optional<ChannelMatch> matchChannel(const EmgChannelTable& table, const Model& model, std::string_view channel) {
  std::string name = lower(channel);
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) name.erase(0, 1);
  // The whole name first: a muscle id with its OpenSim suffix (soleus_r) is found by the suffix rule below,
  // but a name that merely starts with r or l (rf, lat_gas) must not lose its first letter.
  const auto sided = [&](std::string_view rest, Side side) -> std::optional<ChannelMatch> {
    if (auto t = lookup(table, model, normalizedChannelName(rest))) return ChannelMatch{std::move(*t), side};
    return std::nullopt;
  };
  // A suffix: "_r", " l", "-R", ".l".
  if (name.size() > 2 && separator(name[name.size() - 2]) && (name.back() == 'r' || name.back() == 'l'))
    if (auto m = sided(std::string_view(name).substr(0, name.size() - 2), name.back() == 'r' ? Side::Right : Side::Left)) return m;
  // A prefix word.
  for (const auto& [word, side] : {std::pair<std::string_view, Side>{"right", Side::Right}, {"left", Side::Left}})
    if (name.size() > word.size() && name.compare(0, word.size(), word) == 0)
      if (auto m = sided(std::string_view(name).substr(word.size()), side)) return m;
  if (auto t = lookup(table, model, normalizedChannelName(name))) return ChannelMatch{std::move(*t), std::nullopt};
  // A prefix letter: "r_ta", "lgm", "r ta".
  if (name.size() > 1 && (name[0] == 'r' || name[0] == 'l'))
    if (auto m = sided(std::string_view(name).substr(1), name[0] == 'r' ? Side::Right : Side::Left)) return m;
  return std::nullopt;
}

}  // namespace lemmm
