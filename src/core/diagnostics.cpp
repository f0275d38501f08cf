#include "core/diagnostics.hpp"

#include <atomic>
#include <cstdio>

namespace lucerna {

namespace {
std::atomic<bool> g_echo{false};
}

std::string Diagnostic::text() const {
    std::string where = line > 0 ? file + ":" + std::to_string(line) : file;
    return where + (severity == Severity::Info ? ": info: " : ": warning: ") + message;
}

void Diagnostics::warn(std::string file, int line, std::string message) {
    items_.push_back({std::move(file), line, std::move(message), Severity::Warning});
    if (g_echo && !muted_) std::fprintf(stderr, "%s\n", items_.back().text().c_str());
}

void Diagnostics::info(std::string file, int line, std::string message) {
    items_.push_back({std::move(file), line, std::move(message), Severity::Info});
    if (g_echo && !muted_) std::fprintf(stderr, "%s\n", items_.back().text().c_str());
}

const Diagnostic* Diagnostics::first_warning(std::size_t from) const {
    for (std::size_t i = from; i < items_.size(); ++i)
        if (items_[i].severity == Severity::Warning) return &items_[i];
    return nullptr;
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
