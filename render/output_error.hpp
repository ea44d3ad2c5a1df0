#pragma once
// OutputError: a file could not be written (PNG, MP4). Carries the path so callers and tests
// can say which output failed.
#include <stdexcept>
#include <string>

namespace isph::render {

/// Thrown when an output file cannot be created, written or renamed into place.
/// what() is "<path>: <reason>".
class OutputError : public std::runtime_error {
   public:
    OutputError(const std::string& path, const std::string& reason)
        : std::runtime_error(path + ": " + reason), path_(path) {}

    /// The output path that failed (the final path, not the temporary one).
    const std::string& path() const { return path_; }

   private:
    std::string path_;
};

}  // namespace isph::render
