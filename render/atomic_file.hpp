#pragma once
// Write-then-rename helpers shared by the PNG and MP4 writers, so that an output path only
// ever holds a complete file.
#include <cstdio>
#include <string>

namespace isph::render::detail {

/// A new, exclusively created temporary file next to `path` ("<path>.tmp<random>"), opened
/// for binary writing with the usual 0666 & ~umask permissions. Throws OutputError(path, ...).
struct TempFile {
    std::string tmp_path;
    std::FILE* file = nullptr;
};
TempFile create_temp_beside(const std::string& path);

/// Renames `from` over `to`; on failure removes `from` and throws OutputError(to, ...).
void rename_into_place(const std::string& from, const std::string& to);

/// "<what>: <strerror(errno)>" for error messages.
std::string errno_message(const std::string& what);

}  // namespace isph::render::detail
