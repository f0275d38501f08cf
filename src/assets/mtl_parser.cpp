// MTL reader: the statements Lucerna renders, line numbers on every message, and warnings (not errors) for
// everything else, so files with PBR extensions or exotic statements still load.
#include "assets/mtl_parser.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string_view>

#include "assets/text_scan.hpp"
#include "core/error.hpp"
#include "core/srgb.hpp"

namespace lucerna {

namespace {

// Statements we recognise but do not use; they are reported once per file, like unknown ones.
constexpr std::string_view kIgnored[] = {"Tf",        "Kt",      "map_Ns", "map_Ke", "disp",  "decal", "refl",
                                         "sharpness", "map_aat", "Pr",     "Pm",     "Ps",    "Pc",    "Pcr",
                                         "aniso",     "anisor",  "map_Pr", "map_Pm", "map_Ps"};

enum class Slot { Diffuse, Normal, Specular, Alpha, Ambient };

std::optional<Slot> texture_slot(std::string_view keyword) {
    using text::iequals;
    if (iequals(keyword, "map_Kd")) return Slot::Diffuse;
    if (iequals(keyword, "map_Bump") || iequals(keyword, "bump") || iequals(keyword, "norm")) return Slot::Normal;
    if (iequals(keyword, "map_Ks")) return Slot::Specular;
    if (iequals(keyword, "map_d")) return Slot::Alpha;
    if (iequals(keyword, "map_Ka")) return Slot::Ambient;
    return std::nullopt;
}

std::optional<TextureMap>& slot_of(Material& m, Slot slot) {
    switch (slot) {
        case Slot::Diffuse:
            return m.diffuse_map;
        case Slot::Normal:
            return m.normal_map;
        case Slot::Specular:
            return m.specular_map;
        case Slot::Alpha:
            return m.alpha_map;
        case Slot::Ambient:
            break;
    }
    return m.ambient_map;
}

glm::vec3 srgb_to_linear(glm::vec3 c) {
    return {lucerna::srgb_to_linear(c.r), lucerna::srgb_to_linear(c.g), lucerna::srgb_to_linear(c.b)};
}

// The message of an Error without its "file:line: " prefix.
std::string message_of(const Error& e) {
    const std::string prefix = Error::format(e.file(), e.line(), "");
    const std::string what = e.what();
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

class MtlReader {
public:
    MtlReader(const std::string& file, const std::filesystem::path& base_dir, Diagnostics& diagnostics,
              const MtlOptions& options)
        : file_(file), base_dir_(base_dir), diag_(diagnostics), options_(options) {}

    std::vector<Material> read(std::istream& in) {
        text::LineReader reader(in);
        std::string_view raw;
        while (reader.next(raw)) {
            line_ = text::line_int(reader.line_number());
            statement(text::trim(raw));
        }
        finish();
        std::vector<const Skipped*> skipped;
        for (const auto& entry : skipped_) skipped.push_back(&entry.second);
        std::sort(skipped.begin(), skipped.end(), [](auto* a, auto* b) { return a->line < b->line; });
        for (const Skipped* s : skipped)
            diag_.warn(
                file_, s->line,
                s->message + (s->count > 1 ? " (" + std::to_string(s->count) + " statements, first one here)" : ""));
        return std::move(materials_);
    }

private:
    struct Skipped {
        int line = 0;
        int count = 0;
        std::string message;
    };

    void statement(std::string_view s) {
        if (s.empty() || s[0] == '#') return;
        std::string_view rest = s;
        const std::string_view keyword = text::next_token(rest);
        const std::string_view args = text::trim(rest);
        using text::iequals;

        if (iequals(keyword, "newmtl")) {
            finish();
            current_ = Material{};
            current_->name = std::string(args);
            if (args.empty()) {
                diag_.warn(file_, line_,
                           std::string("newmtl without a name: called '") + kUnnamedMaterial +
                               "' (a usemtl without a name uses it)");
                current_->name = kUnnamedMaterial;
            }
            current_->file = file_;
            current_->line = line_;
            d_line_ = 0;
            ns_line_ = 0;
            return;
        }
        if (!current_) {
            skip(keyword, "'" + text::printable(keyword) + "' before the first newmtl ignored");
            return;
        }
        Material& m = *current_;
        if (iequals(keyword, "Ka"))
            m.ambient = colour(keyword, args, m.ambient);
        else if (iequals(keyword, "Kd"))
            m.diffuse = colour(keyword, args, m.diffuse);
        else if (iequals(keyword, "Ks"))
            m.specular = colour(keyword, args, m.specular);
        else if (iequals(keyword, "Ke"))
            m.emission = colour(keyword, args, m.emission);
        else if (iequals(keyword, "Ns")) {
            if (auto v = number(keyword, args)) {
                m.shininess = *v;
                ns_line_ = line_;
            }
        } else if (iequals(keyword, "Ni")) {
            if (auto v = number(keyword, args)) m.ior = *v;
        } else if (iequals(keyword, "d"))
            dissolve(m, args);
        else if (iequals(keyword, "Tr")) {
            // d wins over Tr whatever the order (as tinyobjloader and most readers have it).
            if (auto v = number(keyword, args); v && d_line_ == 0) m.opacity = opacity(keyword, 1.0f - *v);
        } else if (iequals(keyword, "illum")) {
            if (auto v = integer(keyword, args)) m.illum = *v;
        } else if (auto slot = texture_slot(keyword))
            texture(m, *slot, keyword, args);
        else if (is_ignored(keyword))
            skip(keyword, "'" + std::string(keyword) + "' is not supported; ignored");
        else
            skip(keyword, "unknown statement '" + text::printable(keyword) + "' ignored");
    }

    // Values up to a trailing comment.
    std::vector<std::string_view> values(std::string_view args) const {
        std::vector<std::string_view> out;
        for (;;) {
            std::string_view t = text::next_token(args);
            if (t.empty() || t[0] == '#') break;
            out.push_back(t);
        }
        return out;
    }

    // Malformed values are warned about and the statement is skipped (nullopt).
    std::optional<float> parse(std::string_view keyword, std::string_view token) const {
        float v = 0.0f;
        if (text::parse_float(token, v)) return v;
        diag_.warn(file_, line_,
                   std::string(keyword) + ": '" + text::printable(token) +
                       "' is not a valid (finite) number; statement ignored");
        return std::nullopt;
    }

    std::optional<float> number(std::string_view keyword, std::string_view args) const {
        const auto v = values(args);
        if (v.empty()) {
            diag_.warn(file_, line_, std::string(keyword) + " needs a number; statement ignored");
            return std::nullopt;
        }
        if (v.size() > 1) diag_.warn(file_, line_, std::string(keyword) + ": extra values ignored");
        return parse(keyword, v[0]);
    }

    std::optional<int> integer(std::string_view keyword, std::string_view args) const {
        const auto v = values(args);
        int out = 0;
        if (!v.empty() && text::parse_int(v[0], out)) return out;
        diag_.warn(file_, line_,
                   std::string(keyword) + " needs an integer" +
                       (v.empty() ? std::string() : ", got '" + text::printable(v[0]) + "'") + "; statement ignored");
        return std::nullopt;
    }

    glm::vec3 colour(std::string_view keyword, std::string_view args, glm::vec3 current) {
        const auto v = values(args);
        if (!v.empty() && (text::iequals(v[0], "spectral") || text::iequals(v[0], "xyz"))) {
            skip(keyword, std::string(keyword) + " " + std::string(v[0]) + " colours are not supported; ignored");
            return current;
        }
        if (v.size() != 1 && v.size() < 3) {
            diag_.warn(file_, line_, std::string(keyword) + " needs 1 or 3 numbers (r [g b]); statement ignored");
            return current;
        }
        if (v.size() > 3) diag_.warn(file_, line_, std::string(keyword) + ": extra values ignored");
        const auto r = parse(keyword, v[0]);
        if (!r) return current;
        if (v.size() == 1) return glm::vec3(*r);  // "Kd r" means grey
        const auto g = parse(keyword, v[1]);
        if (!g) return current;
        const auto b = parse(keyword, v[2]);
        if (!b) return current;
        return {*r, *g, *b};
    }

    float opacity(std::string_view keyword, float value) const {
        if (value < 0.0f || value > 1.0f) {
            diag_.warn(file_, line_, std::string(keyword) + " is outside [0, 1]; clamped");
            value = std::clamp(value, 0.0f, 1.0f);
        }
        return value;
    }

    void dissolve(Material& m, std::string_view args) {
        std::string_view rest = args;
        if (text::iequals(text::next_token(rest), "-halo")) args = text::trim(rest);  // halo: parsed, not used
        const auto v = number("d", args);
        if (!v) return;
        d_line_ = line_;
        m.opacity = opacity("d", *v);
        if (m.opacity == 0.0f)
            diag_.warn(file_, line_,
                       "d 0 makes material '" + m.name +
                           "' fully transparent (some exporters write d 0 for opaque materials; a scene file can "
                           "override the opacity)");
    }

    void texture(Material& m, Slot slot, std::string_view keyword, std::string_view args) {
        TextureMap map;
        try {
            map = parse_texture_statement(std::string(args), file_, line_, base_dir_, diag_);
        } catch (const Error& e) {
            diag_.warn(file_, line_, message_of(e) + "; statement ignored");
            return;
        }
        if (map.name.empty()) {
            diag_.warn(file_, line_, std::string(keyword) + " without a file name ignored");
            return;
        }
        auto& target = slot_of(m, slot);
        if (target)
            diag_.warn(file_, line_,
                       std::string(keyword) + " replaces the texture set on line " + std::to_string(target->line));
        target = std::move(map);
    }

    static bool is_ignored(std::string_view keyword) {
        return std::any_of(std::begin(kIgnored), std::end(kIgnored),
                           [&](std::string_view k) { return text::iequals(k, keyword); });
    }

    // Statements we skip are reported once per keyword and file (with a count), not once per line.
    void skip(std::string_view keyword, std::string message) {
        Skipped& s = skipped_[std::string(keyword)];
        if (s.count++ == 0) {
            s.line = line_;
            s.message = std::move(message);
        }
    }

    void finish() {
        if (!current_) return;
        Material& m = *current_;
        // Tiling comes from the diffuse map, else the normal map; the normal factor from the bump map.
        if (const auto& src = m.diffuse_map ? m.diffuse_map : m.normal_map) {
            m.uv_scale = src->scale;
            m.uv_offset = src->offset;
        }
        if (m.normal_map) m.normal_factor = m.normal_map->bump_multiplier;
        if (ns_line_ && m.shininess == 0.0f && m.specular != glm::vec3(0.0f))
            diag_.info(file_, ns_line_,
                       "Ns 0 with a non-zero Ks gives material '" + m.name +
                           "' a flat specular term across its lit side (often written by accident)");
        if (options_.colors == MtlColors::Srgb) {
            m.ambient = srgb_to_linear(m.ambient);
            m.diffuse = srgb_to_linear(m.diffuse);
            m.specular = srgb_to_linear(m.specular);
        }
        if (m.diffuse_map && m.diffuse == glm::vec3(0.0f))
            diag_.warn(
                file_, m.diffuse_map->line,
                "map_Kd of material '" + m.name + "' is multiplied by a zero colour (Kd 0 0 0), so it renders black");
        if (m.specular_map && m.specular == glm::vec3(0.0f))
            diag_.warn(
                file_, m.specular_map->line,
                "map_Ks of material '" + m.name + "' is multiplied by a zero colour (Ks 0 0 0), so it has no effect");
        materials_.push_back(std::move(m));
        current_.reset();
    }

    const std::string& file_;
    const std::filesystem::path& base_dir_;
    Diagnostics& diag_;
    const MtlOptions& options_;
    int line_ = 0;
    int d_line_ = 0;   // line of the current material's `d` (0: none yet)
    int ns_line_ = 0;  // line of its `Ns`
    std::optional<Material> current_;
    std::vector<Material> materials_;
    std::map<std::string, Skipped> skipped_;
};

}  // namespace

const char* to_string(MtlColors colors) {
    return colors == MtlColors::Srgb ? "srgb" : "linear";
}

std::vector<Material> parse_mtl(std::istream& in, const std::string& file, const std::filesystem::path& base_dir,
                                Diagnostics& diagnostics, const MtlOptions& options) {
    const std::size_t first = diagnostics.size();
    std::vector<Material> materials = MtlReader(file, base_dir, diagnostics, options).read(in);
    if (options.strict)
        if (const Diagnostic* w = diagnostics.first_warning(first)) throw Error(w->file, w->line, w->message);
    return materials;
}

}  // namespace lucerna
