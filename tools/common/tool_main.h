#pragma once
// The shape of every sinew tool (after OpenUSD's usdcat): a struct Args holding every
// option, a Configure(CLI::App&, Args&) that declares them with help text and defaults,
// and a Run(const Args&) that does the work through lib/ and formats/. main() is one call
// to run_tool().

#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "lib/core/error.h"
#include "sinew_version.h"

namespace sinew {

// Parses the command line into Args with `configure`, then calls `run`. Usage errors print
// "tool: message" and exit with 2; errors in the inputs print "tool: file:line: message"
// and exit with 1.
template <class Args, class Configure, class Run>
int run_tool(int argc, char** argv, const std::string& name, const std::string& description,
             Configure configure, Run run) {
  CLI::App app(description, name);
  app.option_defaults()->always_capture_default();
  app.set_version_flag("--version", name + " (sinew) " SINEW_VERSION);
  Args args;
  configure(app, args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": " << e.what() << "\n" << name << ": run '" << name << " --help' for the options\n";
    return 2;
  }
  try {
    return run(args);
  } catch (const Error& e) {
    std::cerr << name << ": " << e.describe() << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << name << ": out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << name << ": internal error: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace sinew
