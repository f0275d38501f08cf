// Texture statements of MTL files: `map_Kd [options] file name [options]`. Options may come before or after the file
// name (Blender 4 writes `map_Bump file.png -bm 1.000000`), file names may contain spaces.
#include <algorithm>
#include <array>
#include <string_view>
#include <vector>

#include "assets/mtl_parser.hpp"
#include "assets/text_scan.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

struct Token {
    std::string_view text;
    std::size_t begin = 0;  // offset in the statement's arguments
};

std::vector<Token> tokenize(std::string_view args) {
    std::vector<Token> tokens;
    std::string_view rest = args;
    for (;;) {
        std::string_view t = text::next_token(rest);
        if (t.empty()) break;
        tokens.push_back({t, std::size_t(t.data() - args.data())});
    }
    return tokens;
}

// Reads the options of one texture statement, consuming tokens from `i`.
class OptionReader {
public:
    OptionReader(const std::vector<Token>& tokens, const std::string& file, int line)
        : tokens_(tokens), file_(file), line_(line) {}

    float number(std::size_t& i, std::string_view option) const {
        float value = 0.0f;
        if (i >= tokens_.size() || !text::parse_float(tokens_[i].text, value))
            throw Error(file_, line_, std::string(option) + " expects a number, got " + got(i));
        ++i;
        return value;
    }

    // One required number and up to `extra` optional ones (`-s u [v [w]]`); missing ones keep `values`' defaults.
    void numbers(std::size_t& i, std::string_view option, std::array<float, 3>& values, std::size_t extra) const {
        values[0] = number(i, option);
        for (std::size_t k = 1; k <= extra && i < tokens_.size(); ++k) {
            float v = 0.0f;
            if (!text::parse_float(tokens_[i].text, v)) break;
            values[k] = v;
            ++i;
        }
    }

    bool on_off(std::size_t& i, std::string_view option) const {
        if (i < tokens_.size()) {
            if (text::iequals(tokens_[i].text, "on")) return ++i, true;
            if (text::iequals(tokens_[i].text, "off")) return ++i, false;
        }
        throw Error(file_, line_, std::string(option) + " expects on or off, got " + got(i));
    }

    std::string_view word(std::size_t& i, std::string_view option) const {
        if (i >= tokens_.size()) throw Error(file_, line_, std::string(option) + " expects a value");
        return tokens_[i++].text;
    }

private:
    std::string got(std::size_t i) const {
        return i < tokens_.size() ? "'" + text::printable(tokens_[i].text) + "'" : "the end of the line";
    }

    const std::vector<Token>& tokens_;
    const std::string& file_;
    int line_;
};

bool is_option(std::string_view t) {
    // "-0.5" is a value, not an option; options start with a letter.
    return t.size() > 1 && t[0] == '-' && ((t[1] >= 'a' && t[1] <= 'z') || (t[1] >= 'A' && t[1] <= 'Z'));
}

TextureMap parse(const std::string& args, const std::string& file, int line, const std::filesystem::path& base_dir,
                 Diagnostics* diagnostics) {
    TextureMap map;
    map.line = line;
    const std::vector<Token> tokens = tokenize(args);
    const OptionReader reader(tokens, file, line);
    std::vector<std::size_t> name_tokens;

    for (std::size_t i = 0; i < tokens.size();) {
        const std::string_view t = tokens[i].text;
        if (!is_option(t)) {
            name_tokens.push_back(i++);
            continue;
        }
        ++i;
        std::array<float, 3> values{1.0f, 1.0f, 1.0f};
        if (text::iequals(t, "-s")) {
            reader.numbers(i, t, values, 2);
            map.scale = {values[0], values[1]};
        } else if (text::iequals(t, "-o")) {
            values = {0.0f, 0.0f, 0.0f};
            reader.numbers(i, t, values, 2);
            map.offset = {values[0], values[1]};
        } else if (text::iequals(t, "-t")) {
            reader.numbers(i, t, values, 2);  // turbulence: parsed, not used
        } else if (text::iequals(t, "-bm")) {
            map.bump_multiplier = reader.number(i, t);
        } else if (text::iequals(t, "-boost") || text::iequals(t, "-texres")) {
            reader.number(i, t);
        } else if (text::iequals(t, "-mm")) {
            reader.numbers(i, t, values, 1);  // base [gain]
        } else if (text::iequals(t, "-clamp")) {
            map.clamp = reader.on_off(i, t);
        } else if (text::iequals(t, "-blendu") || text::iequals(t, "-blendv") || text::iequals(t, "-cc")) {
            reader.on_off(i, t);
        } else if (text::iequals(t, "-imfchan")) {
            const std::string_view c = reader.word(i, t);
            if (c.size() != 1 || std::string_view("rgbmlz").find(c[0]) == std::string_view::npos)
                throw Error(file, line, "-imfchan expects one of r g b m l z, got '" + text::printable(c) + "'");
            map.imfchan = std::string(c);
        } else if (text::iequals(t, "-type") || text::iequals(t, "-colorspace")) {
            reader.word(i, t);  // reflection map type / colour space extension: parsed, not used
        } else if (diagnostics) {
            diagnostics->warn(file, line, "unknown texture option '" + text::printable(t) + "' skipped");
        }
    }

    if (!name_tokens.empty()) {
        // Contiguous name tokens keep their original spacing; a name split by options is joined with one space.
        const bool contiguous = name_tokens.back() - name_tokens.front() + 1 == name_tokens.size();
        if (contiguous) {
            const Token& first = tokens[name_tokens.front()];
            const Token& last = tokens[name_tokens.back()];
            map.name = args.substr(first.begin, last.begin + last.text.size() - first.begin);
        } else {
            for (std::size_t k : name_tokens) {
                if (!map.name.empty()) map.name += ' ';
                map.name += tokens[k].text;
            }
        }
        std::replace(map.name.begin(), map.name.end(), '\\', '/');
        map.path = diagnostics ? find_asset(map.name, base_dir, file, line, *diagnostics)
                               : resolve_asset_path(map.name, base_dir);
    }
    return map;
}

}  // namespace

std::string resolve_asset_path(const std::string& name, const std::filesystem::path& base_dir) {
    std::string clean = name;
    std::replace(clean.begin(), clean.end(), '\\', '/');
    const std::filesystem::path p(clean);
    if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
    return (base_dir / p).lexically_normal().string();
}

std::string find_asset(const std::string& name, const std::filesystem::path& base_dir, const std::string& file,
                       int line, Diagnostics& diagnostics) {
    const std::string path = resolve_asset_path(name, base_dir);
    std::error_code ec;
    if (name.empty() || std::filesystem::exists(path, ec)) return path;
    const std::filesystem::path file_name = std::filesystem::path(path).filename();
    if (file_name.empty()) return path;
    const std::string here = resolve_asset_path(file_name.string(), base_dir);
    if (here == path || !std::filesystem::is_regular_file(here, ec)) return path;
    diagnostics.warn(file, line,
                     "'" + name + "' not found; using '" + here + "' (the same name next to " +
                         std::filesystem::path(file).filename().string() + ")");
    return here;
}

TextureMap parse_texture_statement(const std::string& args, const std::string& file, int line,
                                   const std::filesystem::path& base_dir) {
    return parse(args, file, line, base_dir, nullptr);
}

TextureMap parse_texture_statement(const std::string& args, const std::string& file, int line,
                                   const std::filesystem::path& base_dir, Diagnostics& diagnostics) {
    return parse(args, file, line, base_dir, &diagnostics);
}

}  // namespace lucerna
