#pragma once
// Where a benchmark ran, for the report: driver, CPU, thread setting, source commit, date.
#include <string>

namespace lucerna::bench {

struct Environment {
    std::string gl_renderer;     // GL_RENDERER
    std::string gl_version;      // GL_VERSION
    std::string gl_platform;     // EGL "device" (a GPU) or "surfaceless" (Mesa's software path)
    std::string cpu;             // model name from /proc/cpuinfo
    unsigned cpu_threads = 0;    // hardware threads
    std::string lp_num_threads;  // $LP_NUM_THREADS (llvmpipe's rasteriser threads), "" if unset
    std::string commit;          // `git rev-parse --short HEAD` of the source tree, "unknown" without git
    bool tree_modified = false;  // tracked files differ from the commit
    std::string date_utc;        // ISO 8601
};

// Needs a current GL context.
Environment capture_environment(const std::string& gl_platform);

}  // namespace lucerna::bench
