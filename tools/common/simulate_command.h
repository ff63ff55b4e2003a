#pragma once
// simulate's command line: every option, declared over the shared vocabulary (options.h), and
// the request they make (app/simulate.h). tools/simulate/main.cpp runs it; the fuzzer and the
// tests parse it as the tool does.

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/simulate.h"
#include "tools/common/file_roles.h"
#include "tools/common/options.h"

namespace sinew::simulate_command {

struct Args {
  SimulateRequest request;
  std::vector<std::string> activate;
  ForceOptions forces;
  std::uint64_t seed = 1;
  bool no_gravity = false;
  bool quiet = false;
  FileRoles files;
};

void Configure(CLI::App& app, Args& args);
// The request once parsed: --activate's pairs read, the forces split, the seed and gravity set.
void complete_request(Args& args);

}  // namespace sinew::simulate_command
