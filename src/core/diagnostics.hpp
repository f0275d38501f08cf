#pragma once
// Warnings gathered while loading (ignored statements, missing textures, suspicious materials). Loaders append here
// instead of printing, so `lucerna info --json` can list them and tests can assert on them.
#include <string>
#include <vector>

namespace lucerna {

// Info-level notes describe something unusual but harmless (polygons triangulated, a flat specular term); they are
// listed like warnings but never make a strict load fail.
enum class Severity { Warning, Info };

struct Diagnostic {
    std::string file;
    int line = 0;  // 0 = the file as a whole
    std::string message;
    Severity severity = Severity::Warning;
    std::string text() const;  // "file:line: warning: message" (or "info: ")
};

class Diagnostics {
public:
    void warn(std::string file, int line, std::string message);
    void info(std::string file, int line, std::string message);
    // The first warning (not info) from index `from` on, or nullptr: what a strict load turns into an error.
    const Diagnostic* first_warning(std::size_t from = 0) const;
    const std::vector<Diagnostic>& items() const { return items_; }
    bool empty() const { return items_.empty(); }
    std::size_t size() const { return items_.size(); }
    // True if any warning (file, line or message) contains `needle`.
    bool contains(const std::string& needle) const;
    void append(const Diagnostics& other);
    // Also print each new warning to stderr as it arrives (the CLI turns this on).
    static void set_echo(bool echo);
    // Never echo this list's warnings (collected on a worker thread, to be added to another list later).
    void mute() { muted_ = true; }

private:
    std::vector<Diagnostic> items_;
    bool muted_ = false;
};

}  // namespace lucerna
