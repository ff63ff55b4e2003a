#pragma once
// The neural network file (.net, appendix C): the controller's networks, their neurons'
// thresholds and weights, and (sinew's extension, <inputmodel>) what each reads and drives.
// See formats/net.md.

#include <string>

#include "lib/control/controller.h"

namespace sinew {

struct NetFile {
  Controller controller;  // one part per <network>, in file order
  // Whether the file says what its networks read and drive (an <inputmodel> in every
  // <network>); the thesis's own files do not, and their parts have no chains or muscles.
  bool wired = false;
};

// Parses .net text; `file_name` is used in messages. Malformed input is a sinew::Error with
// file and line.
NetFile parse_net(const std::string& file_name, const std::string& text);
NetFile read_net_file(const std::string& path);

// The text of `controller`'s networks; with `wired`, each with its <inputmodel>.
std::string format_net(const Controller& controller, bool wired = true);

}  // namespace sinew
