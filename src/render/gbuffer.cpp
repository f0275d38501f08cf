#include "render/gbuffer.hpp"

#include "render/gpu_layouts.hpp"

namespace lucerna {

void GBuffer::resize(int width, int height, const gl::Texture& depth, unsigned depth_generation) {
    if (width == width_ && height == height_ && depth.id() == depth_id_ && depth_generation == depth_generation_)
        return;
    width_ = width;
    height_ = height;
    depth_id_ = depth.id();
    depth_generation_ = depth_generation;
    const int n = depth.samples();  // multisampled like the depth it shares
    geometry_ = gl::Framebuffer::create("g-buffer");
    geometry_.add_color(width, height, kAlbedoFormat, "g-buffer albedo + shininess hi", n);
    geometry_.add_color(width, height, kSpecularFormat, "g-buffer specular + shininess lo", n);
    geometry_.add_color(width, height, kNormalFormat, "g-buffer octahedral normal", n);
    geometry_.attach_depth(depth);
    geometry_.finish();
    // The light volumes shade once per pixel (with MSAA, only where the samples agree; the per-sample pixels get
    // their lights in compose-edges), so the accumulation has one sample per pixel, and with MSAA its own depth and
    // stencil: a copy of one sample of each pixel (LightVolumePass copies them in).
    lights_ = gl::Framebuffer::create("light accumulation");
    lights_.add_color(width, height, GL_RGBA32F, "light accumulation");
    if (n > 1)
        lights_.set_depth(width, height, GL_DEPTH32F_STENCIL8, "light accumulation depth-stencil (one sample)");
    else
        lights_.attach_depth(depth);
    lights_.finish();
}

void GBuffer::bind_textures(const gl::Texture& depth) const {
    glBindTextureUnit(UNIT_GBUFFER_ALBEDO, geometry_.color(0).id());
    glBindTextureUnit(UNIT_GBUFFER_SPECULAR, geometry_.color(1).id());
    glBindTextureUnit(UNIT_GBUFFER_NORMAL, geometry_.color(2).id());
    glBindTextureUnit(UNIT_GBUFFER_DEPTH, depth.id());
}

void GBuffer::unbind_textures() const {
    for (unsigned unit : {UNIT_GBUFFER_ALBEDO, UNIT_GBUFFER_SPECULAR, UNIT_GBUFFER_NORMAL, UNIT_GBUFFER_DEPTH})
        glBindTextureUnit(unit, 0);
}

}  // namespace lucerna
