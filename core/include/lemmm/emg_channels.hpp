#pragma once
// Which muscles an EMG channel records (DESIGN section 6c): the default table of names
// (data/emg/channel_names.json) and the reading of a lab's channel name: a side letter or word (R_TA, LGM,
// SOL_r, "Right Soleus") and a name or abbreviation, matched without case, spaces, '_', '-' or '.'. Every
// muscle id of the model maps to itself.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lemmm/model.hpp"
#include "lemmm/trial.hpp"

namespace lemmm {

struct ChannelTarget {
  std::size_t muscle = 0;  // index in the model
  double weight = 1.0;     // the channel's share of a group (a group's weights sum to 1)
};

struct EmgChannelTable {
  std::string source;
  // Normalised name (lower case, no separators) -> muscle ids with weights, in the file's order.
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> names;
};

// Reads and validates the table (JSON): every muscle id must be the model's, weights in (0, 1] summing to
// 1 per name. Throws ModelError naming the field.
std::shared_ptr<const EmgChannelTable> parseEmgChannelTable(std::string_view json_text, const Model& model);
std::shared_ptr<const EmgChannelTable> loadEmgChannelTable(const std::string& path, const Model& model);
std::string defaultEmgChannelTablePath();

// The name as the table keys it: lower case, without spaces, '_', '-' and '.'.
std::string normalizedChannelName(std::string_view name);

struct ChannelMatch {
  std::vector<ChannelTarget> muscles;
  std::optional<Side> side;  // from the name; none: the caller takes the trial's only side, or refuses
};

// The muscles of a channel name, or nothing when the name is not in the table (nor a muscle id). A side
// is read, in this order, from a suffix ("_r", " L", "-R"), a prefix word ("Right ", "left_") or a prefix
// letter ("R_TA", "LGM": only when the rest is a known name and the whole is not).
std::optional<ChannelMatch> matchChannel(const EmgChannelTable& table, const Model& model, std::string_view channel);

}  // namespace lemmm
