#include "app/viewer/thumbnails.hpp"

namespace lucerna::viewer {

unsigned Thumbnails::id_for(const gl::Texture& texture) {
    auto it = views_.find(texture.id());
    if (it == views_.end()) it = views_.emplace(texture.id(), gl::make_opaque_rgba8_view(texture)).first;
    return it->second ? it->second.id() : texture.id();  // no compatible view: show as is
}

}  // namespace lucerna::viewer
