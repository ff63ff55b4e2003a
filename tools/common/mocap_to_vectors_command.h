#pragma once
// mocap-to-vectors' command line: every option, declared over the shared vocabulary
// (options.h), and the request they make (app/convert.h). tools/mocap-to-vectors/main.cpp runs
// it; the fuzzer parses it as the tool does.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/convert.h"
#include "tools/common/file_roles.h"

namespace sinew::mocap_to_vectors_command {

struct Args {
  ConvertRequest request;
  std::optional<long long> first_frame, last_frame;
  std::optional<double> frame_rate;
  std::optional<std::string> input_unit;
  std::string mirror;
  std::string map;
  FileRoles files;
};

void Configure(CLI::App& app, Args& args);
// The request once parsed: the joint map read (--map), the frame range, rate, mirror and unit
// set from their options.
void complete_request(Args& args);

}  // namespace sinew::mocap_to_vectors_command
