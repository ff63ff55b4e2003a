#include "formats/net.h"

#include <catch2/catch.hpp>

#include "error_text.h"
#include "forefinger_sample.h"
#include "formats/text_file.h"

using sinew::test::error_text;
using sinew::test::sample_path;

TEST_CASE("appendix C's .net sample parses: a 3-5-3 network", "[net]") {
  const sinew::NetFile file = sinew::read_net_file(sample_path("appendix-c.net"));
  CHECK_FALSE(file.wired);
  REQUIRE(file.controller.parts.size() == 1);
  const sinew::Network& net = file.controller.parts[0].network;
  CHECK(net.sizes() == std::vector<int>{3, 5, 3});
  CHECK(net.input_thresholds()[0] == 0.0635681);
  CHECK(net.input_weights()[0] == -0.498749);
  CHECK(net.input_weights()[2] == 0.0849915);
  CHECK(net.layers()[0].thresholds[0] == 0.246582);
  CHECK(net.layers()[0].weights(1, 2) == 0.21048);
  CHECK(net.layers()[1].thresholds[2] == 0.42569);
  CHECK(net.layers()[1].weights(2, 4) == 0.455872);
}

TEST_CASE("the sample writes back as it is, but for its one blank line (a page break)", "[net]") {
  std::string text = sinew::read_text_file(sample_path("appendix-c.net"));
  const sinew::NetFile file = sinew::parse_net("appendix-c.net", text);
  REQUIRE(text.find("\n\n") != std::string::npos);
  text.erase(text.find("\n\n"), 1);
  CHECK(sinew::format_net(file.controller, false) == text);
}

TEST_CASE("a wired controller round-trips with its input model", "[net]") {
  sinew::Controller controller;
  sinew::ControllerPart part;
  part.chains = {0};
  part.muscles = {"flexor", "extensor"};
  part.input.kind = sinew::InputKind::EndEffector;
  part.input.window = 3;
  part.input.spacing = 2;
  part.input.lead = 1;
  part.input.recurrent = true;
  part.input.space = sinew::PoseSpace::LocalRootFrame;
  part.network = sinew::Network({11, 4, 2});
  std::vector<double> genes(part.network.gene_count(true));
  for (std::size_t i = 0; i < genes.size(); ++i) genes[i] = 0.1 * static_cast<double>(i) - 1.7;
  part.network.set_genes(genes.data(), true);
  part.network.input_weights()[3] = 2.5;
  controller.parts = {part, part};
  controller.parts[1].chains = {1, 2};

  const std::string text = sinew::format_net(controller);
  const sinew::NetFile back = sinew::parse_net("x.net", text);
  CHECK(back.wired);
  REQUIRE(back.controller.parts.size() == 2);
  const sinew::ControllerPart& read = back.controller.parts[1];
  CHECK(read.chains == std::vector<int>{1, 2});
  CHECK(read.muscles == part.muscles);
  CHECK(read.input.kind == sinew::InputKind::EndEffector);
  CHECK(read.input.spacing == 2);
  CHECK(read.input.lead == 1);
  CHECK(read.input.recurrent);
  CHECK_FALSE(read.input.state_feedback);
  CHECK(read.input.space == sinew::PoseSpace::LocalRootFrame);
  CHECK(read.network.genes(true) == genes);
  CHECK(read.network.input_weights()[3] == 2.5);
  CHECK(sinew::format_net(back.controller) == text);
}

TEST_CASE("velocity feedback and a relative window are written where on, read off where absent",
          "[net]") {
  sinew::Controller controller;
  sinew::ControllerPart part;
  part.chains = {0};
  part.muscles = {"flexor"};
  part.input.kind = sinew::InputKind::EndEffector;
  part.input.window = 1;
  part.input.velocity_feedback = true;
  part.input.relative_window = true;
  part.network = sinew::Network({6, 1});
  controller.parts = {part};
  const std::string text = sinew::format_net(controller);
  CHECK(text.find("velocityfeedback=true") != std::string::npos);
  CHECK(text.find("relativewindow=true") != std::string::npos);
  const sinew::ControllerPart read = sinew::parse_net("x.net", text).controller.parts.at(0);
  CHECK(read.input.velocity_feedback);
  CHECK(read.input.relative_window);

  controller.parts[0].input.velocity_feedback = false;
  controller.parts[0].input.relative_window = false;
  controller.parts[0].network = sinew::Network({3, 1});
  const std::string plain = sinew::format_net(controller);
  CHECK(plain.find("velocityfeedback") == std::string::npos);
  CHECK(plain.find("relativewindow") == std::string::npos);
  const sinew::ControllerPart off = sinew::parse_net("x.net", plain).controller.parts.at(0);
  CHECK_FALSE(off.input.velocity_feedback);
  CHECK_FALSE(off.input.relative_window);
}

namespace {

std::string small_net(const std::string& hidden_inputs) {
  return "<network>\n<layers=2>\n<layer id=0>\n<layer=input>\n<neuron "
         "id=0>\n<inputs=1>\n<threshold=0>\n"
         "<weight=1>\n</neuron>\n</layer>\n<layer id=1>\n<layer=output>\n<neuron id=0>\n<inputs=" +
         hidden_inputs + ">\n<threshold=0.5>\n<weight=2>\n</neuron>\n</layer>\n</network>\n";
}

}  // namespace

