#include "formats/mjcf_numbers.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lib/core/error.h"

namespace sinew {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return text;
}

bool is_not_finite_word(const std::string& word) {
  std::string w = lower(word);
  if (!w.empty() && (w[0] == '+' || w[0] == '-')) w.erase(0, 1);
  return w == "nan" || w == "inf" || w == "infinity";
}

// Whether `value` is a list of numbers (words strtod reads whole) with a nan or an inf among them.
bool has_not_finite_number(const std::string& value) {
  std::istringstream words(value);
  bool bad = false, any = false;
  for (std::string word; words >> word;) {
    char* end = nullptr;
    std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size()) return false;  // not a number: a name, a path
    bad = bad || is_not_finite_word(word);
    any = true;
  }
  return any && bad;
}

// Attributes that hold names, classes or paths, never numbers.
bool is_text_attribute(const std::string& attribute) {
  static const std::set<std::string> text = {"name",  "class",   "childclass", "file",
                                             "model", "meshdir", "texturedir", "content_type"};
  return text.count(attribute) > 0;
}

struct Attribute {
  std::string key, value;
};

// The element whose tag starts at text[at] (just after '<'): its name and attributes, `at` moved
// past its '>'. Hand-written: std::regex recurses per character and overflows the stack on a
// mesh's long vertex list.
std::string read_element(const std::string& text, std::size_t& at,
                         std::vector<Attribute>& attributes) {
  auto is_name = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':';
  };
  auto skip_space = [&] {
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
  };
  const std::size_t tag_start = at;
  while (at < text.size() && is_name(text[at])) ++at;
  const std::string tag = text.substr(tag_start, at - tag_start);
  attributes.clear();
  while (at < text.size()) {
    skip_space();
    if (at >= text.size() || text[at] == '>' || text[at] == '/') break;
    const std::size_t key_start = at;
    while (at < text.size() && is_name(text[at])) ++at;
    if (at == key_start) break;  // not well formed: MuJoCo's to refuse
    const std::string key = text.substr(key_start, at - key_start);
    skip_space();
    if (at >= text.size() || text[at] != '=') break;
    ++at;
    skip_space();
    if (at >= text.size() || (text[at] != '"' && text[at] != '\'')) break;
    const char quote = text[at++];
    const std::size_t close = text.find(quote, at);
    if (close == std::string::npos) break;
    attributes.push_back({key, text.substr(at, close - at)});
    at = close + 1;
  }
  const std::size_t end = text.find('>', at);
  at = end == std::string::npos ? text.size() : end + 1;
  return tag;
}

void check_file(const std::filesystem::path& file, const std::filesystem::path& folder,
                std::set<std::filesystem::path>& seen) {
  if (!seen.insert(std::filesystem::weakly_canonical(file)).second || seen.size() > 256) return;
  std::ifstream in(file, std::ios::binary);
  if (!in) return;  // MuJoCo's to refuse
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<Attribute> attributes;
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at)) {
    const std::size_t element_start = at++;
    if (text.compare(at, 3, "!--") == 0) {  // a comment
      const std::size_t end = text.find("-->", at);
      at = end == std::string::npos ? text.size() : end + 3;
      continue;
    }
    if (at < text.size() && (text[at] == '/' || text[at] == '?' || text[at] == '!')) continue;
    const std::string tag = read_element(text, at, attributes);
    std::string name;
    for (const Attribute& a : attributes) {
      if (a.key == "name") name = a.value;
    }
    for (const Attribute& a : attributes) {
      if (tag == "include" && a.key == "file") check_file(folder / a.value, folder, seen);
      const bool negative = (a.key == "mass" || a.key == "density") && !a.value.empty() &&
                            std::strtod(a.value.c_str(), nullptr) < 0;
      if (is_text_attribute(a.key) || (!has_not_finite_number(a.value) && !negative)) continue;
      const int line =
          1 + static_cast<int>(std::count(text.begin(), text.begin() + element_start, '\n'));
      const std::string shown = a.value.size() > 60 ? a.value.substr(0, 60) + "..." : a.value;
      throw Error(
          {file.string(), line},
          "<" + tag + (name.empty() ? "" : " name=\"" + name + "\"") + "> " + a.key + "=\"" +
              shown + "\": " +
              (negative ? "a mass or density must not be negative (MuJoCo 2.2 would make "
                          "it 0.001 and compile on)"
                        : "not a finite number (MuJoCo 2.2 may read it as 0 and compile on)"));
    }
  }
}

}  // namespace

void check_mjcf_numbers(const std::string& path) {
  std::set<std::filesystem::path> seen;
  const std::filesystem::path file = path;
  check_file(file, file.parent_path(), seen);
}

}  // namespace sinew
