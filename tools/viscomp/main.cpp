// viscomp: the command-line face of the library. Each subcommand is a file of its own
// that registers itself (command.hpp); this file parses and maps failures to exit codes.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "command.hpp"
#include "vc/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"viscomp: visual computing from the shell (rendering and image processing)",
               "viscomp"};
  app.set_version_flag("--version", std::string("viscomp ") + VC_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'viscomp <command> --help' for a command's options and an example.");

  const std::vector<vc::cli::CommandSpec> commands = vc::cli::registered_commands();
  if (argc > 1 && argv[1][0] != '-') {
    const std::string typed = argv[1];
    const bool known = std::any_of(commands.begin(), commands.end(),
                                   [&](const auto& spec) { return spec.name == typed; });
    if (!known) {
      std::cerr << "viscomp: unknown command '" << typed << "'";
      const std::vector<std::string> near = vc::cli::nearest_commands(typed);
      for (std::size_t i = 0; i < near.size(); ++i)
        std::cerr << (i == 0                 ? "; did you mean '"
                      : i + 1 == near.size() ? "' or '"
                                             : "', '")
                  << near[i];
      std::cerr << (near.empty() ? "" : "'?")
                << "\nRun 'viscomp --help' for the list of commands.\n";
      return 2;
    }
  }

  std::vector<std::pair<CLI::App*, vc::cli::Runner>> runners;
  for (const auto& spec : commands) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.summary);
    sub->group(vc::cli::chapter_title(spec.chapter));
    if (!spec.example.empty()) sub->footer("Example:\n  " + spec.example);
    runners.emplace_back(sub, spec.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  for (auto& [sub, run] : runners) {
    if (!sub->parsed()) continue;
    const std::string name = sub->get_name();
    try {
      run();
      return 0;
    } catch (const vc::cli::UsageError& e) {
      std::cerr << "viscomp " << name << ": " << e.what() << "\n"
                << "Run 'viscomp " << name << " --help' for usage.\n";
      return 2;
    } catch (const vc::Error& e) {
      std::cerr << "viscomp " << name << ": " << e.what() << "\n";
      return 1;
    } catch (const std::bad_alloc&) {
      std::cerr << "viscomp " << name << ": out of memory\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "viscomp " << name << ": " << e.what() << "\n";
      return 1;
    }
  }
  return 2;
}
