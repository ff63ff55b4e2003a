#pragma once
// pose-query's command line: its two subcommands' options, declared over the shared vocabulary
// (options.h), into their requests (app/query.h). tools/pose-query/main.cpp runs it; the fuzzer
// parses it as the tool does.

#include <string>

#include <CLI/CLI.hpp>

#include "app/query.h"

namespace sinew::pose_query_command {

struct Args {
  std::string command;
  CompareRequest compare;
  FindRequest find;
};

void Configure(CLI::App& app, Args& args);

}  // namespace sinew::pose_query_command
