// SPDX-License-Identifier: GPL-3.0-or-later
// Output paths that would destroy an input: compared by device and inode (hard links,
// symlinks and "./x" vs "x" are one file), and by the resolved folder for outputs that do not
// exist yet.
#include <sys/stat.h>

#include <climits>
#include <cstdlib>
#include <optional>

#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

struct Identity {
    bool exists = false;
    dev_t dev = 0;
    ino_t ino = 0;
    std::string resolved;  // realpath of the folder + '/' + name, when it does not exist
};

Identity identify(const std::string& path) {
    Identity id;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        id.exists = true;
        id.dev = st.st_dev;
        id.ino = st.st_ino;
        return id;
    }
    const auto slash = path.find_last_of('/');
    const std::string folder =
        slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    char buf[PATH_MAX];
    id.resolved = (::realpath(folder.c_str(), buf) ? std::string(buf) : folder) + "/" + name;
    return id;
}

bool same(const Identity& a, const Identity& b) {
    if (a.exists != b.exists) return false;
    return a.exists ? a.dev == b.dev && a.ino == b.ino : a.resolved == b.resolved;
}

}  // namespace

Status checkOutputPaths(const std::vector<std::string>& outputs,
                        const std::vector<std::string>& inputs) {
    std::vector<Identity> in;
    for (const std::string& i : inputs) in.push_back(i.empty() ? Identity{} : identify(i));
    std::vector<std::pair<const std::string*, Identity>> seen;
    for (const std::string& o : outputs) {
        if (o.empty()) continue;
        struct stat st {};
        if (::stat(o.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
            return Status::error(StatusCode::BadInput,
                                 o + ": exists and is not a regular file (a folder, device or "
                                     "FIFO); refusing to replace it: write to a regular file");
        const Identity id = identify(o);
        for (std::size_t k = 0; k < inputs.size(); ++k)
            if (!inputs[k].empty() && id.exists && in[k].exists && same(id, in[k]))
                return Status::error(StatusCode::BadInput,
                                     o + ": is the same file as the input " + inputs[k] +
                                         "; refusing to overwrite an input (choose another "
                                         "output name)");
        for (const auto& [name, other] : seen)
            if (same(id, other))
                return Status::error(StatusCode::BadInput, o + ": is the same file as the output " +
                                                               *name +
                                                               "; give each output its "
                                                               "own name");
        seen.emplace_back(&o, id);
    }
    return Status::success();
}

}  // namespace tensorcal
