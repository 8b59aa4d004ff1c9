#pragma once
/// \file abi.hpp
/// The ABI stamp of libclamdem: a hash of its public headers.
///
/// A program compiled against dem/include outside this CMake project (the
/// OpenFOAM library libdemCoupling, built by wmake) can be left stale when
/// the headers change and only libclamdem is rebuilt; a changed class layout
/// then corrupts memory instead of failing. Such a program includes the
/// generated "dem/core/abi_stamp.hpp" (build/dem/include), which defines
/// CLAMDEM_ABI_STAMP for the headers it is compiled with, and calls
/// check_abi(CLAMDEM_ABI_STAMP, name) before it constructs anything of the library.
/// The stamp is the first 16 hex digits of the SHA-256 of every header's
/// relative path and content (dem/cmake/abi_stamp.cmake); a change to any
/// public header, comments included, changes it.

namespace dem {

/// The stamp of the headers the loaded libclamdem was compiled with.
const char* abi_stamp() noexcept;

/// Throws std::runtime_error, naming `who` (the calling program or library),
/// both stamps and the remedy, when `compiled_with` (the caller's
/// CLAMDEM_ABI_STAMP) differs from abi_stamp().
void check_abi(const char* compiled_with, const char* who);

}  // namespace dem
