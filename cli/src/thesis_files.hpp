#pragma once
// The thesis' 16 output files (Appendix G; docs/formats.md, "The thesis' output files") of a computed
// request, as CSV: kThesisOutputSeries says which lemmm series each holds, writeThesisOutputCsv writes it.
#include <filesystem>
#include <vector>

#include "lemmm/service/api.hpp"

namespace lemmm::cli {

// The quantities the thesis' files need that `endpoint` computes, in canonical order.
std::vector<service::Quantity> thesisQuantities(service::Endpoint endpoint);

// Writes <file>.csv (Lmt.csv ... MAankx.csv) into `dir` (created if missing) for every file whose series
// the request computed (/geometry: Lmt, Vmt, theta and the moment files). A two-leg request has each
// file's columns for the right leg, then the left, suffixed _r and _l as in the server's tables.
void writeThesisFiles(const Model& model, const service::Request& request, const service::ComputeResult& result, const std::filesystem::path& dir);

}  // namespace lemmm::cli
