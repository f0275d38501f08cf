// The OBJ statement parser. Hot path: `v`/`vt`/`vn` numbers through std::from_chars and face indices parsed by hand,
// straight out of the caller's buffer; only continued (`\`) lines are copied.
#include "assets/obj_parse.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "assets/text_scan.hpp"

namespace lucerna::obj {

namespace {

using text::is_blank;

constexpr std::size_t kReleaseEvery = std::size_t(8) << 20;

enum class Num { Ok, End, Bad };

// The first '\n' or '\r' in [p, end), or end. Inline and 16 bytes a step: lines are a few dozen bytes, where a call
// to memchr per line costs more than the search.
inline const char* find_line_end(const char* p, const char* end) {
#ifdef __SSE2__
    const __m128i nl = _mm_set1_epi8('\n'), cr = _mm_set1_epi8('\r');
    for (; end - p >= 16; p += 16) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        const int m = _mm_movemask_epi8(_mm_or_si128(_mm_cmpeq_epi8(v, nl), _mm_cmpeq_epi8(v, cr)));
        if (m) return p + __builtin_ctz(unsigned(m));
    }
#endif
    while (p < end && *p != '\n' && *p != '\r') ++p;
    return p;
}

class Parser {
public:
    explicit Parser(Chunk& out) : c_(out) {}

    void run(const char* text, std::size_t size, void (*release)(const char*, void*), void* release_arg) {
        const char* p = text;
        const char* end = text + size;
        reserve(text, size);
        const char* released = text;
        while (p < end) {
            const char* next = nullptr;
            const char* e = line_end(p, end, next);
            const int line = ++c_.lines;
            if (e > p && e[-1] == '\\') {
                p = continued(p, e, next, end);
                statement(joined_.data(), joined_.data() + joined_.size(), line);
            } else if (e == end) {
                // The last line has no ending: copied, so that every line parsed is followed by a byte that ends
                // a number ('\n', '\r' or the string's '\0'), which the digit loops rely on instead of bounds checks.
                joined_.assign(p, std::size_t(e - p));
                statement(joined_.data(), joined_.data() + joined_.size(), line);
                p = next;
            } else {
                statement(p, e, line);
                p = next;
            }
            if (release && std::size_t(p - released) >= kReleaseEvery) {
                release(p, release_arg);
                released = p;
            }
        }
    }

private:
    // The end of the line starting at p ('\n', "\r\n" or a lone '\r'); `next` is where the next line starts.
    const char* line_end(const char* p, const char* end, const char*& next) {
        const char* e = find_line_end(p, end);
        next = e == end ? end : e + 1;
        if (e < end && *e == '\r' && next < end && *next == '\n')
            ++next;  // "\r\n" is one line ending, a lone '\r' is one too
        return e;
    }

    // Joins a line ending in `\` with the lines that follow (the backslash and line ending become a space).
    const char* continued(const char* p, const char* e, const char* next, const char* end) {
        joined_.assign(p, std::size_t(e - 1 - p));
        joined_ += ' ';
        p = next;
        while (p < end) {
            e = line_end(p, end, next);
            ++c_.lines;
            const bool more = e > p && e[-1] == '\\';
            joined_.append(p, std::size_t((more ? e - 1 : e) - p));
            p = next;
            if (!more) break;
            joined_ += ' ';
        }
        return p;
    }

