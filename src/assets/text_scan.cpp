#include "assets/text_scan.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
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
        const std::size_t from = begin_ + scanned_;
        // memchr is vectorised; a '\r' before the next '\n' ends the line there.
        const void* nl = std::memchr(data + from, '\n', end_ - from);
        const std::size_t stop = nl ? std::size_t(static_cast<const char*>(nl) - data) : end_;
        const void* cr = std::memchr(data + from, '\r', stop - from);
        const std::size_t i = cr ? std::size_t(static_cast<const char*>(cr) - data) : stop;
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

namespace {

// [+-] digits [. digits] [(e|E) [+-] digits], at least one mantissa digit: what from_chars reads as a decimal number
// (so "nan", "inf", "0x1p3" and "1.#IND" are out). Sets `magnitude` to an upper bound of the decimal exponent of the
// value's leading digit (or a large number when unsure).
bool float_syntax(std::string_view t, int& magnitude) {
    std::size_t i = 0;
    const std::size_t n = t.size();
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    int int_digits = 0, leading_zeros = 0, frac_zeros = 0, frac_digits = 0;
    bool seen_nonzero = false;
    for (; i < n && t[i] >= '0' && t[i] <= '9'; ++i) {
        if (t[i] != '0') seen_nonzero = true;
        if (seen_nonzero)
            ++int_digits;
        else
            ++leading_zeros;
    }
    if (i < n && t[i] == '.') {
        for (++i; i < n && t[i] >= '0' && t[i] <= '9'; ++i) {
            if (!seen_nonzero && t[i] == '0') ++frac_zeros;
            if (t[i] != '0') seen_nonzero = true;
            ++frac_digits;
        }
    }
    if (int_digits + leading_zeros + frac_digits == 0) return false;
    long exponent = 0;
    if (i < n && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        bool negative = false;
        if (i < n && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
        const std::size_t digits_start = i;
        for (; i < n && t[i] >= '0' && t[i] <= '9'; ++i)
            if (exponent < 100000) exponent = exponent * 10 + (t[i] - '0');
        if (i == digits_start) return false;
        if (negative) exponent = -exponent;
    }
    if (i != n) return false;
    const long lead = int_digits > 0 ? int_digits - 1 : -(frac_zeros + 1);
    magnitude = int(std::clamp(lead + exponent, -100000L, 100000L));
    return true;
}

}  // namespace

bool parse_float(std::string_view token, float& out) {
    int magnitude = 0;
    if (!float_syntax(token, magnitude)) return false;
    if (token[0] == '+') token.remove_prefix(1);  // from_chars takes no '+'
    double value = 0.0;
    const char* first = token.data();
    const char* last = first + token.size();
    auto [ptr, ec] = std::from_chars(first, last, value);
    if (ptr != last) return false;
    if (ec == std::errc::result_out_of_range) {
        // Underflow (1e-400) is a zero for our purposes; overflow is an error.
        if (magnitude > 0) return false;
        value = 0.0;
    } else if (ec != std::errc()) {
        return false;
    }
    if (!std::isfinite(value) || std::fabs(value) > double(3.4028234663852886e38)) return false;
    out = float(value);
    return true;
}

bool is_float(std::string_view token) {
    int magnitude = 0;
    if (!float_syntax(token, magnitude)) return false;
    // Below 10^38 a well-formed number always fits a float; only near FLT_MAX is a conversion needed.
    if (magnitude < 38) return true;
    float unused = 0.0f;
    return parse_float(token, unused);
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

int line_int(long line) {
    return line > INT_MAX ? INT_MAX : int(line);
}

}  // namespace lucerna::text
