// The OBJ statement parser. Hot path: `v`/`vt`/`vn` numbers through std::from_chars and face indices parsed by hand,
// straight out of the caller's buffer; only continued (`\`) lines are copied.
#include "assets/obj_parse.hpp"

#include <charconv>
#include <cstring>

#include "assets/text_scan.hpp"

namespace lucerna::obj {

namespace {

using text::is_blank;

constexpr std::size_t kReleaseEvery = std::size_t(8) << 20;

enum class Num { Ok, End, Bad };

class Parser {
public:
    explicit Parser(Chunk& out) : c_(out) {}

    void run(const char* text, std::size_t size, void (*release)(const char*, void*), void* release_arg) {
        const char* p = text;
        const char* end = text + size;
        const char* nl = nullptr;  // the next '\n' at or after p (end when none): found once per '\n', not per line
        const char* released = text;
        while (p < end) {
            if (!nl || nl < p) {
                nl = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
                if (!nl) nl = end;
            }
            const char* e = nl;
            const char* next = nl < end ? nl + 1 : end;
            if (const void* cr = std::memchr(p, '\r', std::size_t(nl - p))) {
                e = static_cast<const char*>(cr);
                next = e + 1 == nl ? nl + 1 : e + 1;  // "\r\n" is one line ending, a lone '\r' is one too
            }
            const int line = ++c_.lines;
            if (e > p && e[-1] == '\\') {
                p = continued(p, e, next, end, nl);
                statement(joined_.data(), joined_.data() + joined_.size(), line);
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
    // Joins a line ending in `\` with the lines that follow (the backslash and line ending become a space).
    const char* continued(const char* p, const char* e, const char* next, const char* end, const char*& nl) {
        joined_.assign(p, std::size_t(e - 1 - p));
        joined_ += ' ';
        p = next;
        while (p < end) {
            if (nl < p) {
                nl = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
                if (!nl) nl = end;
            }
            e = nl;
            next = nl < end ? nl + 1 : end;
            if (const void* cr = std::memchr(p, '\r', std::size_t(nl - p))) {
                e = static_cast<const char*>(cr);
                next = e + 1 == nl ? nl + 1 : e + 1;
            }
            ++c_.lines;
            const bool more = e > p && e[-1] == '\\';
            joined_.append(p, std::size_t((more ? e - 1 : e) - p));
            p = next;
            if (!more) break;
            joined_ += ' ';
        }
        return p;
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

    // One number of a v/vt/vn line; `token` is set to the text read.
    static Num number(const char*& s, const char* e, float& out, std::string_view& token) {
        s = skip_blanks(s, e);
        if (s == e || *s == '#') return Num::End;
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
    void vector(const char* s, const char* e, int line, std::vector<float>& dst, int required, int stored,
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
        dst.insert(dst.end(), v, v + stored);
    }

    // [+-]digits into an int; false for anything else (empty, overflow).
    static bool index(const char*& s, const char* e, std::int64_t& out) {
        bool negative = false;
        if (s < e && (*s == '-' || *s == '+')) negative = *s++ == '-';
        const char* b = s;
        std::int64_t v = 0;
        while (s < e && *s >= '0' && *s <= '9') {
            v = v * 10 + (*s++ - '0');
            if (v > INT32_MAX) return false;
        }
        if (s == b) return false;
        out = negative ? -v : v;
        return true;
    }

    // v, v/vt, v//vn or v/vt/vn; 1-based or negative (relative to the elements defined so far).
    bool corner(const char* s, const char* t, int line) {
        std::int32_t idx[3] = {kNoIndex, kNoIndex, kNoIndex};
        const char* b = s;
        for (int k = 0; k < 3; ++k) {
            const bool optional = k == 1 && s < t && *s == '/';  // "v//vn"
            if (!optional) {
                std::int64_t value = 0;
                if (!index(s, t, value)) return bad_corner(b, t, line);
                if (value == 0) {
                    static const char* kinds[] = {"vertex", "texture coordinate", "normal"};
                    note(line,
                         std::string("f: ") + kinds[k] + " index 0 is invalid (OBJ indices start at 1); face dropped");
                    return false;
                }
                if (value > 0) {
                    idx[k] = std::int32_t(value - 1);
                } else {
                    idx[k] = std::int32_t(value);
                    const std::size_t count = k == 0   ? c_.positions.size() / 3
                                              : k == 1 ? c_.texcoords.size() / 2
                                                       : c_.normals.size() / 3;
                    c_.relative.push_back(
                        {std::uint32_t(c_.corners.size() * 3 + std::size_t(k)), std::uint32_t(count)});
                }
            }
            if (s == t) break;
            if (*s != '/' || k == 2) return bad_corner(b, t, line);
            ++s;
            if (s == t) return bad_corner(b, t, line);  // "1/" or "1/2/"
        }
        c_.corners.push_back({idx[0], idx[1], idx[2]});
        return true;
    }

    bool bad_corner(const char* b, const char* t, int line) {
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
            const char* t = token_end(s, e);
            if (!corner(s, t, line)) {
                c_.corners.resize(first);
                c_.relative.resize(relative);
                return;
            }
            s = t;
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
