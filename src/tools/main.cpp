// `rearrange SUBCOMMAND [options]`: the command-line face of the library. Each subcommand lives
// in its own file and registers itself; --json puts one JSON line on stdout, logs go to stderr.
#include <iostream>

#include "cli.h"
#include "shelf_rearrangement/util/input_error.h"

int main(int argc, char** argv) {
  using namespace shelf::cli;
  auto usage = [] {
    std::cerr << "usage: rearrange SUBCOMMAND [options]   (rearrange SUBCOMMAND --help)\n\nsubcommands:\n";
    for (const Command& c : commands())
      std::cerr << "  " << c.name << std::string(12 - std::min<size_t>(11, c.name.size()), ' ') << c.summary << "\n";
  };
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    usage();
    return argc < 2 ? 2 : 0;
  }
  for (const Command& c : commands()) {
    if (c.name != argv[1]) continue;
    try {
      if (wantsHelp(argc - 2, argv + 2, c.usage)) return 0;
      return c.run(argc - 2, argv + 2);
    } catch (const UsageError& e) {
      std::cerr << "rearrange " << c.name << ": " << e.what() << "\n" << c.usage << "\n";
      return 2;
    } catch (const shelf::InputError& e) {
      std::cerr << "rearrange " << c.name << ": error: " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "rearrange " << c.name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "rearrange: unknown subcommand '" << argv[1] << "'\n";
  usage();
  return 2;
}
