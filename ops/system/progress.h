// progress.h: the progress line a long run shows on stderr when stderr is a terminal: the step,
// the share of the job done and an estimate of the time left, rewritten in place. Nothing when
// stderr is piped or redirected, or after setProgressQuiet(true) (--quiet).
#pragma once
#include <string_view>

namespace gk {

void setProgressQuiet(bool quiet);
// Whether progress() prints anything: stderr is a terminal and not quiet.
bool progressShown();
// The job is at `step`, with `done` (0..1) of it behind; the time left is extrapolated from the
// time since the first call. done >= 1 clears the line (call it before printing results).
void progress(std::string_view step, double done);

}  // namespace gk
