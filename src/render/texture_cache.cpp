#include "render/texture_cache.hpp"

#include "assets/image_io.hpp"

namespace lucerna {

TextureCache::TextureCache() = default;

void TextureCache::add(const std::string& name, Image image) {
    auto& stored = builtin_[name];
    stored = std::move(image);
    // Textures already made from an older image under this name are re-made in place, so materials holding a
    // pointer to them stay valid and see the new image.
    for (ColorSpace space : {ColorSpace::Srgb, ColorSpace::Linear})
        if (auto it = textures_.find({name, space}); it != textures_.end()) {
            *it->second = make(stored, space, name);
            it->second->loaded = true;
            if (space == ColorSpace::Linear) it->second->bump_kind = classify_bump_image(stored);
        }
}

bool TextureCache::contains(const std::string& name) const {
    return builtin_.count(name) != 0;
}

CachedTexture TextureCache::make(const Image& image, ColorSpace space, const std::string& name) const {
    CachedTexture t;
    t.texture = gl::Texture(
        gl::TextureDesc{.width = image.width,
                        .height = image.height,
                        .internal_format = space == ColorSpace::Srgb ? GLenum(GL_SRGB8_ALPHA8) : GLenum(GL_RGBA8),
                        .levels = 0,
                        .min_filter = GL_LINEAR_MIPMAP_LINEAR,
                        .mag_filter = GL_LINEAR,
                        .wrap = GL_REPEAT,
                        .anisotropy = anisotropy,
                        .debug_name = name.c_str()});
    t.texture.upload(image);
    t.width = image.width;
    t.height = image.height;
    return t;
}

const CachedTexture& TextureCache::get(const std::string& path, ColorSpace space, Diagnostics& diagnostics) {
    auto key = std::make_pair(path, space);
    if (auto it = textures_.find(key); it != textures_.end()) return *it->second;

    std::optional<Image> image;
    if (auto b = builtin_.find(path); b != builtin_.end())
        image = b->second;
    else
        image = load_image(path, diagnostics);  // warns (file named) when missing or corrupt

    auto entry = std::make_unique<CachedTexture>();
    if (image) {
        *entry = make(*image, space, path);
        entry->loaded = true;
        if (space == ColorSpace::Linear) entry->bump_kind = classify_bump_image(*image);
    } else {
        *entry = make(placeholder_image(), space, "placeholder for " + path);
        entry->texture.set_wrap(GL_REPEAT);
    }
    return *textures_.emplace(key, std::move(entry)).first->second;
}

}  // namespace lucerna
