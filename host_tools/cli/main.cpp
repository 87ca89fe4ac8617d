#include <CLI/CLI.hpp>

#include "guide/guide_command.hpp"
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
  CLI11_PARSE(app, argc, argv);
  return 0;
}
