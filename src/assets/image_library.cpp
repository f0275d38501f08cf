#include "assets/image_library.hpp"

#include "assets/image_io.hpp"

namespace lucerna {

void ImageLibrary::add(const std::string& name, Image image) {
    builtin_[name] = true;
    auto& slot = images_[name];
    if (!slot) slot = std::make_shared<ImageAsset>();
    const std::uint64_t version = slot->version + 1;
    *slot = ImageAsset{.name = name, .image = std::move(image), .loaded = true, .version = version};
    slot->bump_kind = classify_bump_image(slot->image);
}

bool ImageLibrary::contains(const std::string& name) const {
    return builtin_.count(name) != 0;
}

std::shared_ptr<const ImageAsset> ImageLibrary::get(const std::string& path, Diagnostics& diagnostics) {
    if (auto it = images_.find(path); it != images_.end()) return it->second;
    auto asset = std::make_shared<ImageAsset>();
    asset->name = path;
    if (std::optional<Image> image = load_image(path, diagnostics)) {  // warns (file named) when missing or corrupt
        asset->image = std::move(*image);
        asset->loaded = true;
        asset->bump_kind = classify_bump_image(asset->image);
    } else {
        asset->image = placeholder_image();
    }
    return images_.emplace(path, std::move(asset)).first->second;
}

}  // namespace lucerna
