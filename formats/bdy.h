#pragma once
// The thesis's object export file (.bdy, appendix C): each bone's mesh vertices, as Maya
// exported them (centimetres, world space). See formats/bdy.md.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/core/error.h"

namespace sinew {

struct BdyObject {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;  // in the file's unit, as written
  SourceLocation source;                  // the <OBJECT> line
};

// Parses .bdy text; `file_name` is used in messages. Malformed input is a sinew::Error with
// file and line.
std::vector<BdyObject> parse_bdy(const std::string& file_name, const std::string& text);
std::vector<BdyObject> read_bdy_file(const std::string& path);

std::string format_bdy(const std::vector<BdyObject>& objects);

}  // namespace sinew
