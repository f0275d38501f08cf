// ImageLibrary::prefetch (the images a scene needs, decoded on several threads) against reading each file in get(),
// one after another: the same pixels, the same placeholders and the same warnings in the same order; each file read
// once. On generated PNG/TGA files, with a missing, a corrupt and a truncated one among them.
#include "assets/image_library.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "scene/asset_cache.hpp"
#include "scene/scene_loader.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

void save(const std::filesystem::path& p, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// A w x h image whose pixels depend on `seed` (so every file differs).
Image pattern(int w, int h, int seed) {
    Image image(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = image.at(x, y);
            p[0] = std::uint8_t(x * 7 + seed * 31);
            p[1] = std::uint8_t(y * 5 + seed * 17);
            p[2] = std::uint8_t((x ^ y) + seed);
            p[3] = 255;
        }
    return image;
}

// An uncompressed 24-bit TGA, bottom row first (origin bit clear).
std::vector<std::uint8_t> tga(const Image& image) {
    std::vector<std::uint8_t> v(18, 0);
    v[2] = 2;
    v[12] = std::uint8_t(image.width & 255);
    v[13] = std::uint8_t(image.width >> 8);
    v[14] = std::uint8_t(image.height & 255);
    v[15] = std::uint8_t(image.height >> 8);
    v[16] = 24;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            v.insert(v.end(), {p[2], p[1], p[0]});
        }
    return v;
}

// Texture files of every kind the library meets, in the order a scene would ask for them; some asked twice.
std::vector<std::string> make_textures(const std::filesystem::path& dir) {
    std::vector<std::string> paths;
    for (int i = 0; i < 6; ++i) {
        const std::string png = (dir / ("tex" + std::to_string(i) + ".png")).string();
        write_png(png, pattern(16 + 8 * i, 12 + 4 * i, i));
        paths.push_back(png);
        const std::string targa = (dir / ("tex" + std::to_string(i) + ".tga")).string();
        save(targa, tga(pattern(9 + i, 7 + 2 * i, 100 + i)));
        paths.push_back(targa);
    }
    Image normal(8, 8, 4);  // a flat normal map: classified NormalMap
    for (std::size_t i = 0; i < normal.pixels.size(); i += 4)
        normal.pixels[i] = 128, normal.pixels[i + 1] = 128, normal.pixels[i + 2] = 255, normal.pixels[i + 3] = 255;
    write_png((dir / "normal.png").string(), normal);
    const std::string corrupt = (dir / "corrupt.png").string();
    save(corrupt, {0x89, 'P', 'N', 'G', 1, 2, 3, 4, 5, 6, 7, 8, 9});
    std::vector<std::uint8_t> cut = tga(pattern(10, 10, 7));
    cut.resize(cut.size() / 2);
    const std::string truncated = (dir / "truncated.tga").string();
    save(truncated, cut);
    const std::string missing = (dir / "missing.png").string();
    paths.insert(paths.begin() + 3, {missing, (dir / "normal.png").string(), corrupt});
    paths.insert(paths.begin() + 9, {truncated, paths[0], missing, (dir / "nowhere" / "also_missing.tga").string()});
    return paths;
}

std::vector<std::string> texts(const Diagnostics& d) {
    std::vector<std::string> out;
    for (const Diagnostic& item : d.items()) out.push_back(item.text());
    return out;
}

void expect_same_asset(const ImageAsset& a, const ImageAsset& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.loaded, b.loaded) << a.name;
    EXPECT_EQ(a.bump_kind, b.bump_kind) << a.name;
    EXPECT_EQ(a.image.width, b.image.width) << a.name;
    EXPECT_EQ(a.image.height, b.image.height) << a.name;
    EXPECT_EQ(a.image.channels, b.image.channels) << a.name;
    EXPECT_TRUE(a.image.pixels == b.image.pixels) << a.name << ": pixels differ";
}