    // Capacity from the statement mix of 16 samples of 4 KiB spread over the text (files often list all v, then all
    // vt, vn and f), so the arrays are not regrown and copied.
    void reserve(const char* text, std::size_t size) {
        constexpr std::size_t kSamples = 16, kSampleBytes = 4096;
        if (size < kSamples * kSampleBytes * 4) return;
        std::size_t v = 0, vt = 0, vn = 0, f = 0, corners = 0, sampled = 0;
        for (std::size_t k = 0; k < kSamples; ++k) {
            const char* p = text + size / kSamples * k;
            const char* end = p + kSampleBytes;
            while (p < end && *p != '\n') ++p;  // to the next line start
            const char* from = p;
            for (; p < end; ++p) {
                // The first sample may start at a '\n' that is the text's first byte: nothing before it to read.
                if (p == text || p[-1] != '\n') continue;
                if (p[0] == 'v') {
                    v += p[1] == ' ';
                    vt += p[1] == 't';
                    vn += p[1] == 'n';
                } else if (p[0] == 'f') {
                    ++f;
                    for (const char* q = p + 1; q < end && *q != '\n'; ++q) corners += q[-1] == ' ' && *q != ' ';
                }
            }
            sampled += std::size_t(p - from);
        }
        if (sampled == 0) return;
        // A margin for what the samples missed: capacity that is never touched costs no memory.
        const double scale = double(size) / double(sampled) * 1.25;
        c_.positions.reserve(std::size_t(double(v) * scale) * 3);
        c_.texcoords.reserve(std::size_t(double(vt) * scale) * 2);
        c_.normals.reserve(std::size_t(double(vn) * scale) * 3);
        c_.faces.reserve(std::size_t(double(f) * scale));
        c_.corners.reserve(std::size_t(double(corners) * scale));
    }

    static const char* skip_blanks(const char* s, const char* e) {
        while (s < e && is_blank(*s)) ++s;
        return s;
    }
    static const char* token_end(const char* s, const char* e) {
        while (s < e && !is_blank(*s)) ++s;
        return s;
    }

    void note(int line, std::string message, Severity severity = Severity::Warning) {
        c_.notes.push_back({line, std::move(message), severity});
    }

    void statement(const char* s, const char* e, int line) {
        s = skip_blanks(s, e);
        if (s == e || *s == '#') return;
        const char* k = s;
        s = token_end(s, e);
        const std::string_view keyword(k, std::size_t(s - k));
        if (keyword.size() == 1) {
            switch (keyword[0]) {
                case 'v':
                    return vector(s, e, line, c_.positions, 3, 3, "v");
                case 'f':
                    return face(s, e, line);
                case 's':
                    return smoothing(s, e, line);
                case 'g':
                case 'o':
                    return;
                case 'l':
                case 'p':
                    c_.lines_points.add(line);
                    return;
                default:
                    break;
            }
        } else if (keyword == "vt") {
            return vector(s, e, line, c_.texcoords, 1, 2, "vt");
        } else if (keyword == "vn") {
            return vector(s, e, line, c_.normals, 3, 3, "vn");
        } else if (keyword == "usemtl") {
            s = skip_blanks(s, e);
            const char* t = token_end(s, e);
            material_ = std::int32_t(c_.usemtls.size());
            c_.usemtls.push_back({std::string(s, std::size_t(t - s)), line});
            return;
        } else if (keyword == "mtllib") {
            c_.mtllibs.push_back({std::string(text::trim(std::string_view(s, std::size_t(e - s)))), line});
            return;
        }
        c_.unknown[text::printable(keyword)].add(line);
    }

    // Clinger's fast path: [-]digits[.digits] with a mantissa up to 2^24 and at most 10 decimals is exact in float
    // arithmetic, so one division gives the correctly rounded value (what from_chars gives). False: not that shape.
    static bool simple_number(const char*& s, const char* e, float& out) {
        static constexpr float kPow10[] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
        const char* p = s;
        const bool negative = *p == '-';
        p += negative;
        std::uint64_t m = 0;
        int digits = 0, decimals = 0;
        // *e ends the digits (see run()), so the loops need no bounds check; 19 digits cannot overflow m.
        const char* first = p;
        for (; unsigned(*p - '0') < 10u; ++p) m = m * 10 + unsigned(*p - '0');
        digits = int(p - first);
        if (*p == '.') {
            const char* dot = ++p;
            for (; unsigned(*p - '0') < 10u; ++p) m = m * 10 + unsigned(*p - '0');
            decimals = int(p - dot);
            digits += decimals;
        }
        if (digits == 0 || digits > 19 || (p < e && !is_blank(*p)) || m > (std::uint64_t(1) << 24) || decimals > 10)
            return false;
        const float v = float(m) / kPow10[decimals];
        out = negative ? -v : v;
        s = p;
        return true;
    }

