// `skydome info`: placeholder until its implementation lands.
#include "commands.hpp"
#include "skydome/core/error.hpp"

namespace skydome::cli {

void AddInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "not implemented yet");
  cmd->callback([] { throw ProcessingError("skydome info is not implemented yet"); });
}

}  // namespace skydome::cli
