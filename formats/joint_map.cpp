#include "formats/joint_map.h"

#include <sstream>

#include "formats/text_file.h"
#include "lib/core/error.h"

namespace sinew {

std::vector<std::string> parse_joint_list(const std::string& list, const std::string& what) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = list.find(',', start);
    std::string name =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (name.empty()) throw Error(what + ": an empty joint name in '" + list + "'");
    names.push_back(name);
    if (comma == std::string::npos) return names;
    start = comma + 1;
  }
}

std::map<std::string, std::string> parse_joint_map(const std::string& file_name,
                                                   const std::string& text) {
  std::map<std::string, std::string> map;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> fields;
    for (std::string word; words >> word;) fields.push_back(word);
    if (fields.empty()) continue;
    if (fields.size() != 2) {
      throw Error({file_name, number},
                  "expected two names (the chain's, then the motion file's), found " +
                      std::to_string(fields.size()));
    }
    if (!map.emplace(fields[0], fields[1]).second) {
      throw Error({file_name, number}, "'" + fields[0] + "' is mapped a second time");
    }
  }
  return map;
}

std::map<std::string, std::string> read_joint_map_file(const std::string& path) {
  return parse_joint_map(path, read_text_file(path));
}

}  // namespace sinew
