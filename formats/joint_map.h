#pragma once
// Joint names on the command line and in joint-name map files (formats/joint-map.md): how
// mocap-to-vectors finds a chain's joints in a capture made on another skeleton.

#include <map>
#include <string>
#include <vector>

namespace sinew {

// "WristJnt,MCPJnt,PIPJnt" → its names; an empty name (",," or a trailing comma) is a
// sinew::Error naming `what`.
std::vector<std::string> parse_joint_list(const std::string& list, const std::string& what);

// A joint-name map: per line, the name a chain uses, then the name in the motion file,
// separated by white space; '#' starts a comment. Malformed lines and a name mapped twice are
// a sinew::Error with file and line.
std::map<std::string, std::string> parse_joint_map(const std::string& file_name,
                                                   const std::string& text);
std::map<std::string, std::string> read_joint_map_file(const std::string& path);

}  // namespace sinew
