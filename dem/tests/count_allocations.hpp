#pragma once
/// \file count_allocations.hpp
/// A replacement of the global operator new that counts its calls while
/// `counting` is true, for the tests that no time loop allocates
/// (dem/tests/sim/test_allocation.cpp, tests/coupling/test_bridge_allocation.cpp).
/// It defines the replaceable operators: include it in exactly one
/// translation unit of a test program.
#include <atomic>
#include <cstdlib>
#include <new>

namespace count_allocations {
inline std::atomic<bool> counting{false};
inline std::atomic<long> allocations{0};

inline void* counted(std::size_t n)
{
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}

inline void* counted_aligned(std::size_t n, std::align_val_t a)
{
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    const std::size_t al = static_cast<std::size_t>(a);
    if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;  // size a multiple of the alignment
    throw std::bad_alloc();
}
}  // namespace count_allocations

void* operator new(std::size_t n) { return count_allocations::counted(n); }
void* operator new[](std::size_t n) { return count_allocations::counted(n); }
void* operator new(std::size_t n, std::align_val_t a) { return count_allocations::counted_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return count_allocations::counted_aligned(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
