#include "assets/obj_scan.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <string_view>

#include "assets/text_scan.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

// Statements of the OBJ format (free-form geometry, rendering attributes) and tinyobjloader extensions that a
// triangle renderer ignores; reported once per file.
constexpr std::string_view kUnsupported[] = {
    "vp",     "cstype", "deg",        "bmat",      "step", "curv",  "curv2", "surf",  "parm",     "trim",     "hole",
    "scrv",   "sp",     "end",        "con",       "mg",   "ctech", "stech", "bevel", "c_interp", "d_interp", "lod",
    "maplib", "usemap", "shadow_obj", "trace_obj", "call", "csh",   "res",   "vw",    "t"};

constexpr std::size_t kMaxListedUnknown = 10;

enum Kind { kPosition = 0, kTexcoord = 1, kNormal = 2 };
constexpr const char* kKindName[] = {"vertex", "texture coordinate", "normal"};
constexpr const char* kKindStatement[] = {"v", "vt", "vn"};

class Scanner {
public:
    Scanner(const std::string& name, Diagnostics& diagnostics) : name_(name), diag_(diagnostics) {}

    ObjScan run(std::istream& in) {
        text::LineReader reader(in);
        std::string_view raw;
        while (reader.next(raw)) {
            line_ = text::line_int(reader.line_number());
            statement(text::trim(raw));
        }
        scan_.bytes = reader.bytes_read();
        scan_.positions = count_[kPosition];
        scan_.texcoords = count_[kTexcoord];
        scan_.normals = count_[kNormal];
        check_forward_references();
        report();
        return std::move(scan_);
    }

private:
    struct Tally {
        int line = 0;
        std::size_t count = 0;
    };

    void statement(std::string_view s) {
        if (s.empty() || s[0] == '#') return;
        std::string_view args = s;
        const std::string_view keyword = text::next_token(args);
        if (keyword == "v")
            vector_statement(args, kPosition, 3);
        else if (keyword == "vt")
            vector_statement(args, kTexcoord, 1);
        else if (keyword == "vn")
            vector_statement(args, kNormal, 3);
        else if (keyword == "f")
            face(args);
        else if (keyword == "l" || keyword == "p") {
            ++scan_.lines_and_points;
            tally(lines_points_);
        } else if (keyword == "s")
            scan_.smoothing_statements = true;
        else if (keyword == "usemtl")
            usemtl(args);
        else if (keyword == "mtllib")
            scan_.mtllibs.push_back({std::string(text::trim(args)), line_});
        else if (keyword == "g" || keyword == "o")
            return;
        else if (keyword == "t")
            tag(args);
        else
            other(keyword);
    }

    // v x y z [w | r g b], vt u [v [w]], vn x y z: the first `required` values must be there, all must be numbers.
    void vector_statement(std::string_view args, Kind kind, std::size_t required) {
        std::size_t n = 0;
        for (;;) {
            const std::string_view t = text::next_token(args);
            if (t.empty() || t[0] == '#') break;
            if (!text::is_float(t))
                throw Error(name_, line_,
                            std::string(kKindStatement[kind]) + ": '" + text::printable(t) +
                                "' is not a valid (finite) number");
            ++n;
        }
        if (n < required)
            throw Error(name_, line_,
                        std::string(kKindStatement[kind]) + " needs " + std::to_string(required) +
                            (required == 1 ? " number" : " numbers") + ", got " + std::to_string(n));
        ++count_[kind];
    }

    void face(std::string_view args) {
        std::size_t corners = 0;
        for (;;) {
            const std::string_view t = text::next_token(args);
            if (t.empty()) break;
            corner(t);
            if (++corners > kMaxFaceVertices)
                throw Error(name_, line_,
                            "face has more than " + std::to_string(kMaxFaceVertices) + " vertices (not supported)");
        }
        if (corners < 3) {
            ++scan_.dropped_faces;
            tally(dropped_);
            return;
        }
        ++scan_.faces;
        scan_.expected_triangles += corners - 2;
        if (corners > 3) tally(polygons_);
    }

    // v, v/vt, v//vn or v/vt/vn, as 1-based or negative (relative) indices.
    void corner(std::string_view t) {
        std::array<std::string_view, 3> parts{};
        std::size_t count = 0;
        std::size_t start = 0;
        for (std::size_t i = 0; i <= t.size(); ++i) {
            if (i < t.size() && t[i] != '/') continue;
            if (count == 3) bad_corner(t);
            parts[count++] = t.substr(start, i - start);
            start = i + 1;
        }
        if (parts[0].empty()) bad_corner(t);
        if (count == 2 && parts[1].empty()) bad_corner(t);  // "1/"
        if (count == 3 && parts[2].empty()) bad_corner(t);  // "1/2/" or "1//"
        index(parts[0], kPosition, t);
        if (count >= 2 && !parts[1].empty()) index(parts[1], kTexcoord, t);
        if (count == 3) index(parts[2], kNormal, t);
    }

    [[noreturn]] void bad_corner(std::string_view t) const {
        throw Error(name_, line_,
                    "f: malformed vertex reference '" + text::printable(t) + "' (expected v, v/vt, v//vn or v/vt/vn)");
    }

