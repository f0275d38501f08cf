// The OBJ statement parser on its own, on memory laid out the way a memory-mapped file is.
#include "assets/obj_parse.hpp"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace lucerna {
namespace {

// The text at the very start of a page whose predecessor is PROT_NONE: a read before its first byte faults.
class GuardedText {
public:
    explicit GuardedText(const std::string& text) : page_(std::size_t(sysconf(_SC_PAGESIZE))) {
        length_ = page_ + (text.size() + 1 + page_ - 1) / page_ * page_;  // zero bytes after it, like a mapped file
        base_ = mmap(nullptr, length_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (base_ == MAP_FAILED) throw std::runtime_error("mmap failed");
        if (mprotect(base_, page_, PROT_NONE) != 0) throw std::runtime_error("mprotect failed");
        std::memcpy(data(), text.data(), text.size());
    }
    ~GuardedText() { munmap(base_, length_); }
    GuardedText(const GuardedText&) = delete;
    GuardedText& operator=(const GuardedText&) = delete;
    char* data() const { return static_cast<char*>(base_) + page_; }

private:
    std::size_t page_, length_ = 0;
    void* base_ = nullptr;
};

// A text of 256 KiB or more is sampled to reserve its arrays, the first sample from its first byte: when that byte
// is '\n', the sampler must not look at the byte before it (it read text[-1]).
TEST(ObjParse, SamplingReadsNothingBeforeATextThatStartsWithANewline) {
    std::string text = "\n";
    int faces = 0;
    while (text.size() < (std::size_t(300) << 10)) {
        text += "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n";
        ++faces;
    }
    ASSERT_GE(text.size(), std::size_t(256) << 10);
    const GuardedText guarded(text);
    obj::Chunk chunk;
    obj::parse_chunk(guarded.data(), text.size(), chunk);
    EXPECT_EQ(chunk.positions.size(), std::size_t(faces) * 9);
    EXPECT_EQ(chunk.faces.size(), std::size_t(faces));
    EXPECT_EQ(chunk.lines, 1 + 4 * faces);
    EXPECT_TRUE(chunk.notes.empty());
}

}  // namespace
}  // namespace lucerna
