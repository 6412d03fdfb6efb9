// SHA-256 (FIPS 180-4) of bytes and of a file: the identity of a firmware image in a sweep's
// manifest (docs/pil.md). Checked against the FIPS 180-2 example messages and Python's hashlib.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace sil {

/// The SHA-256 digest of n bytes.
std::array<std::uint8_t, 32> sha256(const void* data, std::size_t n);

/// Lower-case hex of the SHA-256 digest of n bytes.
std::string sha256_hex(const void* data, std::size_t n);

/// Lower-case hex of the SHA-256 digest of a regular file's bytes (read without following a link
/// at its last component); throws std::runtime_error naming the file.
std::string sha256_file_hex(const std::string& path);

}  // namespace sil
