#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>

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
  } catch (const CLI::RuntimeError& e) {
    rc = e.get_exit_code();  // A command's own failure: it has said why (1 or 2).
  } catch (const CLI::Success& e) {
    rc = app.exit(e);  // --help, --version: printed on stdout, exit 0.
  } catch (const CLI::ParseError& e) {
    // A refused command line (unknown option, bad value, missing option) is bad input: one
    // line naming the option and the reason, exit 2 (not CLI11's own codes, 105, 106, ...).
    std::fprintf(stderr, "mdptrack: %s\n", e.what());
    rc = 2;
  } catch (const std::bad_alloc&) {
    // Inputs are bounded and solve estimates its memory first, so this is a machine short
    // of memory for what it was asked: say so, exit 1 (never abort with 134).
    std::fprintf(stderr, "mdptrack: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mdptrack: internal error: %s\n", e.what());
    return 1;
  }
  // Whatever was printed must have reached stdout (e.g. not a full disk): else exit 1.
  // (A command that already failed has said why.)
  if (rc == 0 && !mdptrack::io::FlushStandardOutput("mdptrack")) rc = 1;
  return rc;
}
