#include "app/bench/bench_modes.hpp"

namespace lucerna::bench {

const std::vector<const ModeSpec*>& all_modes() {
    return uniform_render_modes();
}

const ModeSpec& reference_mode() {
    return forward_mode();
}

const ImageTolerance& check_tolerance(const ModeSpec& mode, const ModeSpec& reference) {
    return &mode == &forward_mode() && &reference != &mode ? reference.tolerance : mode.tolerance;
}

const ModeSpec* find_mode(std::string_view name) {
    const ModeSpec* mode = find_render_mode(name);
    return mode && mode->uniform() ? mode : nullptr;
}

std::string mode_names() {
    return render_mode_names(true);
}

}  // namespace lucerna::bench
