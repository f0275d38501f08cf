#include "scene/hall_scene.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "scene/hall_meshes.hpp"
#include "scene/procedural_meshes.hpp"
#include "scene/procedural_textures.hpp"

namespace lucerna {

namespace {

// Layout (metres): columns every kBay along -z in two rows at x = +-kRowX; walls at x = +-kHalfWidth.
constexpr float kBay = 4.0f, kRowX = 4.0f, kHalfWidth = 7.0f, kHeight = 9.0f, kEndGap = 6.0f;
constexpr float kBaseHeight = 0.4f, kShaftHeight = 4.5f, kCapitalHeight = 0.35f, kBlockWidth = 1.2f;
constexpr float kShaftRadius = 0.45f, kArchDepth = 0.9f, kBeamHeight = 0.6f;
constexpr float kSpring = kBaseHeight + kShaftHeight + kCapitalHeight;  // where the arches start
constexpr float kArchOuter = kBay * 0.5f, kArchInner = kArchOuter - kBlockWidth * 0.5f;

// Value noise in [0, 1] with period `period` texels (tiles seamlessly).
float value_noise(float x, float y, int period) {
    auto hash = [period](int i, int j) {
        std::uint32_t h = std::uint32_t((i % period + period) % period) * 73856093u ^
                          std::uint32_t((j % period + period) % period) * 19349663u;
        h = (h ^ (h >> 13)) * 0x5bd1e995u;
        return float((h ^ (h >> 15)) & 0xFFFFu) / 65535.0f;
    };
    const int i = int(std::floor(x)), j = int(std::floor(y));
    const float fx = x - float(i), fy = y - float(j);
    const float sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
    const float a = hash(i, j) + (hash(i + 1, j) - hash(i, j)) * sx;
    const float b = hash(i, j + 1) + (hash(i + 1, j + 1) - hash(i, j + 1)) * sx;
    return a + (b - a) * sy;
}

// Veined stone: sine veins bent by a few octaves of noise.
Image make_marble(int size, glm::vec3 base, glm::vec3 vein) {
    Image image(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float n = 0.0f, amplitude = 0.5f;
            for (int octave = 0, cells = 4; octave < 4; ++octave, cells *= 2, amplitude *= 0.5f)
                n += amplitude *
                     value_noise(float(x) * float(cells) / float(size), float(y) * float(cells) / float(size), cells);
            const float t =
                std::pow(std::abs(std::sin((float(x) / float(size) * 2.0f + n * 3.0f) * 3.14159265f)), 6.0f);
            const glm::vec3 c = glm::mix(base, vein, t) * (0.9f + 0.2f * n);
            std::uint8_t* p = image.at(x, y);
            for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(glm::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f);
            p[3] = 255;
        }
    return image;
}

TextureMap texture(const std::string& path) {
    TextureMap t;
    t.name = path;
    t.path = path;
    return t;
}

// Texture slots of one material: shared files when all exist, else procedural images registered under `builtin`.
class TextureSource {
public:
    TextureSource(const std::filesystem::path& assets_dir, HallScene& scene) : dir_(assets_dir), scene_(scene) {}

