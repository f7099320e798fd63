// Counts every malloc-family call. Without sanitizers we interpose malloc and
// friends (glibc's __libc_* do the work); libstdc++'s operator new calls malloc,
// so it is counted too. Under ASan/TSan the sanitizer owns malloc, so we use its
// allocation hook instead.
#include "allocation_counter/allocation_counter.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace {

std::atomic<std::uint64_t> g_allocations{0};
// initial-exec TLS: no allocation on first access from the main executable.
__thread std::uint64_t t_allocations __attribute__((tls_model("initial-exec"))) = 0;

inline void count_allocation() noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_allocations;
}

}  // namespace

namespace allocation_counter {

std::uint64_t allocation_count() noexcept {
  return g_allocations.load(std::memory_order_relaxed);
}

std::uint64_t thread_allocation_count() noexcept {
  return t_allocations;
}

}  // namespace allocation_counter

#if defined(HAND_SANITIZER_ALLOCATOR)

#include <sanitizer/allocator_interface.h>

namespace {

void on_malloc(const volatile void* /*memory*/, std::size_t /*size*/) {
  count_allocation();
}
void on_free(const volatile void* /*memory*/) {}

const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);

}  // namespace

#else

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* memory, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* memory);

void* malloc(std::size_t size) {
  count_allocation();
  return __libc_malloc(size);
}

void* calloc(std::size_t count, std::size_t size) {
  count_allocation();
  return __libc_calloc(count, size);
}

void* realloc(void* memory, std::size_t size) {
  count_allocation();
  return __libc_realloc(memory, size);
}

void* memalign(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** result, std::size_t alignment, std::size_t size) {
  count_allocation();
  void* memory = __libc_memalign(alignment, size);
  if (memory == nullptr) {
    return 12;  // ENOMEM
  }
  *result = memory;
  return 0;
}

void free(void* memory) {
  __libc_free(memory);
}
}

#endif
