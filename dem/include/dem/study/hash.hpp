#pragma once
/// \file hash.hpp
/// SHA-256 (FIPS 180-4), for cache keys of study runs. A cryptographic hash is
/// more than a cache needs, but it is stable across compilers, platforms and
/// versions, and its collisions are not a practical concern.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace dem::study {

/// Incremental SHA-256.
class Sha256 {
public:
    Sha256();
    void update(std::string_view data);
    /// Adds a length-prefixed field, so that ("ab","c") and ("a","bc") differ.
    void field(std::string_view data);
    /// The digest as 64 lowercase hex digits; the object is then spent.
    std::string hex();

private:
    void block(const unsigned char* p);
    std::array<std::uint32_t, 8> h_;
    unsigned char buf_[64];
    std::size_t n_buf_ = 0;
    std::uint64_t n_bytes_ = 0;
};

/// SHA-256 of `data` as 64 lowercase hex digits.
std::string sha256_hex(std::string_view data);

}  // namespace dem::study
