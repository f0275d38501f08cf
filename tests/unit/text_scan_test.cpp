// Line reading and strict number parsing shared by the OBJ scan and the MTL parser.
#include "assets/text_scan.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace lucerna::text {
namespace {

std::vector<std::string> lines(const std::string& s, std::size_t block) {
    std::istringstream in(s);
    LineReader r(in, block);
    std::vector<std::string> out;
    std::string_view l;
    while (r.next(l)) out.emplace_back(l);
    return out;
}

TEST(LineReader, EndingsMatchTinyobjloader) {
    using V = std::vector<std::string>;
    for (std::size_t block : {1u, 2u, 3u, 7u, 1024u}) {
        EXPECT_EQ(lines("a\nb\r\nc\rd", block), (V{"a", "b", "c", "d"})) << block;
        EXPECT_EQ(lines("a\n\nb\n", block), (V{"a", "", "b"})) << block;
        EXPECT_EQ(lines("\r\n\r\n", block), (V{"", ""})) << block;
        EXPECT_EQ(lines("", block), V{}) << block;
        EXPECT_EQ(lines("a long line that spans blocks\nx", block), (V{"a long line that spans blocks", "x"}));
    }
}

TEST(LineReader, CountsLinesAndBytes) {
    std::istringstream in("one\ntwo\nthree");
    LineReader r(in, 4);
    std::string_view l;
    while (r.next(l)) {
    }
    EXPECT_EQ(r.line_number(), 3);
    EXPECT_EQ(r.bytes_read(), 13u);
}

TEST(Numbers, FloatsAreStrict) {
    float f = 0;
    EXPECT_TRUE(parse_float("1", f) && f == 1.0f);
    EXPECT_TRUE(parse_float("-.5", f) && f == -0.5f);
    EXPECT_TRUE(parse_float("+2e-1", f) && f == 0.2f);
    EXPECT_TRUE(parse_float(".8e-001", f) && f == 0.08f);
    EXPECT_TRUE(parse_float("5.", f) && f == 5.0f);
    EXPECT_TRUE(parse_float("1e-60", f) && f == 0.0f);
    for (const char* bad : {"", "+", "-", "nan", "-nan", "inf", "1.#IND", "1x", "1e39", "1e400", "0x10", "++1", "1 "})
        EXPECT_FALSE(parse_float(bad, f)) << bad;
}

TEST(Numbers, ValidationAgreesWithConversion) {
    float f = 0;
    const char* tokens[] = {"0",
                            "-0",
                            "1.5",
                            "+.5",
                            "5.",
                            ".",
                            "1e",
                            "1e+",
                            "1e-5",
                            "3.4e38",
                            "3.5e38",
                            "-3.4e38",
                            "340282346638528859811704183484516925440",
                            "340282366920938463463374607431768211456",
                            "0.00000000000000000000000000000000000000000000001",
                            "1e-99999999999",
                            "1e99999999999",
                            "12345678901234567890",
                            "00000000000000000000000000000000000000000001",
                            "1..2",
                            "--1",
                            "1e5.5",
                            "e5",
                            "+",
                            "nan",
                            "Infinity",
                            "0x1p3",
                            "1,5"};
    for (const char* t : tokens) EXPECT_EQ(is_float(t), parse_float(t, f)) << t;
    EXPECT_TRUE(is_float("3.4e38"));
    EXPECT_FALSE(is_float("3.5e38"));
    EXPECT_TRUE(is_float("1e-99999999999"));
    EXPECT_FALSE(is_float("1e99999999999"));
}

TEST(Numbers, Integers) {
    int i = 0;
    EXPECT_TRUE(parse_int("42", i) && i == 42);
    EXPECT_TRUE(parse_int("-3", i) && i == -3);
    EXPECT_TRUE(parse_int("+7", i) && i == 7);
    for (const char* bad : {"", "+", "+-1", "1.5", "99999999999", "1a"}) EXPECT_FALSE(parse_int(bad, i)) << bad;
}

TEST(Text, TokensTrimAndPrintable) {
    std::string_view rest = "  a\tbb  c ";
    EXPECT_EQ(next_token(rest), "a");
    EXPECT_EQ(next_token(rest), "bb");
    EXPECT_EQ(next_token(rest), "c");
    EXPECT_EQ(next_token(rest), "");
    EXPECT_EQ(trim(" \t x y \t"), "x y");
    EXPECT_TRUE(iequals("map_Bump", "MAP_bump"));
    EXPECT_FALSE(iequals("map_Bump", "map_Bum"));
    EXPECT_EQ(printable(std::string("a\x01\xff", 3)), "a\\x01\\xff");
    EXPECT_EQ(printable(std::string(100, 'x'), 10), "xxxxxxxxxx...");
}

}  // namespace
}  // namespace lucerna::text
