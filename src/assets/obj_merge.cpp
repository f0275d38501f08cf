#include "assets/obj_merge.hpp"

#include <algorithm>
#include <iterator>
#include <string_view>

#include "assets/big_arrays.hpp"

namespace lucerna::obj {

namespace {

// Statements of the OBJ format (free-form geometry, rendering attributes) and common extensions that a triangle
// renderer ignores: "not supported" rather than "unknown".
constexpr std::string_view kUnsupported[] = {
    "vp",     "cstype", "deg",        "bmat",      "step", "curv",  "curv2", "surf",  "parm",     "trim",     "hole",
    "scrv",   "sp",     "end",        "con",       "mg",   "ctech", "stech", "bevel", "c_interp", "d_interp", "lod",
    "maplib", "usemap", "shadow_obj", "trace_obj", "call", "csh",   "res",   "vw",    "t"};

constexpr std::size_t kMaxListedUnknown = 10;

std::string times(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

struct Repeated {
    int line = 0;
    std::string message;
    std::size_t count = 0;
    void add(int at, std::string text) {
        if (count++ == 0) {
            line = at;
            message = std::move(text);
        }
    }
    void emit(const std::string& name, Diagnostics& d) const {
        if (count)
            d.warn(name, line, message + (count > 1 ? " (" + times(count, "time", "times") + ", first one here)" : ""));
    }
};

// Appends src to dst, which is to hold `total` elements in the end: the first chunk's array is taken over, and grown
// once if it has no room for the rest.
template <typename T>
void append(HugeVector<T>& dst, HugeVector<T>& src, std::size_t total) {
    if (dst.empty()) {
        dst.swap(src);
        reserve_huge(dst, total);
    } else {
        dst.insert(dst.end(), src.begin(), src.end());
    }
    HugeVector<T>().swap(src);
}

}  // namespace

Geometry merge_chunks(std::vector<Chunk> chunks, const std::string& name, Diagnostics& diagnostics) {
    Geometry g;
    std::size_t base[3] = {0, 0, 0};  // v, vt, vn defined before the chunk
    int line_offset = 0;
    std::int32_t material = kInheritMaterial;  // global usemtl index of the running state
    std::uint32_t group = 0;  // before any `s` (whether a group 0 face is flat depends on the file having any `s`)
    Tally dropped, polygons, lines_points;
    std::vector<std::pair<std::string, Tally>> unknown;
    Repeated bad_relative[3];
    static const char* kinds[] = {"vertex", "texture coordinate", "normal"};
    static const char* consequence[] = {"; face dropped", "; the corner gets no texture coordinates",
                                        "; its normal is computed"};

    std::size_t totals[3] = {0, 0, 0};  // numbers of each kind in all chunks
    for (const Chunk& c : chunks) {
        totals[0] += c.positions.size();
        totals[1] += c.texcoords.size();
        totals[2] += c.normals.size();
    }
    for (Chunk& c : chunks) {
        for (const Note& n : c.notes) {
            if (n.severity == Severity::Info)
                diagnostics.info(name, n.line + line_offset, n.message);
            else
                diagnostics.warn(name, n.line + line_offset, n.message);
        }
        // Relative indices: entries are in corner order, faces too.
        std::size_t f = 0;
        for (const Relative& r : c.relative) {
            while (f < c.faces.size() && std::size_t(c.faces[f].corner_end) * 3 <= r.slot) ++f;
            Corner& corner = c.corners[r.slot / 3];
            const int kind = int(r.slot % 3);
            std::int32_t& value = kind == 0 ? corner.v : kind == 1 ? corner.vt : corner.vn;
            const long defined = long(base[kind]) + long(r.defined_before);
            const long absolute = defined + long(value);
            if (absolute < 0) {
                const int line = f < c.faces.size() ? c.faces[f].line + line_offset : 0;
                bad_relative[kind].add(line, std::string("f: relative ") + kinds[kind] + " index " +
                                                 std::to_string(value) + " points before the first " + kinds[kind] +
                                                 " (" + std::to_string(defined) + " defined so far)" +
                                                 consequence[kind]);
                value = kind == 0 ? kBadIndex : kNoIndex;
                ++g.bad_relative;
                ++c.bad_relative;
            } else {
                value = std::int32_t(absolute);
            }
        }
        std::vector<Relative>().swap(c.relative);

        const auto usemtl_base = std::int32_t(g.usemtls.size());
        for (Face& face : c.faces) {
            face.line += line_offset;
            if (face.material == kInheritMaterial)
                face.material = material;
            else
                face.material += usemtl_base;
            if (face.group == kInherit) face.group = group;
        }
        if (!c.usemtls.empty()) material = usemtl_base + std::int32_t(c.usemtls.size()) - 1;
        if (!c.faces.empty()) group = c.faces.back().group;
        // The state after the chunk's last statement (a trailing usemtl or s with no face after it).
        if (c.last_group != kInherit) group = c.last_group;
        for (Statement& s : c.usemtls) {
            s.line += line_offset;
            g.usemtls.push_back(std::move(s));
        }
        for (Statement& s : c.mtllibs) {
            s.line += line_offset;
            g.mtllibs.push_back(std::move(s));
        }
        std::vector<Statement>().swap(c.usemtls);
        dropped.merge(c.dropped_faces, line_offset);
        polygons.merge(c.polygons, line_offset);
        lines_points.merge(c.lines_points, line_offset);
        for (const auto& entry : c.unknown) {  // (no structured binding: clang 14 cannot capture one)
            const std::string& keyword = entry.first;
            auto it = std::find_if(unknown.begin(), unknown.end(), [&](auto& u) { return u.first == keyword; });
            if (it == unknown.end()) {
                unknown.emplace_back(keyword, Tally{});
                it = std::prev(unknown.end());
            }
            it->second.merge(entry.second, line_offset);
        }
        g.smoothing_statements |= c.smoothing_statements;
        g.faces += c.faces.size();
        base[0] += c.positions.size() / 3;
        base[1] += c.texcoords.size() / 2;
        base[2] += c.normals.size() / 3;
        append(g.positions, c.positions, totals[0]);
        append(g.texcoords, c.texcoords, totals[1]);
        append(g.normals, c.normals, totals[2]);
        line_offset += c.lines;
        g.chunks.push_back(std::move(c));
    }
    for (const Repeated& r : bad_relative) r.emit(name, diagnostics);
    g.dropped_faces = dropped.count;
    g.lines_points = lines_points.count;
    if (dropped.count)
        diagnostics.warn(name, dropped.line,
                         times(dropped.count, "face", "faces") + " with fewer than 3 vertices dropped" +
                             (dropped.count > 1 ? " (first one here)" : ""));
    if (polygons.count)
        diagnostics.info(name, polygons.line,
                         times(polygons.count, "face", "faces") + " with more than 3 vertices triangulated" +
                             (polygons.count > 1 ? " (first one here)" : ""));
    if (lines_points.count)
        diagnostics.warn(name, lines_points.line,
                         times(lines_points.count, "line/point element", "line/point elements") +
                             " ignored (only faces are rendered)");
    std::sort(unknown.begin(), unknown.end(), [](auto& a, auto& b) { return a.second.line < b.second.line; });
    std::size_t listed = 0, unlisted = 0;
    for (const auto& [keyword, t] : unknown) {
        const bool known =
            std::find(std::begin(kUnsupported), std::end(kUnsupported), keyword) != std::end(kUnsupported);
        if (!known && listed >= kMaxListedUnknown) {
            unlisted += t.count;
            continue;
        }
        if (!known) ++listed;
        diagnostics.warn(
            name, t.line,
            (known ? "'" + keyword + "' is not supported; ignored" : "unknown statement '" + keyword + "' ignored") +
                (t.count > 1 ? " (" + std::to_string(t.count) + " statements, first one here)" : ""));
    }
    if (unlisted)
        diagnostics.warn(name, 0,
                         times(unlisted, "more statement", "more statements") + " with other unknown keywords ignored");
    return g;
}

}  // namespace lucerna::obj
