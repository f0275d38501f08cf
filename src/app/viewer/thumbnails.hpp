#pragma once
// Texture names for ImGui::Image. Each texture gets one GL_RGBA8 texture view (same storage, no copy), made once and
// dropped with the scene: ImGui draws without sRGB encoding, so sampling an sRGB texture directly would show it too
// dark, and many diffuse maps carry alpha (cut-outs) that would make the thumbnail fade into the panel; the view
// hands ImGui the stored bytes and reads alpha as 1.
#include <map>

#include "gl/texture_view.hpp"

namespace lucerna::viewer {

class Thumbnails {
public:
    unsigned id_for(const gl::Texture& texture);
    // Scene changes may delete textures (and GL reuses names), so views are dropped with the scene.
    void clear() { views_.clear(); }

private:
    std::map<unsigned, gl::TextureView> views_;
};

}  // namespace lucerna::viewer
