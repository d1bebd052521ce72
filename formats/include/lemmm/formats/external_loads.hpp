#pragma once
// OpenSim ExternalLoads files (the .xml beside a ground-reaction .mot that says which columns act on which
// body; docs/formats.md, "OpenSim ExternalLoads files"): OpenSimDocument > ExternalLoads > objects >
// ExternalForce name=..., each with
//
//   <applied_to_body>calcn_r</applied_to_body>                  the body the force acts on (required)
//   <force_expressed_in_body>ground</force_expressed_in_body>   the frame of the force and torque (default ground)
//   <point_expressed_in_body>ground</point_expressed_in_body>   the frame of the point (default ground)
//   <force_identifier>ground_force_v</force_identifier>         the prefix of the force's three columns
//   <point_identifier>ground_force_p</point_identifier>         of the point's (empty: the body's origin)
//   <torque_identifier>ground_torque_</torque_identifier>       of the torque's
//   <data_source_name>Unassigned</data_source_name>             (kept, not used)
//   <isDisabled>false</isDisabled>                              OpenSim 3.x; 4.x writes <appliesForce>true</appliesForce>
//
// and ExternalLoads' own <datafile> (the .mot it was written for). The element names and defaults are
// those of OpenSim's ExternalForce and ExternalLoads classes (OpenSim API documentation, class
// ExternalForce: "force_expressed_in_body ... (default is ground)"); OpenSim finds an identifier's columns
// as those whose labels start with it (Storage::getColumnIndicesForIdentifier), x, y, z in file order.
// Only the file's syntax is read here: whether the bodies exist and the columns are in the data is the
// caller's to decide.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lemmm::formats {

struct ExternalForceSpec {
  std::string name;                     // the name attribute ("" if it has none)
  std::string applied_to_body;          // never empty
  std::string force_expressed_in_body;  // "ground" when the file gives none
  std::string point_expressed_in_body;  // "ground" when the file gives none
  std::string force_identifier;         // "" when the force applies no force (a torque only)
  std::string point_identifier;         // "" when no point is given (OpenSim applies the force at the body's origin)
  std::string torque_identifier;        // "" when it applies no torque
  std::string data_source_name;         // as written ("" if absent; OpenSim writes "Unassigned")
  bool applies = true;                  // false when <isDisabled>true</isDisabled> or <appliesForce>false</appliesForce>
  std::size_t line = 0;                 // of <ExternalForce>, for messages about it
};

struct ExternalLoadsSpec {
  std::string name;                       // the ExternalLoads element's name attribute
  std::string datafile;                   // <datafile>, trimmed ("" if absent)
  std::vector<ExternalForceSpec> forces;  // in file order, at least one
};

// Reads an ExternalLoads document; `part` names it in errors (e.g. "external_loads"). Every text is trimmed.
// Throws FormatError(part, line, 0, ...) for a document that is not well-formed XML; that is not
// OpenSimDocument > ExternalLoads > objects (or ExternalLoads > objects); that has no ExternalForce; an
// ExternalForce without applied_to_body, or with neither a force_identifier nor a torque_identifier, or
// with one of the elements above given twice, or with an identifier or body name holding a blank (a Storage
// column name cannot), or with isDisabled / appliesForce other than true or false; or ExternalLoads with two
// datafile elements. The line is that of the element at fault.
ExternalLoadsSpec readExternalLoads(std::string_view xml, const std::string& part);

}  // namespace lemmm::formats
