// tinygltf's implementation, compiled once here (Debian ships the header; its shared library would bring its own
// stb_image decoding, which we do not want).
#define TINYGLTF_IMPLEMENTATION
#include "assets/tinygltf_config.hpp"
