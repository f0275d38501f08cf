#pragma once
// Small text helpers: a block-buffered line reader for the MTL parser, whose line endings and numbering match
// tinyobjloader's (so the lines we report are the lines it parsed), and the trimming, printable-quoting and strict
// number parsing that the OBJ parser (which scans the mapped file itself, obj_parse.cpp) and the MTL parser share.
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace lucerna::text {

// Reads a stream line by line. '\n', "\r\n" and a lone '\r' each end a line; a last line without an ending counts.
// Memory is one block plus the longest line.
class LineReader {
public:
    explicit LineReader(std::istream& in, std::size_t block_size = std::size_t(1) << 16);
    // The next line without its ending; the view stays valid until the next call. False at the end.
    bool next(std::string_view& line);
    long line_number() const { return line_; }
    std::size_t bytes_read() const { return bytes_; }

private:
    bool refill();  // false when nothing more could be read

    std::istream& in_;
    std::vector<char> buffer_;
    std::size_t begin_ = 0;    // start of the unread data
    std::size_t end_ = 0;      // end of the valid data
    std::size_t scanned_ = 0;  // offset from begin_ already known to hold no line ending
    bool eof_ = false;
    long line_ = 0;
    std::size_t bytes_ = 0;
};

inline bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

// Strips spaces and tabs at both ends.
std::string_view trim(std::string_view s);
// Returns the next space/tab-delimited token of `rest` and advances past it (empty when none is left).
// Inline: the OBJ scan calls it for every number in the file.
inline std::string_view next_token(std::string_view& rest) {
    const char* p = rest.data();
    const char* end = p + rest.size();
    while (p < end && is_blank(*p)) ++p;
    const char* start = p;
    while (p < end && !is_blank(*p)) ++p;
    rest = std::string_view(p, std::size_t(end - p));
    return std::string_view(start, std::size_t(p - start));
}
// Case-insensitive ASCII comparison.
bool iequals(std::string_view a, std::string_view b);

// The whole token must be a finite number that fits a float ("1", "-.5", "1e-3", "+2"; not "nan", "1x", "1e99").
bool parse_float(std::string_view token, float& out);
// Whether parse_float would accept the token, mostly without converting it (the OBJ scan only validates).
bool is_float(std::string_view token);
// The whole token must be a decimal integer that fits an int (a leading '+' is allowed).
bool parse_int(std::string_view token, int& out);

// The text for a message: bytes outside printable ASCII become \xNN, and long text is cut (binary input stays readable
// and the JSON report valid UTF-8).
std::string printable(std::string_view s, std::size_t max_chars = 60);

// Clamps a line count to the int that lucerna::Error and Diagnostics take.
int line_int(long line);

}  // namespace lucerna::text
