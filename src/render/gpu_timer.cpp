#include "render/gpu_timer.hpp"

#include "gl/finish.hpp"

namespace lucerna {

void GpuTimer::collect(Slot& slot, bool wait) {
    if (!slot.pending || slot.used == 0) return;
    if (!wait && !slot.queries[std::size_t(slot.used - 1)].second.available()) return;
    results_.clear();
    for (int i = 0; i < slot.used; ++i) {
        auto& [name, query] = slot.queries[std::size_t(i)];
        results_.emplace_back(name, double(query.result()) * 1e-6);
    }
    slot.pending = false;
}

void GpuTimer::begin_frame() {
    frame_ = (frame_ + 1) % kLatency;
    Slot& slot = slots_[std::size_t(frame_)];
    collect(slot, true);  // issued kLatency frames ago: done on any sane driver, so this does not stall
    slot.used = 0;
    cpu_results_.clear();
}

void GpuTimer::begin(const std::string& pass) {
    if (sync_) gl::finish();  // the previous work must not count towards this pass
    cpu_results_.emplace_back(pass, 0.0);
    cpu_start_ = std::chrono::steady_clock::now();
    Slot& slot = slots_[std::size_t(frame_ < 0 ? 0 : frame_)];
    if (slot.used == int(slot.queries.size())) slot.queries.emplace_back(pass, gl::Query(GL_TIME_ELAPSED));
    slot.queries[std::size_t(slot.used)].first = pass;
    slot.queries[std::size_t(slot.used)].second.begin();
    ++slot.used;
    slot.pending = true;
}

void GpuTimer::end() {
    glEndQuery(GL_TIME_ELAPSED);
    if (sync_) gl::finish();
    if (!cpu_results_.empty())
        cpu_results_.back().second =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpu_start_).count();
}

std::vector<std::pair<std::string, double>> GpuTimer::resolve_now() {
    Slot& slot = slots_[std::size_t(frame_ < 0 ? 0 : frame_)];
    if (slot.used == 0) return {};  // this frame timed nothing: results_ still holds an older frame's passes
    collect(slot, true);
    return results_;
}

}  // namespace lucerna
