#pragma once
// One exception type for everything a user can get wrong (bad files, bad options): its message already names the
// file and, where there is one, the line, so callers print what() and exit non-zero.
#include <stdexcept>
#include <string>

namespace lucerna {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    // "file:line: message" (line 0 = the file as a whole).
    Error(const std::string& file, int line, const std::string& message)
        : std::runtime_error(format(file, line, message)), file_(file), line_(line) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }

    static std::string format(const std::string& file, int line, const std::string& message) {
        return line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message;
    }

private:
    std::string file_;
    int line_ = 0;
};

}  // namespace lucerna
