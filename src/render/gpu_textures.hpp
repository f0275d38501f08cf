#pragma once
// GPU copies of the scene's images, by (image, colour space): uploaded with mipmaps when first used, uploaded again
// when the image's version changes (a built-in image re-registered), and freed when a frame no longer uses them
// (the scene dropped or replaced the material).
#include <map>
#include <memory>
#include <utility>

#include "assets/image_library.hpp"
#include "gl/texture.hpp"
#include "render/render_settings.hpp"

namespace lucerna {

enum class ColorSpace { Srgb, Linear };

class GpuTextures {
public:
    // Starts a frame's round of get() calls; end_frame() then frees what the round did not ask for.
    void begin_frame() { ++frame_; }
    // The texture for `image`, uploading it if it is new or changed, and marking it used this frame.
    const gl::Texture& get(const std::shared_ptr<const ImageAsset>& image, ColorSpace space);
    void end_frame();
    // The texture already made for `image`, or null (no upload; for UI thumbnails).
    const gl::Texture* find(const ImageAsset& image, ColorSpace space) const;
    std::size_t size() const { return textures_.size(); }
    // Anisotropic filtering of every texture, the ones already made included (OBJ maps sample with the texture's
    // own parameters).
    void set_anisotropy(float anisotropy);
    float anisotropy() const { return anisotropy_; }

private:
    struct Entry {
        std::weak_ptr<const ImageAsset> image;
        std::uint64_t version = 0;
        std::uint64_t used = 0;  // frame of the last get()
        gl::Texture texture;
    };
    std::uint64_t frame_ = 0;
    float anisotropy_ = kDefaultAnisotropy;
    std::map<std::pair<const ImageAsset*, ColorSpace>, Entry> textures_;
};

}  // namespace lucerna
