#pragma once
#include <functional>
#include <string>

namespace lucerna::gl {

// Installs a GL debug-output callback on the current context. Errors are counted (tests fail on any); with `echo`,
// errors and performance/portability warnings are printed to stderr.
void install_debug_output(bool echo);
// Number of GL_DEBUG_TYPE_ERROR messages (and high-severity ones) seen since install or the last reset.
int debug_error_count();
const std::string& last_debug_error();
void reset_debug_errors();

}  // namespace lucerna::gl
