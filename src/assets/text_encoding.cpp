#include "assets/text_encoding.hpp"

#include <cstdint>

namespace lucerna::text {

Encoding detect_encoding(std::string_view b) {
    if (b.size() >= 3 && b[0] == '\xEF' && b[1] == '\xBB' && b[2] == '\xBF') return Encoding::Utf8Bom;
    if (b.size() >= 2 && b[0] == '\xFF' && b[1] == '\xFE') return Encoding::Utf16Le;
    if (b.size() >= 2 && b[0] == '\xFE' && b[1] == '\xFF') return Encoding::Utf16Be;
    return Encoding::Utf8;
}

const char* encoding_name(Encoding e) {
    switch (e) {
        case Encoding::Utf8Bom:
            return "UTF-8 with BOM";
        case Encoding::Utf16Le:
            return "UTF-16 LE";
        case Encoding::Utf16Be:
            return "UTF-16 BE";
        case Encoding::Utf8:
            break;
    }
    return "UTF-8";
}

namespace {

void put_utf8(std::string& out, std::uint32_t c) {
    if (c < 0x80) {
        out += char(c);
    } else if (c < 0x800) {
        out += char(0xC0 | (c >> 6));
        out += char(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += char(0xE0 | (c >> 12));
        out += char(0x80 | ((c >> 6) & 0x3F));
        out += char(0x80 | (c & 0x3F));
    } else {
        out += char(0xF0 | (c >> 18));
        out += char(0x80 | ((c >> 12) & 0x3F));
        out += char(0x80 | ((c >> 6) & 0x3F));
        out += char(0x80 | (c & 0x3F));
    }
}

}  // namespace

std::string utf16_to_utf8(std::string_view b, bool big_endian) {
    std::string out;
    out.reserve(b.size() / 2);
    auto unit = [&](std::size_t i) {
        const auto lo = std::uint8_t(b[i + (big_endian ? 1 : 0)]), hi = std::uint8_t(b[i + (big_endian ? 0 : 1)]);
        return std::uint32_t(lo | (hi << 8));
    };
    constexpr std::uint32_t kReplacement = 0xFFFD;
    std::size_t i = 0;
    for (; i + 1 < b.size(); i += 2) {
        const std::uint32_t u = unit(i);
        if (u >= 0xD800 && u < 0xDC00 && i + 3 < b.size()) {
            const std::uint32_t v = unit(i + 2);
            if (v >= 0xDC00 && v < 0xE000) {
                put_utf8(out, 0x10000 + ((u - 0xD800) << 10) + (v - 0xDC00));
                i += 2;
                continue;
            }
        }
        put_utf8(out, u >= 0xD800 && u < 0xE000 ? kReplacement : u);
    }
    if (i < b.size()) put_utf8(out, kReplacement);
    return out;
}

}  // namespace lucerna::text
