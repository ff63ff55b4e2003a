#include <catch2/catch.hpp>

#include "lib/core/xml_text.h"

TEST_CASE("XML text escapes the characters that may not stand as themselves") {
  CHECK(sinew::xml_escaped("a<b & \"c\" > d's") == "a&lt;b &amp; &quot;c&quot; &gt; d's");
  CHECK(sinew::xml_escaped("") == "");
}
