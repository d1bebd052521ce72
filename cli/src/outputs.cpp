#include "outputs.hpp"

#include <cstdio>

#include "file_output.hpp"
#include "lemmm/service/response_writer.hpp"
#include "thesis_files.hpp"

namespace lemmm::cli {
service::DocumentChoice documentChoice(const CliConfig& c) {
  switch (c.format) {
    case OutputFormat::Csv: return {service::ResponseFormat::Csv, c.table};
    case OutputFormat::Storage: return {service::ResponseFormat::Storage, c.table};
    case OutputFormat::Json:
    case OutputFormat::Thesis: break;
  }
  return {};
}

void chooseOutputs(const CliConfig& c, service::Request& req) {
  // A table's one quantity is the Engine's to set (Engine::compute, from documentChoice).
  if (c.format == OutputFormat::Thesis) req.outputs = thesisQuantities(req.endpoint);
}

std::filesystem::path outputPath(const CliConfig& c, const std::string& name) {
  const std::filesystem::path dir(c.out_dir);
  switch (c.format) {
    case OutputFormat::Json: return dir / (name + ".json");
    case OutputFormat::Thesis: return dir / name;
    case OutputFormat::Csv:
    case OutputFormat::Storage: break;
  }
  std::string file = name + "_" + std::string(service::quantityName(c.table.quantity));
  if (c.table.quantity == service::Quantity::MomentArms) file += "_" + std::string(kCoordIds[static_cast<std::size_t>(c.table.component)]);
  if (c.table.quantity == service::Quantity::MomentVectors)
    file += "_" + std::string(kMomentComponents[static_cast<std::size_t>(c.table.component)].key);
  return dir / (file + (c.format == OutputFormat::Csv ? ".csv" : ".sto"));
}

void writeOutput(const CliConfig& c, const service::Engine& engine, const service::Computed& computed, const std::string& name) {
  if (c.out_dir.empty()) {
    engine.write(computed, [](std::string_view piece) {
      writeStdout(piece);
      return true;
    });
    if (std::fflush(stdout) != 0) throw std::runtime_error("cannot write to stdout");
    return;
  }
  std::filesystem::create_directories(c.out_dir);
  const std::filesystem::path path = outputPath(c, name);
  if (c.format == OutputFormat::Thesis) return writeThesisFiles(engine.model(), computed.request, computed.result, path);
  OutputFile out(path);
  try {
    engine.write(computed, [&out](std::string_view piece) { return out.write(piece); });
  } catch (const service::ResponseAborted&) {
    // the file refused a piece: commit() says why
  }
  out.commit();
}

}  // namespace lemmm::cli
