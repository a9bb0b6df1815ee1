// The skydome command: parses the subcommand and maps failures to the contract's exit codes.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "heap_reuse.hpp"
#include "skydome/core/error.hpp"

namespace {
constexpr int kExitDone = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
}  // namespace

int main(int argc, char** argv) {
  skydome::cli::KeepFreedHeapForReuse();
  skydome::cli::QuietCeresLogging(argv[0]);
  CLI::App app{"skydome: sky illumination domes from mobile-mapping images and lidar"};
  app.require_subcommand(1);
  skydome::cli::AddEvalCommand(app);
  skydome::cli::AddSunCommand(app);
  skydome::cli::AddInfoCommand(app);
  skydome::cli::AddSkyCommand(app);
  skydome::cli::AddSynthCommand(app);
  skydome::cli::AddRunCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  } catch (const skydome::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  return kExitDone;
}
