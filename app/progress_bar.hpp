#pragma once
// One-line progress display on stderr while a run steps: simulated time, step, frame, PPE
// iterations and the estimated wall time left. Shown only when stderr is a terminal (a log
// file or a test's captured stderr never sees the carriage returns).
#include <chrono>
#include <cstdio>

namespace isph {

class ProgressBar {
   public:
    /// Enabled if `wanted` and stderr is a TTY. `t_end` [s] and `frames` (outputs incl. frame 0)
    /// scale the bar.
    ProgressBar(bool wanted, double t_end, int frames);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    /// Redraws the line, at most ten times a second unless `force`.
    void update(double t, long long step, int frame, int ppe_iterations, bool force = false);

    /// Ends the line (newline) so later messages start on a fresh one. Idempotent.
    void finish();

    bool enabled() const { return enabled_; }

   private:
    using Clock = std::chrono::steady_clock;
    bool enabled_ = false, open_line_ = false;
    double t_end_ = 0;
    int frames_ = 0;
    Clock::time_point start_, last_draw_;
};

}  // namespace isph
