#include "core/diagnostics.hpp"

#include <atomic>
#include <cstdio>

namespace lucerna {

namespace {
std::atomic<bool> g_echo{false};
}

std::string Diagnostic::text() const {
    std::string where = line > 0 ? file + ":" + std::to_string(line) : file;
    return where + ": warning: " + message;
}

void Diagnostics::warn(std::string file, int line, std::string message) {
    items_.push_back({std::move(file), line, std::move(message)});
    if (g_echo) std::fprintf(stderr, "%s\n", items_.back().text().c_str());
}

bool Diagnostics::contains(const std::string& needle) const {
    for (const auto& d : items_)
        if (d.text().find(needle) != std::string::npos) return true;
    return false;
}

void Diagnostics::append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

void Diagnostics::set_echo(bool echo) {
    g_echo = echo;
}

}  // namespace lucerna