    // One number of a v/vt/vn line; `token` is set to the text read.
    static Num number(const char*& s, const char* e, float& out, std::string_view& token) {
        s = skip_blanks(s, e);
        if (s == e || *s == '#') return Num::End;
        if (simple_number(s, e, out)) return Num::Ok;
        const char* b = s;
        const char* q = *s == '+' ? s + 1 : s;  // from_chars takes no '+'
        // A digit or '.' first: from_chars would also read "nan", "inf" and "-inf".
        const bool starts_ok =
            q < e && ((*q >= '0' && *q <= '9') || *q == '.' ||
                      (*q == '-' && q == s && q + 1 < e && ((q[1] >= '0' && q[1] <= '9') || q[1] == '.')));
        if (starts_ok) {
            auto [ptr, ec] = std::from_chars(q, e, out);
            if (ptr != q && (ptr == e || is_blank(*ptr))) {
                s = ptr;
                if (ec == std::errc()) return Num::Ok;
                token = std::string_view(b, std::size_t(ptr - b));
                // Out of range: underflow reads as 0, overflow is an error (text::parse_float decides).
                return text::parse_float(token, out) ? Num::Ok : Num::Bad;
            }
        }
        s = token_end(s, e);
        token = std::string_view(b, std::size_t(s - b));
        return Num::Bad;
    }

    // v x y z [w | r g b], vt u [v [w]], vn x y z: `required` values must be there, the first `stored` are kept.
    void vector(const char* s, const char* e, int line, HugeVector<float>& dst, int required, int stored,
                const char* keyword) {
        float v[3] = {0.0f, 0.0f, 0.0f};
        int n = 0;
        for (;;) {
            float x = 0.0f;
            std::string_view token;
            const Num r = number(s, e, x, token);
            if (r == Num::End) break;
            if (r == Num::Bad) {
                note(line, std::string(keyword) + ": '" + text::printable(token) +
                               "' is not a valid (finite) number; read as 0");
                x = 0.0f;
            }
            if (n < stored) v[n] = x;
            ++n;
        }
        if (n < required)
            note(line, std::string(keyword) + " needs " + std::to_string(required) +
                           (required == 1 ? " number" : " numbers") + ", got " + std::to_string(n) +
                           "; missing values read as 0");
        for (int k = 0; k < stored; ++k) dst.push_back(v[k]);
    }

    // v, v/vt, v//vn or v/vt/vn at s (1-based or negative: relative to the elements defined so far); s is left after
    // it. One pass, no tokenising first: this runs for every face corner of the file.
    bool corner(const char*& s, const char* e, int line) {
        std::int32_t idx[3] = {kNoIndex, kNoIndex, kNoIndex};
        const char* b = s;
        for (int k = 0; k < 3; ++k) {
            if (!(k == 1 && *s == '/')) {  // "v//vn" has no vt
                const bool negative = *s == '-';
                if (*s == '-' || *s == '+') ++s;
                const char* d = s;
                std::uint64_t value = 0;
                for (; unsigned(*s - '0') < 10u; ++s) value = value * 10 + unsigned(*s - '0');  // *e ends digits
                if (s == d || s - d > 10 || value > std::uint64_t(INT32_MAX)) return bad_corner(b, e, line);
                if (value == 0) {
                    static const char* kinds[] = {"vertex", "texture coordinate", "normal"};
                    note(line,
                         std::string("f: ") + kinds[k] + " index 0 is invalid (OBJ indices start at 1); face dropped");
                    return false;
                }
                if (!negative) {
                    idx[k] = std::int32_t(value - 1);
                    c_.max_index[k] = std::max(c_.max_index[k], idx[k]);
                } else {
                    idx[k] = -std::int32_t(value);
                    const std::size_t count = k == 0   ? c_.positions.size() / 3
                                              : k == 1 ? c_.texcoords.size() / 2
                                                       : c_.normals.size() / 3;
                    c_.relative.push_back(
                        {std::uint32_t(c_.corners.size() * 3 + std::size_t(k)), std::uint32_t(count)});
                }
            }
            if (s == e || is_blank(*s)) break;
            if (*s != '/' || k == 2) return bad_corner(b, e, line);
            ++s;
            if (s == e || is_blank(*s)) return bad_corner(b, e, line);  // "1/" or "1/2/"
        }
        c_.corners.push_back({idx[0], idx[1], idx[2]});
        return true;
    }

