// libFuzzer target: readExternalLoads (lemmm_formats) on arbitrary bytes. Only FormatError may escape it
// (anything else, a crash, a hang or a sanitizer report is a finding); what it returns must keep the
// promises of external_loads.hpp.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "lemmm/formats/external_loads.hpp"
#include "lemmm/formats/format_error.hpp"

namespace {

using namespace lemmm::formats;

void check(bool ok) {
  if (!ok) std::abort();
}

bool oneWord(const std::string& s) { return s.find_first_of(" \t\r\n\v\f") == std::string::npos; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    const ExternalLoadsSpec s = readExternalLoads(xml, "external_loads");
    check(!s.forces.empty());
    for (const ExternalForceSpec& f : s.forces) {
      check(!f.applied_to_body.empty() && oneWord(f.applied_to_body));
      check(!f.force_identifier.empty() || !f.torque_identifier.empty());
      check(oneWord(f.force_identifier) && oneWord(f.point_identifier) && oneWord(f.torque_identifier));
      check(!f.force_expressed_in_body.empty() && !f.point_expressed_in_body.empty());
      check(f.line >= 1);
    }
  } catch (const FormatError& e) {
    check(e.part() == "external_loads" && std::string_view(e.what()).starts_with("external_loads: "));
  }
  return 0;
}
