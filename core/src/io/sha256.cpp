// SPDX-License-Identifier: GPL-3.0-or-later
// SHA-256 through nettle (Debian nettle-dev): small, and free of OpenSSL's start-up cost, which
// was a fifth of a short `tensorcal-cli calibrate` run. nettle picks SHA-NI at run time.
#include <nettle/sha2.h>
#include <sys/stat.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

std::string finish(sha256_ctx& ctx) {
    static const char* kDigits = "0123456789abcdef";
    unsigned char digest[SHA256_DIGEST_SIZE];
    sha256_digest(&ctx, SHA256_DIGEST_SIZE, digest);
    std::string out(2 * SHA256_DIGEST_SIZE, '0');
    for (int i = 0; i < SHA256_DIGEST_SIZE; ++i) {
        out[2 * i] = kDigits[digest[i] >> 4];
        out[2 * i + 1] = kDigits[digest[i] & 15];
    }
    return out;
}

}  // namespace

std::string sha256(std::string_view bytes) {
    sha256_ctx ctx;
    sha256_init(&ctx);
    sha256_update(&ctx, bytes.size(), reinterpret_cast<const uint8_t*>(bytes.data()));
    return finish(ctx);
}

// Empty string when the file cannot be read. Regular files only: a FIFO would block here, or
// give the hash of bytes the reader never saw (hash what was read: LogReadOptions::sha256).
std::string sha256File(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
    std::unique_ptr<FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
    if (!file) return {};
    sha256_ctx ctx;
    sha256_init(&ctx);
    std::vector<uint8_t> buffer(1 << 16);  // 64 KiB: a larger buffer costs more in page faults
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), file.get())) > 0)
        sha256_update(&ctx, n, buffer.data());
    if (std::ferror(file.get())) return {};
    return finish(ctx);
}

}  // namespace tensorcal
