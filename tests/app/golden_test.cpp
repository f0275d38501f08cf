// Golden images of scenes our own code makes (the demo): forward, deferred, a debug view, many lights, both tangent
// methods. The Nanosuit cases are in tests/app_assets (labels app and assets).
#include "support/golden.hpp"

#include <gtest/gtest.h>

namespace lucerna::test {
namespace {

TEST(Golden, DemoScene) {
    int checked = 0;
    for (const GoldenCase& c : golden_cases()) {
        if (c.needs_assets()) continue;
        SCOPED_TRACE(c.name);
        check_golden(c);
        ++checked;
    }
    EXPECT_GE(checked, 7) << "tests/golden/cases.txt lost its demo cases";
}

}  // namespace
}  // namespace lucerna::test