    void index(std::string_view part, Kind kind, std::string_view corner_text) {
        int value = 0;
        if (!text::parse_int(part, value)) bad_corner(corner_text);
        const char* what = kKindName[kind];
        if (value == 0)
            throw Error(name_, line_, std::string("f: ") + what + " index 0 is invalid (OBJ indices start at 1)");
        if (value < 0) {
            // Relative: -1 is the latest element defined above this line.
            if (-long(value) > count_[kind])
                throw Error(name_, line_,
                            std::string("f: relative ") + what + " index " + std::to_string(value) +
                                " points before the first " + what + " (" + std::to_string(count_[kind]) +
                                " defined so far)");
            return;
        }
        // Positive indices may refer to elements defined further down (tinyobjloader allows it): check at the end.
        if (value > max_index_[kind]) {
            max_index_[kind] = value;
            max_line_[kind] = line_;
        }
    }

    void check_forward_references() const {
        for (int k = 0; k < 3; ++k) {
            if (max_index_[k] <= count_[k]) continue;
            throw Error(name_, max_line_[k],
                        std::string("f: ") + kKindName[k] + " index " + std::to_string(max_index_[k]) +
                            " is out of range (the file defines " + std::to_string(count_[k]) + " " +
                            kKindStatement[k] + " statements)");
        }
    }

    void usemtl(std::string_view args) {
        // tinyobjloader takes the first token as the name.
        const std::string name(text::next_token(args));
        for (const auto& u : scan_.usemtls)
            if (u.text == name) return;
        scan_.usemtls.push_back({name, line_});
    }

    // t name ints/reals/strings values...: tinyobjloader allocates what the counts say, so they must match the line.
    void tag(std::string_view args) {
        text::next_token(args);  // tag name
        const std::string_view sizes = text::next_token(args);
        long declared = 0;
        std::size_t start = 0;
        for (std::size_t i = 0; i <= sizes.size(); ++i) {
            if (i < sizes.size() && sizes[i] != '/') continue;
            int n = 0;
            if (text::parse_int(sizes.substr(start, i - start), n) && n > 0) declared += n;
            start = i + 1;
        }
        long present = 0;
        while (!text::next_token(args).empty()) ++present;
        if (declared > present)
            throw Error(name_, line_,
                        "t: declares " + std::to_string(declared) + " values but has " + std::to_string(present));
        other("t");
    }

    void other(std::string_view keyword) {
        const bool known =
            std::find(std::begin(kUnsupported), std::end(kUnsupported), keyword) != std::end(kUnsupported);
        auto it = skipped_.find(text::printable(keyword));
        if (it == skipped_.end()) {
            if (!known && unknown_listed_ >= kMaxListedUnknown) {
                ++unlisted_;
                return;
            }
            if (!known) ++unknown_listed_;
            it = skipped_.emplace(text::printable(keyword), Tally{line_, 0}).first;
        }
        ++it->second.count;
    }

    void tally(Tally& t) const {
        if (t.count++ == 0) t.line = line_;
    }

    static std::string times(std::size_t n, const char* one, const char* many) {
        return std::to_string(n) + " " + (n == 1 ? one : many);
    }

    void report() {
        if (dropped_.count)
            diag_.warn(name_, dropped_.line,
                       times(dropped_.count, "face", "faces") + " with fewer than 3 vertices dropped" +
                           (dropped_.count > 1 ? " (first one here)" : ""));
        if (polygons_.count)
            diag_.warn(name_, polygons_.line,
                       times(polygons_.count, "face", "faces") + " with more than 3 vertices triangulated" +
                           (polygons_.count > 1 ? " (first one here)" : ""));
        if (lines_points_.count)
            diag_.warn(name_, lines_points_.line,
                       times(lines_points_.count, "line/point element", "line/point elements") +
                           " ignored (only faces are rendered)");
        std::vector<std::pair<std::string, Tally>> skipped(skipped_.begin(), skipped_.end());
        std::sort(skipped.begin(), skipped.end(), [](auto& a, auto& b) { return a.second.line < b.second.line; });
        for (const auto& [keyword, t] : skipped) {
            const bool known =
                std::find(std::begin(kUnsupported), std::end(kUnsupported), keyword) != std::end(kUnsupported);
            diag_.warn(name_, t.line,
                       (known ? "'" + keyword + "' is not supported; ignored"
                              : "unknown statement '" + keyword + "' ignored") +
                           (t.count > 1 ? " (" + std::to_string(t.count) + " statements, first one here)" : ""));
        }
        if (unlisted_)
            diag_.warn(name_, 0,
                       times(unlisted_, "more statement", "more statements") + " with other unknown keywords ignored");
    }

    const std::string& name_;
    Diagnostics& diag_;
    ObjScan scan_;
    int line_ = 0;
    long count_[3] = {0, 0, 0};
    long max_index_[3] = {0, 0, 0};
    int max_line_[3] = {0, 0, 0};
    Tally dropped_, polygons_, lines_points_;
    std::map<std::string, Tally> skipped_;
    std::size_t unknown_listed_ = 0;
    std::size_t unlisted_ = 0;
};

}  // namespace

ObjScan scan_obj(std::istream& in, const std::string& name, Diagnostics& diagnostics) {
    Scanner scanner(name, diagnostics);
    ObjScan scan = scanner.run(in);
    return scan;
}

}  // namespace lucerna
