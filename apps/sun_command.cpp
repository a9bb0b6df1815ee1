// `skydome sun`: placeholder until its implementation lands.
#include "commands.hpp"
#include "skydome/core/error.hpp"

namespace skydome::cli {

void AddSunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("sun", "not implemented yet");
  cmd->callback([] { throw ProcessingError("skydome sun is not implemented yet"); });
}

}  // namespace skydome::cli