TEST_CASE("malformed .net files are errors with the line", "[net]") {
  CHECK(sinew::parse_net("a.net", small_net("1")).controller.parts[0].network.sizes() ==
        std::vector<int>{1, 1});
  CHECK(error_text([] { sinew::parse_net("a.net", small_net("2")); }) ==
        "a.net:14: a neuron of layer 1 has 1 input(s) (the previous layer's neurons), not 2");
  CHECK(error_text([] {
          sinew::parse_net("a.net", "<network>\n<layers=3>\n<layer id=0>\n<layer=output>\n");
        }) == "a.net:4: layer 0 of 3 is the input layer, not output");
  CHECK(error_text([] { sinew::parse_net("a.net", "<network>\n<layers=2>\n<layer id=1>\n"); }) ==
        "a.net:3: layer id=1 out of order: expected 0");
  CHECK(error_text([] { sinew::parse_net("a.net", ""); }) == "a.net:1: empty file");
  std::string truncated = small_net("1");
  truncated.resize(truncated.find("</layer>\n<layer id=1>"));
  CHECK(error_text([&] { sinew::parse_net("a.net", truncated); }) ==
        "a.net:9: expected <neuron>, found end of file");
  std::string bad_weight = small_net("1");
  bad_weight.replace(bad_weight.find("<weight=2>"), 10, "<weight=x>");
  CHECK(error_text([&] { sinew::parse_net("a.net", bad_weight); }) ==
        "a.net:16: weight: 'x' is not a finite number");
}

TEST_CASE("an <inputmodel> must agree with its network", "[net]") {
  std::string text = small_net("1");
  text.insert(text.find("<layer id=0>"),
              "<inputmodel>\nkind=pose\nwindow=3\nspacing=1\nstatefeedback=false\nrecurrent=false\n"
              "space=root-vector\nchains=0\nmuscles=a b\n</inputmodel>\n");
  CHECK(error_text([&] { sinew::parse_net("a.net", text); }) ==
        "a.net:1: the network has 1 outputs, its <inputmodel> 2 muscles");
  std::string bad_kind = text;
  bad_kind.replace(bad_kind.find("kind=pose"), 9, "kind=joint");
  CHECK(error_text([&] { sinew::parse_net("a.net", bad_kind); }) ==
        "a.net:4: kind: 'joint' is not pose, end-effector or coordinates");
  std::string mixed = text;
  mixed.replace(mixed.find("muscles=a b"), 11, "muscles=a");
  CHECK(sinew::parse_net("a.net", mixed).wired);
  CHECK(error_text([&] { sinew::parse_net("a.net", mixed + small_net("1")); }) ==
        "a.net:1: some <network>s have an <inputmodel> and some not: every one needs it, or none");
}

TEST_CASE("acceleration outputs are written with their coordinates and range, and checked",
          "[net]") {
  sinew::Controller controller;
  sinew::ControllerPart part;
  part.chains = {0};
  part.muscles = {"flexor", "extensor", "abductor"};
  part.input.window = 1;
  part.network = sinew::Network({9, 2});
  part.output = sinew::ControllerOutput::Accelerations;
  part.coordinates = {"MCP.flexion", "PIP.flexion"};
  part.acceleration_range = 250;
  controller.parts = {part};
  const std::string text = sinew::format_net(controller);
  CHECK(text.find("output=accelerations\ncoordinates=MCP.flexion PIP.flexion\n"
                  "accelerationrange=250\n") != std::string::npos);
  const sinew::ControllerPart read = sinew::parse_net("x.net", text).controller.parts.at(0);
  CHECK(read.output == sinew::ControllerOutput::Accelerations);
  CHECK(read.coordinates == part.coordinates);
  CHECK(read.acceleration_range == 250);
  CHECK(read.muscles == part.muscles);
  CHECK(sinew::format_net(sinew::parse_net("x.net", text).controller) == text);

  // The error of the file with `from` replaced by `to`.
  const auto error_with = [&text](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    return error_text([&] { sinew::parse_net("a.net", changed); });
  };
  CHECK(error_with(" PIP.flexion", "") ==
        "a.net:1: the network has 2 outputs, its <inputmodel> 1 coordinates");
  CHECK(error_with("accelerationrange=250", "accelerationrange=0") ==
        "a.net:15: accelerationrange must be a positive number of rad/s²");
  CHECK(error_with("output=accelerations", "output=torques") ==
        "a.net:13: output: 'torques' is not activations or accelerations");
  CHECK(error_with("output=accelerations", "output=activations") ==
        "a.net:14: coordinates is for networks of kind coordinates or output accelerations");
}

TEST_CASE("joint-coordinate inputs are written with their coordinates", "[net]") {
  sinew::Controller controller;
  sinew::ControllerPart part;
  part.chains = {0};
  part.muscles = {"flexor"};
  part.input.kind = sinew::InputKind::JointCoordinates;
  part.input.window = 1;
  part.coordinates = {"MCP.flexion", "PIP.flexion"};
  part.network = sinew::Network({2, 1});
  controller.parts = {part};
  const std::string text = sinew::format_net(controller);
  CHECK(text.find("kind=coordinates\n") != std::string::npos);
  CHECK(text.find("coordinates=MCP.flexion PIP.flexion\n") != std::string::npos);
  CHECK(text.find("accelerationrange") == std::string::npos);
  const sinew::ControllerPart read = sinew::parse_net("x.net", text).controller.parts.at(0);
  CHECK(read.input.kind == sinew::InputKind::JointCoordinates);
  CHECK(read.coordinates == part.coordinates);
  CHECK(read.output == sinew::ControllerOutput::Activations);
  std::string missing = text;
  const std::size_t line = missing.find("coordinates=MCP");
  missing.erase(line, missing.find('\n', line) + 1 - line);
  CHECK(error_text([&] { sinew::parse_net("a.net", missing); }) ==
        "a.net:3: <inputmodel> without coordinates=");
}