    // Absolute paths of `files` under the assets folder, or empty when any is missing.
    std::vector<std::string> shared(std::initializer_list<const char*> files) const {
        std::vector<std::string> paths;
        if (dir_.empty()) return {};
        for (const char* f : files) {
            std::error_code ec;
            const std::filesystem::path p = std::filesystem::absolute(dir_ / f, ec).lexically_normal();
            if (ec || !std::filesystem::is_regular_file(p, ec)) return {};
            paths.push_back(p.string());
        }
        return paths;
    }
    std::string builtin(const std::string& name, Image (*make)()) {
        const std::string full = "builtin:hall_" + name;
        for (const auto& [n, image] : scene_.images)
            if (n == full) return full;
        scene_.images.emplace_back(full, make());
        return full;
    }

private:
    std::filesystem::path dir_;
    HallScene& scene_;
};

Material colour(const char* name, glm::vec3 diffuse, glm::vec3 specular, float shininess) {
    Material m;
    m.name = name;
    m.diffuse = diffuse;
    m.specular = specular;
    m.shininess = shininess;
    return m;
}

enum HallMaterial : std::uint32_t {
    kFloor,
    kSideWall,
    kEndWall,
    kCeiling,
    kShaft,
    kBlock,  // column bases and capitals
    kArch,
    kBeam,
    kCrate,
    kToyBox,
    kPedestal,
    kRedSphere,
    kBlueSphere,
    kMaterialCount
};

std::vector<Material> hall_materials(TextureSource& src) {
    std::vector<Material> m(kMaterialCount);

    m[kFloor] = colour("hall_floor", glm::vec3(1.0f), glm::vec3(0.25f), 24.0f);
    if (auto f = src.shared({"sponza_tga/sponza_floor_a_diff.tga", "sponza_tga/sponza_floor_a_ddn.tga"}); !f.empty()) {
        m[kFloor].diffuse_map = texture(f[0]);
        m[kFloor].normal_map = texture(f[1]);
    } else {
        m[kFloor].diffuse_map = texture(src.builtin("floor_tiles", [] {
            return make_checker(256, 4, {190, 175, 150, 255}, {120, 105, 90, 255});
        }));
    }

    m[kSideWall] = colour("hall_side_wall", glm::vec3(1.0f), glm::vec3(0.3f), 32.0f);
    if (auto f = src.shared({"textures/bricks_diffuse.tga", "textures/bricks_normal.tga"}); !f.empty()) {
        m[kSideWall].diffuse_map = texture(f[0]);
        m[kSideWall].normal_map = texture(f[1]);
    } else {
        m[kSideWall].diffuse_map = texture(src.builtin("bricks_diffuse", [] {
            return make_brick_diffuse({.size = 256, .rows = 8, .columns = 4, .mortar = 0.07f});
        }));
        m[kSideWall].normal_map = texture(src.builtin("bricks_normal", [] {
            return make_brick_normal({.size = 256, .rows = 8, .columns = 4, .mortar = 0.07f});
        }));
    }

    m[kEndWall] = colour("hall_end_wall", glm::vec3(1.0f), glm::vec3(0.2f), 16.0f);
    if (auto f = src.shared({"textures/brickwall.jpg", "textures/brickwall_normal.jpg"}); !f.empty()) {
        m[kEndWall].diffuse_map = texture(f[0]);
        m[kEndWall].normal_map = texture(f[1]);
    } else {
        m[kEndWall].diffuse = glm::vec3(0.85f, 0.75f, 0.7f);  // tinted so it differs from the side walls
        m[kEndWall].diffuse_map = texture(src.builtin("bricks_diffuse", [] {
            return make_brick_diffuse({.size = 256, .rows = 8, .columns = 4, .mortar = 0.07f});
        }));
        m[kEndWall].normal_map = texture(src.builtin("bricks_normal", [] {
            return make_brick_normal({.size = 256, .rows = 8, .columns = 4, .mortar = 0.07f});
        }));
    }

    m[kCeiling] = colour("hall_ceiling", glm::vec3(0.9f), glm::vec3(0.05f), 8.0f);
    m[kCeiling].diffuse_map = texture(src.builtin("coffers", [] {
        return make_checker(128, 2, {200, 190, 170, 255}, {150, 140, 125, 255});
    }));

    m[kShaft] = colour("hall_marble", glm::vec3(1.0f), glm::vec3(0.6f), 96.0f);
    m[kShaft].diffuse_map = texture(src.builtin("marble", [] {
        return make_marble(256, {0.92f, 0.9f, 0.86f}, {0.45f, 0.42f, 0.4f});
    }));

    m[kBlock] = colour("hall_sandstone", {0.75f, 0.62f, 0.45f}, glm::vec3(0.1f), 12.0f);

    m[kArch] = colour("hall_arch_bricks", glm::vec3(1.0f), glm::vec3(0.35f), 40.0f);
    m[kArch].diffuse_map = texture(src.builtin("arch_bricks_diffuse", [] {
        return make_brick_diffuse({.size = 256, .rows = 16, .columns = 6, .mortar = 0.08f});
    }));
    m[kArch].normal_map = texture(src.builtin("arch_bricks_normal", [] {
        return make_brick_normal({.size = 256, .rows = 16, .columns = 6, .mortar = 0.08f});
    }));
    m[kArch].specular_map = texture(src.builtin("arch_bricks_specular", [] {
        return make_brick_specular({.size = 256, .rows = 16, .columns = 6, .mortar = 0.08f});
    }));

    m[kBeam] = colour("hall_gilded_beam", {0.55f, 0.4f, 0.12f}, {0.9f, 0.75f, 0.4f}, 64.0f);

    m[kCrate] = colour("hall_crate", glm::vec3(1.0f), glm::vec3(1.0f), 32.0f);
    if (auto f = src.shared({"textures/container2.png", "textures/container2_specular.png"}); !f.empty()) {
        m[kCrate].diffuse_map = texture(f[0]);
        m[kCrate].specular_map = texture(f[1]);
    } else {
        m[kCrate].specular = glm::vec3(0.2f);
        m[kCrate].diffuse_map = texture(src.builtin("crate", [] {
            return make_checker(128, 8, {150, 100, 55, 255}, {110, 70, 35, 255});
        }));
    }

    m[kToyBox] = colour("hall_toy_box", glm::vec3(1.0f), glm::vec3(0.3f), 24.0f);
    if (auto f = src.shared({"textures/toy_box_diffuse.png", "textures/toy_box_normal.png"}); !f.empty()) {
        m[kToyBox].diffuse_map = texture(f[0]);
        m[kToyBox].normal_map = texture(f[1]);
    } else {
        m[kToyBox].diffuse_map = texture(src.builtin("toy_box", [] {
            return make_checker(128, 4, {200, 160, 60, 255}, {60, 90, 160, 255});
        }));
    }

    m[kPedestal] = colour("hall_dark_marble", {0.35f, 0.33f, 0.36f}, glm::vec3(0.7f), 128.0f);
    m[kPedestal].diffuse_map = m[kShaft].diffuse_map;

    m[kRedSphere] = colour("hall_red_gloss", {0.7f, 0.08f, 0.06f}, glm::vec3(0.8f), 96.0f);
    m[kBlueSphere] = colour("hall_blue_matte", {0.1f, 0.2f, 0.6f}, glm::vec3(0.05f), 8.0f);
    return m;
}

glm::mat4 at(glm::vec3 p) {
    return glm::translate(glm::mat4(1.0f), p);
}
glm::mat4 box(glm::vec3 centre, glm::vec3 size, float yaw_degrees = 0.0f) {
    return glm::scale(glm::rotate(at(centre), glm::radians(yaw_degrees), glm::vec3(0, 1, 0)), size);
}
glm::mat4 rotated(glm::mat4 m, float degrees, glm::vec3 axis) {
    return glm::rotate(m, glm::radians(degrees), axis);
}

MeshData hall_structure(const std::vector<Material>& materials, int columns, float front, float back) {
    PieceBuilder b(materials);
    const float length = front - back, zc = (front + back) * 0.5f, width = 2.0f * kHalfWidth;
    const MeshData plane = make_plane(1.0f, 1.0f), cube = make_cube(1.0f);

    b.add(plane, glm::scale(rotated(at({0, 0, zc}), -90, {1, 0, 0}), {width, length, 1}), kFloor,
          {width / 2.0f, length / 2.0f});
    b.add(plane, glm::scale(rotated(at({0, kHeight, zc}), 90, {1, 0, 0}), {width, length, 1}), kCeiling,
          {width / 2.0f, length / 2.0f});
    for (float side : {-1.0f, 1.0f})
        b.add(
            plane,
            glm::scale(rotated(at({side * kHalfWidth, kHeight / 2, zc}), -side * 90, {0, 1, 0}), {length, kHeight, 1}),
            kSideWall, {length / 2.0f, kHeight / 2.0f});
    b.add(plane, glm::scale(at({0, kHeight / 2, back}), {width, kHeight, 1}), kEndWall, {width / 3, kHeight / 3});
    b.add(plane, glm::scale(rotated(at({0, kHeight / 2, front}), 180, {0, 1, 0}), {width, kHeight, 1}), kEndWall,
          {width / 3, kHeight / 3});

    const MeshData shaft = make_cylinder(kShaftRadius, kShaftHeight, 24);
    const MeshData arch = make_arch(kArchInner, kArchOuter, kArchDepth, 16);
    const float row_length = float(columns - 1) * kBay + kBlockWidth;
    for (float x : {-kRowX, kRowX}) {
        for (int i = 0; i < columns; ++i) {
            const float z = -float(i) * kBay;
            b.add(cube, box({x, kBaseHeight / 2, z}, {kBlockWidth, kBaseHeight, kBlockWidth}), kBlock);
            b.add(shaft, at({x, kBaseHeight, z}), kShaft, {2, 3});
            b.add(cube, box({x, kSpring - kCapitalHeight / 2, z}, {kBlockWidth, kCapitalHeight, kBlockWidth}), kBlock);
            if (i + 1 < columns)  // the arch spans this column's centre to the next one's, in the row's plane
                b.add(arch, rotated(at({x, kSpring, z - kBay / 2}), 90, {0, 1, 0}), kArch, {2, 2});
        }
        b.add(cube,
              box({x, kSpring + kArchOuter + kBeamHeight / 2, -float(columns - 1) * kBay / 2},
                  {kArchDepth, kBeamHeight, row_length}),
              kBeam, {1, 8});
    }
    return b.finish();
}

MeshData hall_props(const std::vector<Material>& materials, int columns) {
    PieceBuilder b(materials);
    const MeshData cube = make_cube(1.0f), sphere = make_sphere(0.45f, 32, 16);
    for (int bay = 0; bay + 1 < columns; ++bay) {
        const float z = -float(bay) * kBay - kBay / 2;
        const float aisle = (kRowX + kHalfWidth) / 2;
        b.add(cube, box({-aisle, 0.5f, z}, glm::vec3(1.0f), 10.0f * float(bay % 3)), kCrate);
        if (bay % 2 == 0) b.add(cube, box({-aisle, 1.5f, z + 0.1f}, glm::vec3(1.0f), 25.0f), kCrate);
        if (bay % 2 == 1)
            b.add(cube, box({aisle, 0.4f, z}, glm::vec3(0.8f), -15.0f), kToyBox);
        else
            b.add(cube, box({aisle, 0.5f, z}, glm::vec3(1.0f), 5.0f), kCrate);
        if (bay % 2 == 1) {
            b.add(cube, box({0, 0.5f, z}, {0.8f, 1.0f, 0.8f}), kPedestal);
            b.add(sphere, at({0, 1.45f, z}), bay % 4 == 1 ? kRedSphere : kBlueSphere);
        }
    }
    return b.finish();
}

void add_lights(HallScene& scene, int columns) {
    const glm::vec3 palette[] = {{1.0f, 0.75f, 0.45f}, {0.45f, 0.65f, 1.0f}, {1.0f, 0.45f, 0.6f},
                                 {0.55f, 1.0f, 0.6f},  {1.0f, 0.95f, 0.8f},  {0.75f, 0.55f, 1.0f}};
    int n = 0;
    auto light = [&](glm::vec3 p, float radius) { scene.lights.push_back({p, palette[n++ % 6], 1.5f, radius}); };
    const float aisle = (kRowX + kHalfWidth) / 2;
    for (int bay = 0; bay + 1 < columns; ++bay) {
        const float z = -float(bay) * kBay - kBay / 2;
        light({-1.8f, 2.4f, z}, 5.0f);
        light({1.8f, 2.4f, z + 1.0f}, 5.0f);
        light({-kRowX, kSpring + 0.9f, z}, 4.0f);  // under the arch, inside its opening
        light({kRowX, kSpring + 0.9f, z}, 4.0f);
        light({-aisle, 3.2f, z + 1.2f}, 4.0f);
        light({aisle, 3.2f, z - 1.2f}, 4.0f);
    }
}

Bounds union_of(const std::vector<std::pair<std::string, MeshData>>& meshes) {
    Bounds b{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (const auto& [name, mesh] : meshes) {
        b.min = glm::min(b.min, mesh.bounds.min);
        b.max = glm::max(b.max, mesh.bounds.max);
    }
    return b;
}

}  // namespace

HallScene make_hall_scene(const HallOptions& options) {
    if (options.columns_per_row < 2 || options.columns_per_row > 256)
        throw Error("hall scene: columns per row must be 2..256, not " + std::to_string(options.columns_per_row));
    const int columns = options.columns_per_row;
    const float front = kEndGap, back = -float(columns - 1) * kBay - kEndGap;

    HallScene scene;
    TextureSource src(options.assets_dir, scene);
    const std::vector<Material> materials = hall_materials(src);
    scene.meshes.emplace_back("builtin:hall_structure", hall_structure(materials, columns, front, back));
    scene.meshes.emplace_back("builtin:hall_props", hall_props(materials, columns));
    scene.columns = 2 * columns;
    scene.arches = 2 * (columns - 1);
    add_lights(scene, columns);
    scene.sun_direction = glm::normalize(glm::vec3(0.3f, 1.0f, 0.4f));
    scene.sun_color = glm::vec3(0.6f, 0.65f, 0.8f) * 0.15f;
    scene.ambient = glm::vec3(0.03f);
    scene.eye = glm::vec3(0.0f, 1.8f, front - 1.5f);
    scene.target = glm::vec3(0.0f, 3.2f, back + kEndGap);
    scene.bounds = union_of(scene.meshes);
    return scene;
}

}  // namespace lucerna
