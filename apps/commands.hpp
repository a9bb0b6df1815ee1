#pragma once
// Each subcommand lives in its own file and registers itself on the root app. A subcommand's
// callback throws skydome::InputError for bad input (exit 2) or ProcessingError (exit 1).
#include <CLI/CLI.hpp>

namespace skydome::cli {

void AddEvalCommand(CLI::App& app);
/// Ceres' glog output limited to fatal lines (quiet_logging.cpp); call once, first.
void QuietCeresLogging(const char* program);
void AddSunCommand(CLI::App& app);
void AddInfoCommand(CLI::App& app);
void AddSkyCommand(CLI::App& app);
void AddSynthCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);

}  // namespace skydome::cli
