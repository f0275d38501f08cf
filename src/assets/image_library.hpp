#pragma once
// CPU images by path, read once and classified (colour, or what a bump slot holds: normal map or height map). Missing
// or corrupt files give the visible placeholder (magenta checker) and one warning naming the file. Names starting
// with "builtin:" are images registered in code (the demo scene's procedural textures). The renderer uploads what
// it is handed from here; it never reads image files itself.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "assets/material.hpp"
#include "core/diagnostics.hpp"
#include "core/image.hpp"

namespace lucerna {

struct ImageAsset {
    std::string name;    // path or builtin name
    Image image;         // RGBA8, bottom row first
    bool loaded = false;  // false: `image` is the placeholder standing in for a missing or corrupt file
    BumpKind bump_kind = BumpKind::Unknown;  // what the pixels look like if used as a bump map
    std::uint64_t version = 0;               // bumped when the image is replaced in place (add() again)
};

class ImageLibrary {
public:
    // The image for `path`, read on first use. Never null.
    std::shared_ptr<const ImageAsset> get(const std::string& path, Diagnostics& diagnostics);
    // Registers an in-memory image under a name ("builtin:bricks_normal"). Registering a name again replaces the
    // image in place: holders see the new pixels (and its version changes, so the renderer re-uploads it).
    void add(const std::string& name, Image image);
    bool contains(const std::string& name) const;  // a registered in-memory image
    std::size_t size() const { return images_.size(); }

private:
    std::map<std::string, std::shared_ptr<ImageAsset>> images_;
    std::map<std::string, bool> builtin_;
};

}  // namespace lucerna
