#include "atomic_write.hpp"

#include <unistd.h>

#include <charconv>
#include <cstdio>

#include "render/atomic_file.hpp"
#include "render/output_error.hpp"

namespace isph {

void write_file_atomically(const std::string& path, std::string_view data, bool sync) {
    render::detail::TempFile tmp = render::detail::create_temp_beside(path);
    std::string why;
    if (std::fwrite(data.data(), 1, data.size(), tmp.file) != data.size())
        why = render::detail::errno_message("cannot write '" + tmp.tmp_path + "'");
    if (sync && why.empty() && (std::fflush(tmp.file) != 0 || ::fsync(::fileno(tmp.file)) != 0))
        why = render::detail::errno_message("cannot flush '" + tmp.tmp_path + "'");
    if (std::fclose(tmp.file) != 0 && why.empty())
        why = render::detail::errno_message("cannot close '" + tmp.tmp_path + "'");
    if (!why.empty()) {
        std::remove(tmp.tmp_path.c_str());
        throw render::OutputError(path, why);
    }
    render::detail::rename_into_place(tmp.tmp_path, path);
}

std::string shortest(double v) {
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace isph
