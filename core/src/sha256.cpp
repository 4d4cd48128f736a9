// SHA-256 through OpenSSL's EVP interface (Debian libssl), streamed in 1 MiB blocks.
#include <openssl/evp.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

using Ctx = std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)>;

std::string hex(const unsigned char* digest, unsigned int length) {
    static const char* kDigits = "0123456789abcdef";
    std::string out(2 * length, '0');
    for (unsigned int i = 0; i < length; ++i) {
        out[2 * i] = kDigits[digest[i] >> 4];
        out[2 * i + 1] = kDigits[digest[i] & 15];
    }
    return out;
}

std::string finish(EVP_MD_CTX* ctx) {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    if (EVP_DigestFinal_ex(ctx, digest, &length) != 1) return {};
    return hex(digest, length);
}

}  // namespace

std::string sha256(std::string_view bytes) {
    Ctx ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
    if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) return {};
    if (EVP_DigestUpdate(ctx.get(), bytes.data(), bytes.size()) != 1) return {};
    return finish(ctx.get());
}

// Empty string when the file cannot be read.
std::string sha256File(const std::string& path) {
    std::unique_ptr<FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
    if (!file) return {};
    Ctx ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
    if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) return {};
    std::vector<char> buffer(1 << 20);
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), file.get())) > 0)
        if (EVP_DigestUpdate(ctx.get(), buffer.data(), n) != 1) return {};
    if (std::ferror(file.get())) return {};
    return finish(ctx.get());
}

}  // namespace tensorcal
