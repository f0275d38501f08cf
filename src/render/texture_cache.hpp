#pragma once
// GPU textures cached by (path, colour space). Missing or corrupt files give the placeholder (magenta checker) and a
// warning, once per path. Paths starting with "builtin:" name images registered in code (the demo scene's).
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "assets/material.hpp"
#include "core/diagnostics.hpp"
#include "core/image.hpp"
#include "gl/texture.hpp"

namespace lucerna {

enum class ColorSpace { Srgb, Linear };

struct CachedTexture {
    gl::Texture texture;
    bool loaded = false;  // false: this is the placeholder standing in for a missing file
    BumpKind bump_kind = BumpKind::Unknown;
    int width = 0, height = 0;
};

class TextureCache {
public:
    TextureCache();
    // The texture for `path`, loading it on first use. Never null.
    const CachedTexture& get(const std::string& path, ColorSpace space, Diagnostics& diagnostics);
    // Registers an in-memory image under a name ("builtin:bricks_normal"), replacing any earlier one.
    void add(const std::string& name, Image image);
    bool contains(const std::string& name) const;  // a registered in-memory image
    std::size_t size() const { return textures_.size(); }
    float anisotropy = 8.0f;

private:
    CachedTexture make(const Image& image, ColorSpace space, const std::string& name) const;
    std::map<std::pair<std::string, ColorSpace>, std::unique_ptr<CachedTexture>> textures_;
    std::map<std::string, Image> builtin_;
};

}  // namespace lucerna
