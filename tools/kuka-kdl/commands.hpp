// Subcommands of kuka-kdl. Each registers itself on the app and returns the action to run when it
// was selected; the action returns the process exit code (see cli::Exit).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace kuka_kdl::cli {

using Action = std::function<int()>;

Action addFkCommand(CLI::App& app);
Action addIkCommand(CLI::App& app);
Action addDynamicsCommand(CLI::App& app);
Action addTrajectoryCommand(CLI::App& app);
Action addValidateCommand(CLI::App& app);
Action addInertiaCommand(CLI::App& app);
Action addWeldCommand(CLI::App& app);
Action addReachCommand(CLI::App& app);
Action addViewCommand(CLI::App& app);
Action addCollisionsCommand(CLI::App& app);

}  // namespace kuka_kdl::cli
