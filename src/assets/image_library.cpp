#include "assets/image_library.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <set>
#include <thread>

#include "assets/image_io.hpp"

namespace lucerna {

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

void ImageLibrary::add(const std::string& name, Image image) {
    builtin_[name] = true;
    prefetched_.erase(name);
    auto& slot = images_[name];
    if (!slot) slot = std::make_shared<ImageAsset>();
    const std::uint64_t version = slot->version + 1;
    *slot = ImageAsset{.name = name, .image = std::move(image), .loaded = true, .version = version};
    slot->bump_kind = classify_bump_image(slot->image);
}

bool ImageLibrary::contains(const std::string& name) const {
    return builtin_.count(name) != 0;
}

// Touches nothing but its arguments and the new objects (stb_image keeps its failure reason per thread), so any
// number of these may run at once.
ImageLibrary::Decoded ImageLibrary::decode(const std::string& path) {
    Decoded out;
    out.diagnostics.mute();  // get() adds them to its list, which echoes them then
    out.asset = std::make_shared<ImageAsset>();
    ImageAsset& asset = *out.asset;
    asset.name = path;
    if (std::optional<Image> image = load_image(path, out.diagnostics)) {  // warns (file named) if missing or corrupt
        asset.image = std::move(*image);
        asset.loaded = true;
        asset.bump_kind = classify_bump_image(asset.image);
    } else {
        asset.image = placeholder_image();
    }
    return out;
}

std::shared_ptr<const ImageAsset> ImageLibrary::get(const std::string& path, Diagnostics& diagnostics) {
    if (auto it = images_.find(path); it != images_.end()) return it->second;
    Decoded decoded;
    if (auto it = prefetched_.find(path); it != prefetched_.end()) {
        decoded = std::move(it->second);
        prefetched_.erase(it);
    } else {
        const auto start = std::chrono::steady_clock::now();
        decoded = decode(path);
        stats_.seconds += seconds_since(start);
        ++stats_.files;
    }
    for (const Diagnostic& d : decoded.diagnostics.items()) {  // as if read now (echoed now too)
        if (d.severity == Severity::Info)
            diagnostics.info(d.file, d.line, d.message);
        else
            diagnostics.warn(d.file, d.line, d.message);
    }
    return images_.emplace(path, std::move(decoded.asset)).first->second;
}

void ImageLibrary::prefetch(const std::vector<std::string>& paths) {
    if (threads == 1) return;       // get() reads each file when asked, as without prefetch()
    std::vector<std::string> todo;  // in first-asked order, each once
    std::set<std::string> seen;
    for (const std::string& path : paths)
        if (!images_.count(path) && !prefetched_.count(path) && seen.insert(path).second) todo.push_back(path);
    if (todo.empty()) return;

    const auto start = std::chrono::steady_clock::now();
    unsigned n = threads ? threads : std::clamp(std::thread::hardware_concurrency(), 1u, kMaxDecodeThreads);
    n = std::min<unsigned>(n, unsigned(todo.size()));
    std::vector<Decoded> results(todo.size());  // slot i for todo[i]: the order does not depend on the threads
    std::vector<std::exception_ptr> errors(todo.size());  // (out of memory) rethrown on this thread
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < todo.size();) {
            try {
                results[i] = decode(todo[i]);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    if (n <= 1) {
        work();
    } else {
        std::vector<std::jthread> pool;
        pool.reserve(n - 1);
        for (unsigned t = 1; t < n; ++t) pool.emplace_back(work);
        work();  // the calling thread takes a share too
    }            // the jthreads join here
    for (const std::exception_ptr& error : errors)
        if (error) std::rethrow_exception(error);
    for (std::size_t i = 0; i < todo.size(); ++i) prefetched_.emplace(todo[i], std::move(results[i]));
    stats_.seconds += seconds_since(start);
    stats_.files += todo.size();
    stats_.max_threads = std::max(stats_.max_threads, n);
}

}  // namespace lucerna
