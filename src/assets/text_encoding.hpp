#pragma once
// Byte-order marks of OBJ/MTL text: UTF-8 (skipped) and UTF-16 LE/BE (decoded to UTF-8), which some Windows tools
// write. Without a BOM text is read as UTF-8 / ASCII.
#include <string>
#include <string_view>

namespace lucerna::text {

enum class Encoding { Utf8, Utf8Bom, Utf16Le, Utf16Be };

Encoding detect_encoding(std::string_view bytes);
const char* encoding_name(Encoding e);  // "UTF-16 LE" ...

// UTF-16 text after its BOM as UTF-8; unpaired surrogates and an odd last byte become U+FFFD.
std::string utf16_to_utf8(std::string_view bytes_after_bom, bool big_endian);

}  // namespace lucerna::text
