#include "progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>

namespace isph {
namespace {

std::string duration_text(double s) {
    char buf[32];
    const long long t = static_cast<long long>(s + 0.5);
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%lldh%02lldm", t / 3600, t / 60 % 60);
    else if (t >= 60)
        std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%llds", t);
    return buf;
}

}  // namespace

ProgressBar::ProgressBar(bool wanted, double t_end, int frames)
    : enabled_(wanted && ::isatty(STDERR_FILENO) == 1),
      t_end_(t_end),
      frames_(frames),
      start_(Clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double t, long long step, int frame, int ppe_iterations, bool force) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    if (!force && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    const double f = t_end_ > 0 ? std::clamp(t / t_end_, 0.0, 1.0) : 1.0;
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(f * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::string eta = f > 0 ? duration_text(elapsed * (1 - f) / f) : "?";
    std::fprintf(stderr,
                 "\r[%s] t = %.4f / %.4f s  step %lld  frame %d/%d  PPE %d it  ETA %s\033[K",
                 bar.c_str(), t, t_end_, step, frame, frames_ - 1, ppe_iterations, eta.c_str());
    std::fflush(stderr);
    open_line_ = true;
}

void ProgressBar::finish() {
    if (!open_line_) return;
    std::fputc('\n', stderr);
    std::fflush(stderr);
    open_line_ = false;
}

}  // namespace isph
