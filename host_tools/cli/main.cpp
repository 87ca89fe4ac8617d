#include <CLI/CLI.hpp>

#include "guide/guide_command.hpp"
#include "io/output_file.hpp"
#include "pack/pack_command.hpp"
#include "sim/sim_command.hpp"
#include "solve/solve_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mdptrack: MDP guidance for a fixed-wing UAV tracking a ground target"};
  app.require_subcommand(1);
  mdptrack::solve::RegisterSolveCommand(app);
  mdptrack::pack::RegisterPackCommand(app);
  mdptrack::sim::RegisterSimCommand(app);
  mdptrack::guide::RegisterGuideCommand(app);
  int rc = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    rc = app.exit(e);
  }
  // Whatever was printed must have reached stdout (e.g. not a full disk): else exit 1.
  // (A command that already failed has said why.)
  if (rc == 0 && !mdptrack::io::FlushStandardOutput("mdptrack")) rc = 1;
  return rc;
}
