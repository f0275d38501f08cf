#include "scene/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "assets/gltf_loader.hpp"
#include "core/error.hpp"
#include "scene/gltf_import.hpp"
#include "scene/procedural_meshes.hpp"
#include "scene/scene_environment.hpp"

namespace lucerna {

namespace {

using nlohmann::json;

// Reads JSON values with errors that say where: "scene.json: objects[2].scale: expected a number or [x,y,z]".
struct Reader {
    std::string file;
    std::filesystem::path dir;

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw Error(file, 0, where + ": " + what);
    }
    float number(const json& j, const std::string& where) const {
        if (!j.is_number()) fail(where, "expected a number");
        // Converting a double beyond float's range is undefined: refused like any other bad value.
        const double d = j.get<double>();
        if (!(std::fabs(d) <= double(std::numeric_limits<float>::max())))
            fail(where, "number out of range (" + j.dump() + ")");
        return float(d);
    }
    glm::vec3 vec3(const json& j, const std::string& where) const {
        if (j.is_number()) return glm::vec3(number(j, where));
        if (!j.is_array() || j.size() != 3) fail(where, "expected [x, y, z]");
        return {number(j[0], where + "[0]"), number(j[1], where + "[1]"), number(j[2], where + "[2]")};
    }
    glm::vec2 vec2(const json& j, const std::string& where) const {
        if (j.is_number()) return glm::vec2(number(j, where));
        if (!j.is_array() || j.size() != 2) fail(where, "expected [u, v]");
        return {number(j[0], where + "[0]"), number(j[1], where + "[1]")};
    }
    std::string string(const json& j, const std::string& where) const {
        if (!j.is_string()) fail(where, "expected a string");
        return j.get<std::string>();
    }
    bool boolean(const json& j, const std::string& where) const {
        if (!j.is_boolean()) fail(where, "expected true or false");
        return j.get<bool>();
    }
    std::string path(const json& j, const std::string& where) const {
        std::string p = string(j, where);
        if (p.rfind("builtin:", 0) == 0) return p;
        std::filesystem::path fp(p);
        return (fp.is_absolute() ? fp : dir / fp).lexically_normal().string();
    }
    // A file the scene loads (obj, gltf): a missing one is an error naming the key, the value as written and the
    // path it resolved to (relative values resolve against the scene file's folder, not the working directory).
    std::string existing_file(const json& j, const std::string& where) const {
        const std::string p = path(j, where);
        std::error_code ec;
        if (p.rfind("builtin:", 0) != 0 && !std::filesystem::exists(p, ec)) {
            const std::filesystem::path resolved = std::filesystem::absolute(p, ec);
            fail(where, "'" + j.get<std::string>() + "': file not found (looked for " +
                            (ec ? p : resolved.lexically_normal().string()) + ")");
        }
        return p;
    }
    void check_keys(const json& j, const std::string& where, std::initializer_list<const char*> allowed) const {
        for (const auto& [key, value] : j.items()) {
            bool ok = false;
            for (const char* a : allowed) ok = ok || key == a;
            if (!ok) fail(where + "." + key, "unknown key");
        }
    }
};

void apply_material_override(const Reader& r, const json& j, const std::string& where, Material& m,
                             TangentMode& tangents) {
    if (!j.is_object()) r.fail(where, "expected an object of material properties");
    r.check_keys(j, where,
                 {"diffuse", "specular", "emission", "shininess", "opacity", "diffuse_map", "normal_map",
                  "specular_map", "uv_scale", "uv_offset", "normal_factor", "flip_green", "tangents"});
    auto map = [&](const char* key, std::optional<TextureMap>& slot) {
        if (!j.contains(key)) return;
        if (j[key].is_null()) {
            slot.reset();
            return;
        }
        TextureMap t;
        t.path = r.path(j[key], where + "." + key);
        t.name = j[key].get<std::string>();
        slot = t;
    };
    if (j.contains("diffuse")) m.diffuse = r.vec3(j["diffuse"], where + ".diffuse");
    if (j.contains("specular")) m.specular = r.vec3(j["specular"], where + ".specular");
    if (j.contains("emission")) m.emission = r.vec3(j["emission"], where + ".emission");
    if (j.contains("shininess")) m.shininess = r.number(j["shininess"], where + ".shininess");
    if (j.contains("opacity")) m.opacity = r.number(j["opacity"], where + ".opacity");
    if (j.contains("uv_scale")) m.uv_scale = r.vec2(j["uv_scale"], where + ".uv_scale");
    if (j.contains("uv_offset")) m.uv_offset = r.vec2(j["uv_offset"], where + ".uv_offset");
    if (j.contains("normal_factor")) m.normal_factor = r.number(j["normal_factor"], where + ".normal_factor");
    if (j.contains("flip_green")) m.flip_green = r.boolean(j["flip_green"], where + ".flip_green");
    if (j.contains("tangents")) {
        const std::string t = r.string(j["tangents"], where + ".tangents");
        if (t == "vertex")
            tangents = TangentMode::Vertex;
        else if (t == "derivative")
            tangents = TangentMode::Derivative;
        else
            r.fail(where + ".tangents", "expected \"derivative\" or \"vertex\"");
    }
    map("diffuse_map", m.diffuse_map);
    map("normal_map", m.normal_map);
    map("specular_map", m.specular_map);
}

std::shared_ptr<const MeshData> builtin_mesh(const Reader& r, AssetCache& assets, const std::string& name,
                                             const std::string& where) {
    // Generated once per cache: objects placing the same built-in mesh share it.
    if (auto known = assets.find("builtin:" + name)) return known;
    if (name == "cube") return assets.model("builtin:cube", make_cube(1.0f));
    if (name == "plane") return assets.model("builtin:plane", make_plane(1.0f, 1.0f));
    if (name == "sphere") return assets.model("builtin:sphere", make_sphere(0.5f, 48, 24));
    r.fail(where, "unknown built-in mesh '" + name + "' (cube, plane, sphere)");
}

SceneObject read_object(const Reader& r, const json& j, const std::string& where, AssetCache& assets, Scene& scene) {
    Diagnostics& diagnostics = scene.diagnostics;
    if (!j.is_object()) r.fail(where, "expected an object");
    r.check_keys(j, where,
                 {"name", "obj", "mesh", "translation", "position", "rotation", "scale", "render_mode", "material",
                  "materials", "mtl_colors"});
    SceneObject object;
    std::shared_ptr<const MeshData> model;
    if (j.contains("obj")) {
        const std::string path = r.existing_file(j["obj"], where + ".obj");
        ObjLoadOptions options = assets.obj_options;
        if (j.contains("mtl_colors")) {
            const std::string colors = r.string(j["mtl_colors"], where + ".mtl_colors");
            if (colors == "linear")
                options.mtl_colors = MtlColors::Linear;
            else if (colors == "srgb")
                options.mtl_colors = MtlColors::Srgb;
            else
                r.fail(where + ".mtl_colors", "expected \"linear\" or \"srgb\"");
        }
        model = assets.model(path, options);
        diagnostics.append(model->diagnostics);
        object.name = std::filesystem::path(path).stem().string();
    } else if (j.contains("mesh")) {
        model = builtin_mesh(r, assets, r.string(j["mesh"], where + ".mesh"), where + ".mesh");
        object.name = j["mesh"].get<std::string>();
    } else {
        r.fail(where, "needs \"obj\": \"file.obj\", \"gltf\": \"file.glb\" or \"mesh\": \"cube|plane|sphere\"");
    }
    if (j.contains("name")) object.name = r.string(j["name"], where + ".name");
    for (const char* key : {"translation", "position"})
        if (j.contains(key)) object.transform.translation = r.vec3(j[key], where + "." + key);
    if (j.contains("rotation")) {  // Euler angles in degrees, applied X then Y then Z
        const glm::vec3 deg = r.vec3(j["rotation"], where + ".rotation");
        object.transform.rotation = glm::quat(glm::radians(deg));
    }
    if (j.contains("scale")) object.transform.scale = r.vec3(j["scale"], where + ".scale");

    // Materials: start from the model's, apply "material" to every set, then "materials" per set (by material
    // name or set index).
    std::vector<Material> per_set;
    std::vector<TangentMode> tangents(model->sets.size(), TangentMode::Derivative);
    for (std::size_t set = 0; set < model->sets.size(); ++set) per_set.push_back(set_material(*model, set));
    if (j.contains("material"))
        for (std::size_t set = 0; set < per_set.size(); ++set)
            apply_material_override(r, j["material"], where + ".material", per_set[set], tangents[set]);
    if (j.contains("materials")) {
        if (!j["materials"].is_object()) r.fail(where + ".materials", "expected {\"name or set index\": {...}}");
        for (const auto& [key, value] : j["materials"].items()) {
            bool matched = false;
            for (std::size_t set = 0; set < per_set.size(); ++set) {
                if (per_set[set].name == key || std::to_string(set) == key) {
                    apply_material_override(r, value, where + ".materials." + key, per_set[set], tangents[set]);
                    matched = true;
                }
            }
            if (!matched) r.fail(where + ".materials." + key, "no material set with this name or index");
        }
    }
    object.mesh.data = model;
    std::vector<std::string> paths;  // decoded on a few threads first; make_scene_material then finds them ready
    for (const Material& material : per_set) add_map_paths(material, paths);
    assets.images.prefetch(paths);
    for (std::size_t set = 0; set < per_set.size(); ++set) {
        SceneMaterial material = make_scene_material(per_set[set], assets.images, diagnostics);
        material.tangents = tangents[set];
        object.mesh.materials.push_back(scene.add_material(std::move(material)));
    }
    if (j.contains("render_mode")) {
        const std::string mode = r.string(j["render_mode"], where + ".render_mode");
        if (mode == "forward")
            object.mesh.render_mode = RenderMode::Forward;
        else if (mode == "deferred")
            object.mesh.render_mode = RenderMode::Deferred;
        else
            r.fail(where + ".render_mode", "expected \"forward\" or \"deferred\"");
    }
    return object;
}

// {"gltf": "file.glb", translation/rotation/scale, render_mode}: every mesh instance of the file, placed by the
// object's transform on top of the file's node hierarchy. The file's lights and camera are not used.
void read_gltf_object(const Reader& r, const json& j, const std::string& where, AssetCache& assets, Scene& scene) {
    r.check_keys(j, where, {"gltf", "translation", "position", "rotation", "scale", "render_mode"});
    Transform placement;
    for (const char* key : {"translation", "position"})
        if (j.contains(key)) placement.translation = r.vec3(j[key], where + "." + key);
    if (j.contains("rotation"))
        placement.rotation = glm::quat(glm::radians(r.vec3(j["rotation"], where + ".rotation")));
    if (j.contains("scale")) placement.scale = r.vec3(j["scale"], where + ".scale");
    GltfImportOptions options;
    options.placement = placement.matrix();
    options.camera = false;
    options.lights = false;
    if (j.contains("render_mode")) {
        const std::string mode = r.string(j["render_mode"], where + ".render_mode");
        if (mode == "deferred")
            options.render_mode = RenderMode::Deferred;
        else if (mode != "forward")
            r.fail(where + ".render_mode", "expected \"forward\" or \"deferred\"");
    }
    const std::string path = r.existing_file(j["gltf"], where + ".gltf");
    if (import_gltf(path, assets, scene, options) == 0) r.fail(where + ".gltf", "'" + path + "' has no meshes to draw");
}

Light read_light(const Reader& r, const json& j, const std::string& where) {
    if (!j.is_object()) r.fail(where, "expected an object");
    r.check_keys(j, where,
                 {"type", "position", "direction", "color", "intensity", "radius", "falloff", "inner_angle",
                  "outer_angle", "shadows"});
    Light light;
    const std::string type = j.contains("type") ? r.string(j["type"], where + ".type") : "point";
    if (type == "point")
        light.type = Light::Type::Point;
    else if (type == "directional")
        light.type = Light::Type::Directional;
    else if (type == "spot")
        light.type = Light::Type::Spot;
    else
        r.fail(where + ".type", "expected \"point\", \"spot\" or \"directional\"");
    if (j.contains("position")) light.position = r.vec3(j["position"], where + ".position");
    // A directional light's direction points towards the light; a spot's, the way it shines.
    if (j.contains("direction")) {
        const glm::vec3 d = r.vec3(j["direction"], where + ".direction");
        (light.type == Light::Type::Spot ? light.spot_axis : light.direction) = d;
    }
    if (light.type == Light::Type::Spot) {
        // Half angles from the axis, in degrees (KHR_lights_punctual's defaults: 0 and 45).
        auto angle = [&](const char* key, float fallback) {
            if (!j.contains(key)) return glm::radians(fallback);
            const float deg = r.number(j[key], where + "." + key);
            if (!(deg >= 0.0f && deg <= 90.0f)) r.fail(where + "." + key, "must be in [0, 90] degrees");
            return glm::radians(deg);
        };
        light.inner_cone = angle("inner_angle", 0.0f);
        light.outer_cone = angle("outer_angle", 45.0f);
        if (light.inner_cone > light.outer_cone) r.fail(where + ".inner_angle", "must not exceed outer_angle");
        if (glm::length(light.spot_axis) < 1e-6f) r.fail(where + ".direction", "must not be zero");
        light.spot_axis = glm::normalize(light.spot_axis);
    } else if (j.contains("inner_angle") || j.contains("outer_angle")) {
        r.fail(where + ".inner_angle", "only spot lights have a cone");
    }
    if (j.contains("color")) light.color = r.vec3(j["color"], where + ".color");
    if (j.contains("intensity")) light.intensity = r.number(j["intensity"], where + ".intensity");
    if (j.contains("radius")) light.radius = r.number(j["radius"], where + ".radius");
    if (j.contains("shadows")) light.casts_shadows = r.boolean(j["shadows"], where + ".shadows");
    if (j.contains("falloff")) {
        const std::string falloff = r.string(j["falloff"], where + ".falloff");
        if (falloff == "window")
            light.falloff = Light::Falloff::Window;
        else if (falloff == "inverse-square")
            light.falloff = Light::Falloff::InverseSquare;
        else
            r.fail(where + ".falloff", "expected \"window\" or \"inverse-square\"");
    }
    if (light.local() && !(light.radius > 0.0f)) r.fail(where + ".radius", "must be > 0");
    if (light.type == Light::Type::Directional && glm::length(light.direction) < 1e-6f)
        r.fail(where + ".direction", "must not be zero");
    return light;
}

// "environment": "studio" | "sky" | "uniform" | "none" | "file.hdr" (relative to the scene file), or
// {"source": one of those, "intensity": 1, "rotation": degrees about +Y}.
void read_environment(const Reader& r, const json& j, Scene& scene) {
    const json* source = &j;
    if (j.is_object()) {
        r.check_keys(j, "environment", {"source", "intensity", "rotation"});
        if (!j.contains("source")) r.fail("environment.source", "missing (a built-in name or an .hdr file)");
        source = &j["source"];
        if (j.contains("intensity")) {
            scene.environment.intensity = r.number(j["intensity"], "environment.intensity");
            if (!(scene.environment.intensity >= 0.0f)) r.fail("environment.intensity", "expected a number >= 0");
        }
        if (j.contains("rotation"))
            scene.environment.rotation_degrees = r.number(j["rotation"], "environment.rotation");
    }
    const std::string where = j.is_object() ? "environment.source" : "environment";
    const std::string name = r.string(*source, where);
    set_environment(scene, make_environment(is_builtin_environment(name) ? name : r.existing_file(*source, where),
                                            scene.diagnostics));
}

// "background": "environment" | "transparent" | [r, g, b] (sRGB, 0..1), kept as the command-line option's text.
std::string read_background(const Reader& r, const json& j) {
    if (j.is_array()) {
        const glm::vec3 c = r.vec3(j, "background");
        if (glm::any(glm::lessThan(c, glm::vec3(0.0f))) || glm::any(glm::greaterThan(c, glm::vec3(1.0f))))
            r.fail("background", "expected sRGB components from 0 to 1");
        return std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b);
    }
    const std::string text = r.string(j, "background");
    if (text != "environment" && text != "transparent")
        r.fail("background", "expected \"environment\", \"transparent\" or [r, g, b]");
    return text;
}

