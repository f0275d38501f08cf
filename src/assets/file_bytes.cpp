#include "assets/file_bytes.hpp"

#include <stb_image.h>

#include <fstream>

namespace lucerna {

bool read_file_bytes(const std::string& path, std::vector<std::uint8_t>& out) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) return false;
    const std::streamoff size = in.tellg();
    if (size < 0) return false;
    out.resize(std::size_t(size));
    in.seekg(0);
    return bool(in.read(reinterpret_cast<char*>(out.data()), size));
}

std::string stb_failure_text() {
    const char* r = stbi_failure_reason();
    return r ? r : "unknown reason";
}

}  // namespace lucerna
