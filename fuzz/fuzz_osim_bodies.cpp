// libFuzzer target: readOsimBodies (lemmm_formats) on arbitrary bytes. Only FormatError may escape it
// (anything else, a crash, a hang or a sanitizer report is a finding); what it returns must keep the
// promises of osim_bodies.hpp.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>

#include "lemmm/formats/format_error.hpp"
#include "lemmm/formats/osim_bodies.hpp"

namespace {

using namespace lemmm::formats;

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<OsimBody> bodies = readOsimBodies(xml, "segments");
    check(!bodies.empty());
    std::set<std::string> names;
    for (const OsimBody& b : bodies) {
      check(!b.name.empty() && names.insert(b.name).second);
      check(std::isfinite(b.mass_kg) && b.mass_kg >= 0.0 && b.line >= 1);
      for (double c : b.mass_center_m) check(std::isfinite(c));
      for (double i : b.inertia_kg_m2) check(std::isfinite(i));
    }
  } catch (const FormatError& e) {
    check(e.part() == "segments" && std::string_view(e.what()).starts_with("segments: "));
  }
  return 0;
}