Scene parse_json_scene(const std::string& text, const std::filesystem::path& path, AssetCache& assets) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        // nlohmann reports a byte offset; turn it into a line number.
        const auto upto = std::min<std::size_t>(e.byte, text.size());
        const int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(upto), '\n'));
        throw Error(path.string(), line, std::string("invalid JSON: ") + e.what());
    } catch (const json::exception& e) {
        // The parser's other refusals (a number literal beyond double's range: out_of_range.406) carry no offset.
        throw Error(path.string(), 0, std::string("invalid JSON: ") + e.what());
    }
    Reader r{path.string(), path.parent_path()};
    if (!root.is_object()) r.fail("(root)", "expected an object");
    r.check_keys(root, "(root)",
                 {"objects", "lights", "camera", "ambient", "name", "tonemap", "exposure", "light_culling",
                  "environment", "background", "background_blur", "msaa"});
    Scene scene;
    scene.name = path.filename().string();
    if (root.contains("objects")) {
        if (!root["objects"].is_array()) r.fail("objects", "expected an array");
        for (std::size_t i = 0; i < root["objects"].size(); ++i) {
            const json& object = root["objects"][i];
            const std::string where = "objects[" + std::to_string(i) + "]";
            if (object.is_object() && object.contains("gltf"))
                read_gltf_object(r, object, where, assets, scene);
            else
                scene.objects.push_back(read_object(r, object, where, assets, scene));
        }
    }
    if (scene.objects.empty()) r.fail("objects", "the scene has no objects");
    if (root.contains("ambient")) scene.ambient = r.vec3(root["ambient"], "ambient");
    if (root.contains("exposure")) scene.exposure = r.number(root["exposure"], "exposure");
    if (root.contains("tonemap")) {
        scene.tonemap = r.string(root["tonemap"], "tonemap");
        if (scene.tonemap != "none" && scene.tonemap != "aces" && scene.tonemap != "khronos-neutral")
            r.fail("tonemap", "expected \"none\", \"aces\" or \"khronos-neutral\"");
    }
    if (root.contains("environment")) read_environment(r, root["environment"], scene);
    if (root.contains("background")) scene.background = read_background(r, root["background"]);
    if (root.contains("background_blur")) {
        scene.background_blur = r.number(root["background_blur"], "background_blur");
        if (!(scene.background_blur >= 0.0f && scene.background_blur <= 1.0f))
            r.fail("background_blur", "expected a number from 0 (sharp) to 1 (the roughest mip)");
    }
    if (root.contains("msaa")) {
        const float samples = r.number(root["msaa"], "msaa");
        if (samples != 1.0f && samples != 2.0f && samples != 4.0f && samples != 8.0f)
            r.fail("msaa", "expected 1, 2, 4 or 8 samples per pixel");
        scene.msaa = int(samples);
    }
    if (root.contains("light_culling")) {
        const std::string culling = r.string(root["light_culling"], "light_culling");
        if (culling != "none" && culling != "tiled" && culling != "clustered")
            r.fail("light_culling", "expected \"none\", \"tiled\" or \"clustered\"");
        scene.light_culling = culling == "none" ? "" : culling;
    }
    if (root.contains("lights")) {
        if (!root["lights"].is_array()) r.fail("lights", "expected an array");
        for (std::size_t i = 0; i < root["lights"].size(); ++i)
            scene.lights.push_back(read_light(r, root["lights"][i], "lights[" + std::to_string(i) + "]"));
    } else {
        add_default_lights(scene);
    }
    if (root.contains("camera")) {
        const json& c = root["camera"];
        if (!c.is_object()) r.fail("camera", "expected an object");
        r.check_keys(c, "camera", {"eye", "target", "up", "fov"});
        scene.camera = frame_bounds(scene.bounds());
        if (c.contains("eye")) scene.camera.eye = r.vec3(c["eye"], "camera.eye");
        if (c.contains("target")) scene.camera.target = r.vec3(c["target"], "camera.target");
        if (c.contains("up")) scene.camera.up = r.vec3(c["up"], "camera.up");
        if (c.contains("fov")) scene.camera.fov_y_degrees = r.number(c["fov"], "camera.fov");
        // Cameras that cannot give a picture: no direction, no up, or a field of view a projection cannot have.
        if (glm::length(scene.camera.eye - scene.camera.target) < 1e-6f)
            r.fail(c.contains("target") ? "camera.target" : "camera.eye",
                   c.contains("target") ? "equals camera.eye (the camera has no view direction)"
                                        : "equals the framed target, the bounds' centre (no view direction)");
        if (glm::length(scene.camera.up) < 1e-6f) r.fail("camera.up", "must not be zero");
        if (!(scene.camera.fov_y_degrees >= 1.0f && scene.camera.fov_y_degrees <= 179.0f))
            r.fail("camera.fov", "expected a vertical field of view in degrees from 1 to 179");
        const Bounds b = scene.bounds();
        const float reach = glm::length(scene.camera.eye - b.center()) + b.radius();
        scene.camera.near_plane = std::max(reach * 1e-3f, 1e-3f);
        scene.camera.far_plane = reach * 2.0f;
        scene.has_camera = true;
    }
    return scene;
}

