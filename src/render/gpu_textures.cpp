#include "render/gpu_textures.hpp"

namespace lucerna {

namespace {
gl::Texture make_texture(const ImageAsset& image, ColorSpace space, float anisotropy) {
    const std::string name = image.loaded ? image.name : "placeholder for " + image.name;
    gl::Texture t(
        gl::TextureDesc{.width = image.image.width,
                        .height = image.image.height,
                        .internal_format = space == ColorSpace::Srgb ? GLenum(GL_SRGB8_ALPHA8) : GLenum(GL_RGBA8),
                        .levels = 0,
                        .min_filter = GL_LINEAR_MIPMAP_LINEAR,
                        .mag_filter = GL_LINEAR,
                        .wrap = GL_REPEAT,
                        .anisotropy = anisotropy,
                        .debug_name = name.c_str()});
    t.upload(image.image);
    return t;
}
}  // namespace

const gl::Texture& GpuTextures::get(const std::shared_ptr<const ImageAsset>& image, ColorSpace space) {
    Entry& entry = textures_[{image.get(), space}];
    // A different image may have been allocated at a freed one's address: the weak pointer tells them apart.
    const bool same_image = !entry.image.owner_before(image) && !image.owner_before(entry.image);
    if (!entry.texture || !same_image || entry.image.expired() || entry.version != image->version) {
        entry.texture = make_texture(*image, space, anisotropy_);
        entry.image = image;
        entry.version = image->version;
    }
    entry.used = frame_;
    return entry.texture;
}

void GpuTextures::set_anisotropy(float anisotropy) {
    if (anisotropy == anisotropy_) return;
    anisotropy_ = anisotropy;
    for (auto& [key, entry] : textures_)
        if (entry.texture) entry.texture.set_anisotropy(anisotropy_);
}

const gl::Texture* GpuTextures::find(const ImageAsset& image, ColorSpace space) const {
    auto it = textures_.find({&image, space});
    return it == textures_.end() || it->second.image.expired() ? nullptr : &it->second.texture;
}

void GpuTextures::end_frame() {
    std::erase_if(textures_, [this](const auto& item) { return item.second.used != frame_; });
}

}  // namespace lucerna
