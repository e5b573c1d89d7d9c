// SHA-256 digests of inputs, so a bundle can tell when its spec or map changed.
#pragma once

#include <string>
#include <string_view>

namespace vrpc {

/// The SHA-256 of `data` as 64 lowercase hex digits (OpenSSL's EVP digest).
std::string sha256_hex(std::string_view data);

}  // namespace vrpc