TEST(ImageLibrary, ParallelDecodeGivesTheSerialImagesAndWarningsInOrder) {
    const auto paths = make_textures(test::temp_dir("image_library_parallel"));
    ImageLibrary serial;
    Diagnostics serial_warnings;
    std::vector<std::shared_ptr<const ImageAsset>> serial_images;
    for (const std::string& path : paths) serial_images.push_back(serial.get(path, serial_warnings));
    // missing.png, corrupt.png, truncated.tga, nowhere/also_missing.tga
    ASSERT_EQ(serial_warnings.size(), 4u) << ::testing::PrintToString(texts(serial_warnings));

    for (unsigned threads : {2u, 4u, 8u, 0u}) {
        SCOPED_TRACE("threads " + std::to_string(threads));
        ImageLibrary parallel;
        parallel.threads = threads;
        parallel.prefetch(paths);
        EXPECT_EQ(parallel.stats().files, 17u);  // 6 PNG + 6 TGA + normal + corrupt + truncated + 2 missing
        if (threads) {
            EXPECT_EQ(parallel.stats().max_threads, threads);
        }
        Diagnostics warnings;
        for (std::size_t i = 0; i < paths.size(); ++i) {
            const auto image = parallel.get(paths[i], warnings);
            expect_same_asset(*serial_images[i], *image);
            EXPECT_EQ(image, parallel.get(paths[i], warnings)) << "the same asset each time";
        }
        EXPECT_EQ(texts(warnings), texts(serial_warnings));
        EXPECT_EQ(parallel.stats().files, 17u) << "get() read a prefetched file again";
        EXPECT_EQ(parallel.size(), 17u);
    }
}

TEST(ImageLibrary, PrefetchReadsEachFileOnce) {
    const auto paths = make_textures(test::temp_dir("image_library_once"));
    ImageLibrary images;
    images.threads = 4;
    Diagnostics warnings;
    images.get(paths[0], warnings);  // already loaded: not read again
    images.add("builtin:x", pattern(4, 4, 1));
    std::vector<std::string> twice = paths;
    twice.insert(twice.end(), paths.begin(), paths.end());
    twice.push_back("builtin:x");
    images.prefetch(twice);
    images.prefetch(paths);  // all prefetched already
    EXPECT_EQ(images.stats().files, 17u);
    for (const std::string& path : twice) images.get(path, warnings);
    EXPECT_EQ(images.stats().files, 17u);
    EXPECT_EQ(warnings.size(), 4u) << "each file's warnings once";
}

// The whole path a scene takes (OBJ + MTL, make_mesh): serial (threads = 1) and parallel give the same messages in
// the same order and the same images.
TEST(ImageLibrary, ObjSceneSameWithParallelDecode) {
    const auto dir = test::temp_dir("image_library_obj");
    const auto paths = make_textures(dir);
    std::string mtl, obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n";
    const char* slots[] = {"map_Kd", "map_Ks", "map_Bump", "map_d"};
    for (std::size_t i = 0; i < paths.size(); ++i) {
        if (i % 4 == 0) {
            mtl += "newmtl M" + std::to_string(i / 4) + "\nKd 1 1 1\n";
            obj += "usemtl M" + std::to_string(i / 4) + "\nf 1/1 2/2 3/3\n";
        }
        mtl +=
            std::string(slots[i % 4]) + " " + std::filesystem::path(paths[i]).lexically_relative(dir).string() + "\n";
    }
    test::write_file(dir / "m.mtl", mtl);
    test::write_file(dir / "scene.obj", obj);

    auto load = [&](unsigned threads, std::vector<std::string>& messages) {
        AssetCache assets;
        assets.images.threads = threads;
        Scene scene = load_scene(dir / "scene.obj", assets);
        messages = texts(scene.diagnostics);
        EXPECT_EQ(assets.images.stats().files, 17u);
        EXPECT_EQ(assets.images.stats().max_threads, threads);
        return scene;
    };
    std::vector<std::string> serial_messages, parallel_messages;
    const Scene serial = load(1, serial_messages);
    const Scene parallel = load(4, parallel_messages);
    EXPECT_EQ(parallel_messages, serial_messages);
    for (const char* file : {"missing.png", "corrupt.png", "truncated.tga", "also_missing.tga"})
        EXPECT_EQ(
            std::count_if(parallel_messages.begin(), parallel_messages.end(),
                          [&](const std::string& m) { return m.find(std::string(file) + ": warning") != m.npos; }),
            1)
            << file;
    ASSERT_EQ(parallel.materials.size(), serial.materials.size());
    for (std::size_t m = 0; m < serial.materials.size(); ++m) {
        const MaterialMaps& a = serial.materials[m].maps;
        const MaterialMaps& b = parallel.materials[m].maps;
        for (auto slot :
             {&MaterialMaps::diffuse, &MaterialMaps::specular, &MaterialMaps::normal, &MaterialMaps::alpha}) {
            ASSERT_EQ(a.*slot == nullptr, b.*slot == nullptr);
            if (a.*slot) expect_same_asset(*(a.*slot), *(b.*slot));
        }
    }
}

}  // namespace
}  // namespace lucerna
