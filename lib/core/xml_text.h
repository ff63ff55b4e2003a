#pragma once
// Text inside XML (MJCF, SVG): the characters that may not stand as themselves there.

#include <string>
#include <string_view>

namespace sinew {

// `text` with &, <, > and " written as entities: safe in element text and in "quoted"
// attribute values.
std::string xml_escaped(std::string_view text);

}  // namespace sinew
