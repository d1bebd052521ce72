#pragma once
// Force-included (-include) into every file of the allocation test's own build of the core
// (tests/unit/CMakeLists.txt). With EIGEN_RUNTIME_NO_MALLOC, Eigen checks each of its heap allocations
// against Eigen::internal::set_is_malloc_allowed(). eigen_assert is redefined to check in Release builds
// too (the plain one is compiled out there) and, when a check fails, to count it and throw: a refused
// allocation inside a noexcept kernel then ends the test binary, loudly.
#include <atomic>
#include <stdexcept>

namespace lemmm::test {
inline std::atomic<long> eigen_assert_failures{0};
struct EigenAssertFailure : std::logic_error {
  using std::logic_error::logic_error;
};
[[noreturn]] inline void eigenAssertFailed(const char* condition) {
  eigen_assert_failures.fetch_add(1, std::memory_order_relaxed);
  throw EigenAssertFailure(condition);
}
}  // namespace lemmm::test

#define eigen_assert(x)                             \
  do {                                              \
    if (!(x)) ::lemmm::test::eigenAssertFailed(#x); \
  } while (false)