Scene load_json_scene(const std::filesystem::path& path, AssetCache& assets) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string(), 0, "cannot open scene file");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    return parse_json_scene(text, path, assets);
}

}  // namespace

Scene load_scene_json(const std::string& json_text, const std::filesystem::path& path, AssetCache& assets) {
    return parse_json_scene(json_text, path, assets);
}

void add_default_lights(Scene& scene) {
    const Bounds b = scene.bounds();
    Light key;
    key.type = Light::Type::Directional;
    key.direction = glm::normalize(glm::vec3(0.4f, 0.8f, 0.6f));
    key.color = glm::vec3(1.0f, 0.97f, 0.92f);
    key.intensity = 1.5f;
    Light fill;
    fill.type = Light::Type::Directional;
    fill.direction = glm::normalize(glm::vec3(-0.6f, 0.2f, -0.4f));
    fill.color = glm::vec3(0.6f, 0.7f, 1.0f);
    fill.intensity = 0.4f;
    Light rim;
    rim.type = Light::Type::Point;
    rim.position = b.center() + glm::vec3(-0.6f, 0.4f, 0.9f) * b.radius();
    rim.radius = b.radius() * 2.5f;
    rim.color = glm::vec3(1.0f, 0.9f, 0.8f);
    rim.intensity = 1.0f;
    for (Light* light : {&key, &fill, &rim}) light->default_rig = true;
    scene.lights.insert(scene.lights.end(), {key, fill, rim});
    scene.ambient = glm::vec3(0.06f);
}

Scene load_scene(const std::filesystem::path& path, AssetCache& assets) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".json") return load_json_scene(path, assets);
    if (is_gltf_path(path)) return load_gltf_scene(path, assets);
    if (ext != ".obj") throw Error(path.string(), 0, "unknown scene type (expected .obj, .gltf, .glb or .json)");
    Scene scene;
    scene.name = path.filename().string();
    auto model = assets.model(path);
    scene.diagnostics.append(model->diagnostics);
    SceneObject object;
    object.name = path.stem().string();
    object.mesh = assets.make_mesh(model, scene);
    scene.objects.push_back(std::move(object));
    add_default_lights(scene);
    return scene;
}

}  // namespace lucerna