    bool bad_corner(const char* b, const char* e, int line) {
        const char* t = token_end(b, e);
        note(line, "f: malformed vertex reference '" + text::printable(std::string_view(b, std::size_t(t - b))) +
                       "' (expected v, v/vt, v//vn or v/vt/vn); face dropped");
        return false;
    }

    void face(const char* s, const char* e, int line) {
        const std::size_t first = c_.corners.size();
        const std::size_t relative = c_.relative.size();
        for (;;) {
            s = skip_blanks(s, e);
            if (s == e || *s == '#') break;
            if (!corner(s, e, line)) {
                c_.corners.resize(first);
                c_.relative.resize(relative);
                return;
            }
        }
        const std::size_t n = c_.corners.size() - first;
        if (n < 3) {
            c_.dropped_faces.add(line);
            c_.corners.resize(first);
            c_.relative.resize(relative);
            return;
        }
        if (n > 3) c_.polygons.add(line);
        c_.faces.push_back({std::uint32_t(c_.corners.size()), line, material_, group_});
    }

    void smoothing(const char* s, const char* e, int line) {
        c_.smoothing_statements = true;
        s = skip_blanks(s, e);
        const char* t = token_end(s, e);
        const std::string_view token(s, std::size_t(t - s));
        if (token == "off") {
            group_ = c_.last_group = 0;
            return;
        }
        unsigned value = 0;
        auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (token.empty() || ec != std::errc() || ptr != t || value == kInherit) {
            note(line, "s: '" + text::printable(token) + "' is not a smoothing group (a number or off); read as off");
            value = 0;
        }
        group_ = value;
        c_.last_group = value;
    }

    Chunk& c_;
    std::string joined_;
    std::int32_t material_ = kInheritMaterial;
    std::uint32_t group_ = kInherit;
};

// Whether the line ending at text[nl] ('\n') is continued on the next line.
bool continues(const char* text, std::size_t nl) {
    std::size_t e = nl;
    if (e > 0 && text[e - 1] == '\r') --e;
    return e > 0 && text[e - 1] == '\\';
}

}  // namespace

void parse_chunk(const char* text, std::size_t size, Chunk& out, void (*release)(const char*, void*),
                 void* release_arg) {
    Parser(out).run(text, size, release, release_arg);
}

std::vector<std::size_t> chunk_bounds(const char* text, std::size_t size, std::size_t parts) {
    std::vector<std::size_t> bounds{0};
    for (std::size_t k = 1; k < parts; ++k) {
        std::size_t from = std::max(size / parts * k, bounds.back());
        std::size_t cut = size;
        while (from < size) {
            const void* nl = std::memchr(text + from, '\n', size - from);
            if (!nl) break;
            const auto at = std::size_t(static_cast<const char*>(nl) - text);
            if (!continues(text, at)) {
                cut = at + 1;
                break;
            }
            from = at + 1;
        }
        if (cut >= size) break;
        if (cut > bounds.back()) bounds.push_back(cut);
    }
    bounds.push_back(size);
    return bounds;
}

}  // namespace lucerna::obj
