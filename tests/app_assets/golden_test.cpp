// Golden images of the shared Nanosuit (forward, deferred with lights, a debug view) and of a Khronos glTF test
// (tone mapped, forward and clustered deferred); skipped without the shared
// assets.
#include "support/golden.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

TEST(Golden, Nanosuit) {
    LUCERNA_REQUIRE_ASSETS();
    int checked = 0;
    for (const GoldenCase& c : golden_cases()) {
        if (!c.needs_assets()) continue;
        SCOPED_TRACE(c.name);
        check_golden(c);
        ++checked;
    }
    EXPECT_GE(checked, 5) << "tests/golden/cases.txt lost its Nanosuit and glTF cases";
}

}  // namespace
}  // namespace lucerna::test
