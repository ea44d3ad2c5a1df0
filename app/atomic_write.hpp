#pragma once
// Whole-file writes for the driver's text outputs (VTK, .pvd, CSV, run.json): the data go to a
// temporary file beside the target, which is then renamed over it, so a reader (ParaView
// polling the .pvd, a script tailing probes.csv) never sees a half-written file.
#include <string>
#include <string_view>

namespace isph {

/// Writes `data` to `path` atomically. `sync`: the data are on disk (fsync) before the rename,
/// so that a crash of the machine, not only of the process, never leaves the name on an
/// incomplete file (checkpoints). Throws render::OutputError naming `path` on failure.
void write_file_atomically(const std::string& path, std::string_view data, bool sync = false);

/// Shortest decimal text that reads back as exactly `v` ("0.025", "1e-09", "nan").
std::string shortest(double v);

}  // namespace isph
