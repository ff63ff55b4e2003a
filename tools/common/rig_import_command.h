#pragma once
// rig-import's command line: its three subcommands' options, declared over the shared
// vocabulary (options.h), and the requests they make (app/import.h).
// tools/rig-import/main.cpp runs it; the fuzzer parses it as the tool does.

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/import.h"
#include "tools/common/file_roles.h"
#include "tools/common/options.h"

namespace sinew::rig_import_command {

// The options both ways in share: the rig's name, root, kinematic bodies, joints, muscles.
struct RigSettings {
  std::string output, name, root, limits;
  std::vector<std::string> kinematic, joint_limits, joint_stiffness, joint_damping;
  std::optional<double> stiffness;
  double damping = RigBuildOptions().damping;
  ForceOptions forces;
  double locator_tolerance = RigBuildOptions().locator_tolerance;
};

struct Args {
  RigSettings thesis_settings, skeleton_settings, mjcf_settings;
  ThesisImportRequest thesis;
  SkeletonImportRequest skeleton;
  MjcfImportRequest mjcf;
  std::string joint_type = "sphjnt", flexion_axis = "z", abduction_axis = "y";
  std::optional<std::string> input_unit;
  std::optional<int> max_vertices;
  std::string inertia = "mesh";
  std::string wrap_pose = "mid";
  std::string mjcf_tendons = "wrapped";
  std::string joint_dynamics = "sinew";  // rig-import mjcf --joint-dynamics
  std::vector<std::string> end_effectors, skeleton_end_effectors;  // --end-effector
  CLI::App* thesis_command = nullptr;
  CLI::App* skeleton_command = nullptr;
  FileRoles files;
};

void Configure(CLI::App& app, Args& args);
// The request of each subcommand, from its options.
ThesisImportRequest thesis_request(const Args& args);
SkeletonImportRequest skeleton_request(const Args& args);
MjcfImportRequest mjcf_request(const Args& args);

}  // namespace sinew::rig_import_command
