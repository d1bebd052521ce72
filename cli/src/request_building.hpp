#pragma once
// A trial's request, decoded by the server's own decoder, so that the CLI and the server compute the same
// request from the same input by construction: a trial's OpenSim files or thesis input file become the parts
// of a multipart request (decodeParts), a JSON trial the body (decodeRequest); --options and the option
// flags become the options part (or the body's keys options, outputs, events), --subject the subject part
// (or the body's subject).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lemmm/service/api.hpp"
#include "command_line.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "trial_sources.hpp"

namespace lemmm::cli {

// A file's text. Throws std::runtime_error naming the file and the reason.
std::string readFile(const std::string& path);

class TrialOptions {
 public:
  // Reads the --options and --subject files and folds the flags into the options part. Throws UsageError
  // for a file that cannot be read or an options file that is not a JSON object.
  explicit TrialOptions(const CliConfig& config);

  // Decodes the options, outputs, events and subject once for the batch (service::decodeOptions), so that
  // a bad value stops the command (exit 2) before any trial instead of failing every one, and no trial
  // parses them again. Throws UsageError with the decoder's messages, each naming the flag or file it
  // came from.
  void prepare(service::Endpoint endpoint);

  // The request of one trial. Throws service::RequestError (what the server would answer with a 4xx) and
  // std::runtime_error (a file that cannot be read).
  service::Request decode(const Model& model, service::Endpoint endpoint, const TrialSource& trial) const;

 private:
  std::vector<service::RequestPart> extraParts() const;  // the options and subject parts
  std::string mergeIntoBody(const std::string& body) const;
  std::string originOf(const std::string& pointer) const;

  std::string options_;                                       // the options part's JSON; empty: none
  std::string options_file_;                                  // --options, for messages
  std::string subject_;                                       // the subject's text (ScaleSet XML or JSON); empty: none
  std::string subject_origin_;                                // "--subject FILE"
  std::vector<std::pair<std::string, std::string>> origins_;  // pointer set by a flag -> the flag
  service::RequestLimits limits_;
  std::optional<service::DecodedOptions> decoded_;  // prepare(): the options and subject parts, decoded
};

}  // namespace lemmm::cli
