// kuka-kdl: command-line front end of the kuka_kdl library.
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/core/version.hpp>

#include <iostream>
#include <map>

int main(int argc, char** argv) {
  using namespace kuka_kdl::cli;
  const PrintableStdout printable_stdout;  // no raw control character of a name reaches the terminal
  CLI::App app{"kuka-kdl: KUKA KR 16 KS and KR 6 models on orocos KDL"};
  app.set_version_flag("--version", std::string(KUKA_KDL_VERSION));
  app.require_subcommand(1);
  std::map<CLI::App*, Action> actions;
  const auto add = [&](Action (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    Action a = adder(app);
    actions[app.get_subcommands({})[before]] = std::move(a);
  };
  add(addFkCommand);
  add(addIkCommand);
  add(addDynamicsCommand);
  add(addTrajectoryCommand);
  add(addValidateCommand);
  add(addInertiaCommand);
  add(addWeldCommand);
  add(addReachCommand);
  add(addViewCommand);
  add(addCollisionsCommand);
  const auto known = [&](const std::string& name) {
    for (CLI::App* sub : app.get_subcommands({}))
      if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {  // CLI11 would say "A subcommand is required"
    std::cerr << "kuka-kdl: unknown subcommand '" << printable(argv[1], 200) << "' (one of";
    for (CLI::App* sub : app.get_subcommands({})) std::cerr << " " << sub->get_name();
    std::cerr << ")\nRun with --help for more information.\n";
    return kUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // The message may quote an argument: printed escaped, never raw bytes.
    std::cerr << "kuka-kdl: " << printable(e.what()) << "\nRun with --help for more information.\n";
    return kUsage;
  }
  if (!printDeprecationNotes()) return kUsage;
  for (auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    const std::string who = "kuka-kdl " + sub->get_name() + ": ";
    try {
      return action();
    } catch (const UsageError& e) {
      std::cerr << who << printable(e.what()) << "\n";
    } catch (const std::bad_alloc&) {
      std::cerr << who << "out of memory\n";
    } catch (const std::exception& e) {  // a bug: still a message and an exit code, never an abort
      std::cerr << who << "internal error: " << printable(e.what()) << "\n";
    }
    return kUsage;
  }
  return kUsage;
}
