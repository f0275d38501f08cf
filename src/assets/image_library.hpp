#pragma once
// CPU images by path, read once and classified (colour, or what a bump slot holds: normal map or height map). Missing
// or corrupt files give the visible placeholder (magenta checker) and one warning naming the file. Names starting
// with "builtin:" are images registered in code (the demo scene's procedural textures). The renderer uploads what
// it is handed from here; it never reads image files itself.
//
// prefetch() decodes the files a scene will ask for on a few threads at once; get() then hands out the decoded image
// and adds the file's warnings to the caller's Diagnostics at that moment, so warnings come in the same order as if
// get() had read each file itself, one after another.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "assets/material.hpp"
#include "core/diagnostics.hpp"
#include "core/image.hpp"

namespace lucerna {

struct ImageAsset {
    std::string name;     // path or builtin name
    Image image;          // RGBA8, bottom row first
    bool loaded = false;  // false: `image` is the placeholder standing in for a missing or corrupt file
    BumpKind bump_kind = BumpKind::Unknown;  // what the pixels look like if used as a bump map
    std::uint64_t version = 0;               // bumped when the image is replaced in place (add() again)
};

class ImageLibrary {
public:
    // The image for `path`, read on first use (or taken from prefetch()). Never null.
    std::shared_ptr<const ImageAsset> get(const std::string& path, Diagnostics& diagnostics);
    // Decodes the files among `paths` that are neither loaded nor registered nor prefetched yet, each once, on up to
    // `threads` threads (0: hardware_concurrency, at most kMaxDecodeThreads). Reports nothing itself: get() does.
    void prefetch(const std::vector<std::string>& paths);
    // Registers an in-memory image under a name ("builtin:bricks_normal"). Registering a name again replaces the
    // image in place: holders see the new pixels (and its version changes, so the renderer re-uploads it).
    void add(const std::string& name, Image image);
    bool contains(const std::string& name) const;  // a registered in-memory image
    std::size_t size() const { return images_.size(); }

    static constexpr unsigned kMaxDecodeThreads = 8;
    unsigned threads = 0;  // for prefetch(); 1: prefetch() does nothing, get() reads each file when asked

    // What decoding cost so far (for `render --timings`).
    struct Stats {
        std::size_t files = 0;     // files read (each once)
        double seconds = 0.0;      // wall time spent reading and decoding them
        unsigned max_threads = 1;  // the most threads one prefetch() used
    };
    const Stats& stats() const { return stats_; }

private:
    struct Decoded {
        std::shared_ptr<ImageAsset> asset;
        Diagnostics diagnostics;  // what reading the file reported, added to get()'s Diagnostics on first use
    };
    static Decoded decode(const std::string& path);

    std::map<std::string, std::shared_ptr<ImageAsset>> images_;
    std::map<std::string, Decoded> prefetched_;
    std::map<std::string, bool> builtin_;
    Stats stats_;
};

}  // namespace lucerna
