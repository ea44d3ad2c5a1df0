#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

#include "output_error.hpp"

namespace isph::render::detail {

std::string errno_message(const std::string& what) { return what + ": " + std::strerror(errno); }

TempFile create_temp_beside(const std::string& path) {
    // O_EXCL on a random name instead of mkstemp: mkstemp forces mode 0600 on the final file
    std::random_device rd;
    for (int attempt = 0; attempt < 16; ++attempt) {
        char suffix[16];
        std::snprintf(suffix, sizeof suffix, ".tmp%08x", static_cast<unsigned>(rd()));
        const std::string tmp = path + suffix;
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0) {
            if (errno == EEXIST) continue;
            throw OutputError(path, errno_message("cannot create '" + tmp + "'"));
        }
        std::FILE* f = ::fdopen(fd, "wb");
        if (f == nullptr) {
            const std::string msg = errno_message("cannot open '" + tmp + "'");
            ::close(fd);
            std::remove(tmp.c_str());
            throw OutputError(path, msg);
        }
        return {tmp, f};
    }
    throw OutputError(path, "cannot find a free temporary file name");
}

void rename_into_place(const std::string& from, const std::string& to) {
    if (std::rename(from.c_str(), to.c_str()) != 0) {
        const std::string msg = errno_message("cannot rename '" + from + "' to it");
        std::remove(from.c_str());
        throw OutputError(to, msg);
    }
}

}  // namespace isph::render::detail
