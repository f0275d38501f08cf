#include "assets/text_scan.hpp"

#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace lucerna::text {

LineReader::LineReader(std::istream& in, std::size_t block_size) : in_(in), buffer_(block_size > 0 ? block_size : 1) {}

bool LineReader::refill() {
    if (eof_) return false;
    // Keep the unread tail at the front; grow only when one line fills the whole buffer.
    const std::size_t tail = end_ - begin_;
    if (begin_ > 0 && tail > 0) std::memmove(buffer_.data(), buffer_.data() + begin_, tail);
    begin_ = 0;
    end_ = tail;
    if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);
    in_.read(buffer_.data() + end_, std::streamsize(buffer_.size() - end_));
    const auto got = std::size_t(in_.gcount());
    end_ += got;
    bytes_ += got;
    if (got == 0 || !in_) eof_ = true;
    return got > 0;
}

bool LineReader::next(std::string_view& line) {
    for (;;) {
        const char* data = buffer_.data();
        std::size_t i = begin_ + scanned_;
        while (i < end_ && data[i] != '\n' && data[i] != '\r') ++i;
        if (i < end_) {
            // A '\r' as the last byte read may be the first half of "\r\n": look at the next byte first.
            if (data[i] == '\r' && i + 1 == end_ && !eof_) {
                scanned_ = i - begin_;
                refill();
                continue;
            }
            line = std::string_view(data + begin_, i - begin_);
            std::size_t after = i + 1;
            if (data[i] == '\r' && after < end_ && data[after] == '\n') ++after;
            begin_ = after;
            scanned_ = 0;
            ++line_;
            return true;
        }
        scanned_ = end_ - begin_;
        if (!refill()) {
            if (begin_ == end_) return false;
            line = std::string_view(buffer_.data() + begin_, end_ - begin_);
            begin_ = end_;
            scanned_ = 0;
            ++line_;
            return true;
        }
    }
}

std::string_view trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && is_blank(s[b])) ++b;
    while (e > b && is_blank(s[e - 1])) --e;
    return s.substr(b, e - b);
}

std::string_view next_token(std::string_view& rest) {
    std::size_t b = 0;
    while (b < rest.size() && is_blank(rest[b])) ++b;
    std::size_t e = b;
    while (e < rest.size() && !is_blank(rest[e])) ++e;
    std::string_view token = rest.substr(b, e - b);
    rest.remove_prefix(e);
    return token;
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

bool parse_float(std::string_view token, float& out) {
    if (!token.empty() && token[0] == '+') token.remove_prefix(1);
    if (token.empty() || token[0] == '+') return false;
    double value = 0.0;
    const char* first = token.data();
    const char* last = first + token.size();
    auto [ptr, ec] = std::from_chars(first, last, value);
    if (ptr != last) return false;
    if (ec == std::errc::result_out_of_range) {
        // Underflow (1e-400) is a zero for our purposes; overflow is an error.
        std::string copy(token);
        errno = 0;
        value = std::strtod(copy.c_str(), nullptr);
        if (value != 0.0) return false;
    } else if (ec != std::errc()) {
        return false;
    }
    if (!std::isfinite(value) || std::fabs(value) > double(3.4028234663852886e38)) return false;
    out = float(value);
    return true;
}

bool parse_int(std::string_view token, int& out) {
    if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
    if (token.empty()) return false;
    const char* last = token.data() + token.size();
    auto [ptr, ec] = std::from_chars(token.data(), last, out);
    return ec == std::errc() && ptr == last;
}

std::string printable(std::string_view s, std::size_t max_chars) {
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (char ch : s) {
        if (out.size() >= max_chars) {
            out += "...";
            break;
        }
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c < 0x7f) {
            out += ch;
        } else {
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return out;
}

int line_int(long line) { return line > INT_MAX ? INT_MAX : int(line); }

}  // namespace lucerna::text
