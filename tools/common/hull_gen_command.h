#pragma once
// hull-gen's command line: every option, declared over the shared vocabulary (options.h), and
// the request they make (app/hull.h). tools/hull-gen/main.cpp runs it; the fuzzer parses it as
// the tool does.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/hull.h"
#include "tools/common/file_roles.h"

namespace sinew::hull_gen_command {

struct Args {
  HullRequest request;
  std::optional<int> max_vertices;
  std::string mesh_format = "obj";
  FileRoles files;
};

void Configure(CLI::App& app, Args& args);
// The request once parsed: the hull options and the mesh format set from theirs.
void complete_request(Args& args);

}  // namespace sinew::hull_gen_command
