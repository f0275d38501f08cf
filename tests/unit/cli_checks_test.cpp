// The command line's checks without running anything: render sizes against the memory estimate and the driver's
// limits, output file types.
#include "app/cli_checks.hpp"

#include <gtest/gtest.h>

namespace lucerna::test {
namespace {

std::string usage_message(const std::function<void()>& f) {
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    }
    return "no usage error";
}

TEST(CliChecks, SizesBeyondTheMemoryEstimateAreRefusedWithIt) {
    EXPECT_EQ(render_memory_estimate(1280, 720), 1280u * 720u * kRenderBytesPerPixel);
    EXPECT_NO_THROW(check_render_memory("--size", 1280, 720));
    EXPECT_NO_THROW(check_render_memory("--size", 7680, 4320));  // 8K UHD: about 1.6 GB
    const std::string m = usage_message([] { check_render_memory("--size", 8192, 8192); });
    EXPECT_NE(m.find("--size 8192x8192: about 3.2 GB for one frame"), std::string::npos) << m;
    EXPECT_NE(m.find("limit of 2.0 GB"), std::string::npos) << m;
}

TEST(CliChecks, SizesBeyondTheDriverAreRefused) {
    const gl::TargetLimits old_llvmpipe{
        .texture_size = 8192, .renderbuffer_size = 8192, .max_width = 8192, .max_height = 8192};
    EXPECT_NO_THROW(check_render_size_against_driver("--size", 8192, 16, old_llvmpipe));
    const std::string m = usage_message([&] { check_render_size_against_driver("--size", 16, 8193, old_llvmpipe); });
    EXPECT_NE(m.find("--size 16x8193: beyond this driver's limits of 8192x8192"), std::string::npos) << m;
    EXPECT_NO_THROW(check_render_size_against_driver("--size", 16384, 16384, gl::TargetLimits{}));  // unknown
}

TEST(CliChecks, OutputTypesByExtension) {
    EXPECT_EQ(image_file_type("-o", "a/b.png"), ImageFileType::Png);
    EXPECT_EQ(image_file_type("-o", "b.PNG"), ImageFileType::Png);
    EXPECT_EQ(image_file_type("-o", "b.jpg"), ImageFileType::Jpeg);
    EXPECT_EQ(image_file_type("-o", "b.Jpeg"), ImageFileType::Jpeg);
    EXPECT_NE(usage_message([] { image_file_type("-o", "b.bmp"); }).find("-o 'b.bmp': expected a .png, .jpg or .jpeg"),
              std::string::npos);
    EXPECT_NE(usage_message([] { image_file_type("-o", "noext"); }), "no usage error");
}

TEST(CliChecks, MsaaBeyondTheDriverIsRefusedNamingWhatItOffers) {
    EXPECT_NO_THROW(check_msaa_against_driver("--msaa", 4, {1, 2, 4}));
    EXPECT_NO_THROW(check_msaa_against_driver("--msaa", 1, {1}));
    const std::string m = usage_message([] { check_msaa_against_driver("--msaa", 8, {1, 2, 4}); });
    EXPECT_NE(m.find("--msaa 8: this driver offers 1, 2, 4 samples"), std::string::npos) << m;
    // Multisampled targets count in the memory estimate.
    EXPECT_GT(render_memory_estimate(1280, 720, 8), render_memory_estimate(1280, 720, 4));
    EXPECT_EQ(render_memory_estimate(1280, 720, 1), render_memory_estimate(1280, 720));
}

}  // namespace
}  // namespace lucerna::test
