#pragma once
// What the stb-based readers (textures, .hdr maps) share: a whole file as bytes, and stb's reason for a failure.
#include <cstdint>
#include <string>
#include <vector>

namespace lucerna {

// Reads the whole file into `out`; false if it cannot be opened or read.
bool read_file_bytes(const std::string& path, std::vector<std::uint8_t>& out);
// stb_image's last failure reason, or "unknown reason".
std::string stb_failure_text();

}  // namespace lucerna
