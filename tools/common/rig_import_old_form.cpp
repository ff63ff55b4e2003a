#include "tools/common/rig_import_old_form.h"

#include <algorithm>
#include <iostream>

std::vector<std::string> rig_import_words(int argc, char** argv) {
  std::vector<std::string> words(argv, argv + argc);
  if (words.size() < 2) return words;
  const std::string& first = words[1];
  if (first == "thesis" || first == "skeleton" || first == "mjcf" || first == "-h" ||
      first == "--help" || first == "--version")
    return words;
  const bool thesis = std::any_of(words.begin(), words.end(), [](const std::string& word) {
    return word == "--hulls" || word == "--joints" || word == "--muscles" ||
           word.rfind("--hulls=", 0) == 0;
  });
  std::vector<std::string> rewritten{words[0], thesis ? "thesis" : "mjcf"};
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::string& word = words[i];
    if (word == "--mjcf" || word.rfind("--mjcf=", 0) == 0) {
      const bool joined = word != "--mjcf";
      if (thesis) {
        rewritten.push_back(joined ? "--mjcf-out=" + word.substr(7) : "--mjcf-out");
      } else if (joined) {
        rewritten.push_back(word.substr(7));
      } else if (i + 1 < words.size()) {
        rewritten.push_back(words[++i]);
      }
      continue;
    }
    rewritten.push_back(word);
  }
  std::cerr << "rig-import: warning: the form without a subcommand stays for one release: write "
               "'rig-import "
            << (thesis ? "thesis --hulls ... [--mjcf-out OUT.xml]" : "mjcf MODEL.xml ...") << "'\n";
  return rewritten;
}
