#pragma once
// A material as read from an MTL file (or built in code / overridden by a scene file). Colours are linear.
#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace lucerna {

// One texture statement (map_Kd, map_Bump, ...) with its options.
struct TextureMap {
    std::string name;        // as written in the MTL (after option parsing; spaces kept, backslashes turned into '/')
    std::string path;        // resolved against the MTL's folder
    glm::vec2 scale{1.0f};   // -s u v (tiling)
    glm::vec2 offset{0.0f};  // -o u v
    float bump_multiplier = 1.0f;  // -bm (normal factor for bump/normal maps)
    bool clamp = false;            // -clamp on
    std::string imfchan;           // -imfchan r|g|b|m|l|z (kept for reporting)
    int line = 0;                  // MTL line of the statement (0 = set in code)
};

// What a bump slot really holds, decided from its pixels (normal maps are mostly blue, height maps grey).
enum class BumpKind { Unknown, NormalMap, HeightMap };

struct Material {
    std::string name = "default";
    glm::vec3 ambient{0.0f};   // Ka (reported; scene ambient light multiplies the albedo instead, see docs)
    glm::vec3 diffuse{0.8f};   // Kd
    glm::vec3 specular{0.0f};  // Ks
    glm::vec3 emission{0.0f};  // Ke
    float shininess = 32.0f;   // Ns
    float ior = 1.0f;          // Ni
    float opacity = 1.0f;      // d (or 1 - Tr)
    int illum = 2;

    std::optional<TextureMap> diffuse_map;   // map_Kd (sRGB)
    std::optional<TextureMap> normal_map;    // map_Bump / map_bump / bump / norm (linear)
    std::optional<TextureMap> specular_map;  // map_Ks (linear)
    std::optional<TextureMap> alpha_map;     // map_d (linear)
    std::optional<TextureMap> ambient_map;   // map_Ka (reported only: Nanosuit keeps a reflection map here)

    // Shading controls. uv_scale/uv_offset start from the diffuse map's -s/-o (else the normal map's);
    // normal_factor from the bump map's -bm. Scene files may override all of them.
    glm::vec2 uv_scale{1.0f};
    glm::vec2 uv_offset{0.0f};
    float normal_factor = 1.0f;
    bool flip_green = false;                 // DirectX-style (-Y) normal maps
    BumpKind bump_kind = BumpKind::Unknown;  // set when the normal map's image is inspected

    std::string file;  // MTL file and line of `newmtl` (empty/0 for built-in materials)
    int line = 0;

    bool transparent() const { return opacity < 1.0f; }
};

}  // namespace lucerna
