#include "lemmm/errors.hpp"

#include <string_view>

namespace lemmm {

void failDemand(const char* condition, const char* why, const char* file, int line) { failDemand(condition, std::string(why), file, line); }

void failDemand(const char* condition, const std::string& why, const char* file, int line) {
  std::string_view name(file);  // the file's name only: the build's paths stay out of messages
  if (const auto slash = name.rfind('/'); slash != std::string_view::npos) name.remove_prefix(slash + 1);
  throw InternalError(why, std::string(name) + ":" + std::to_string(line) + " (" + condition + ")");
}

}  // namespace lemmm
