// handsim's allocation counter: interposes malloc and friends (glibc's
// __libc_* do the work; libstdc++'s operator new calls malloc) and counts
// per thread, so the runner can count what the RT cycle allocates after
// arming. Linked into the handsim executable only: the sim library must not
// carry a malloc of its own (test binaries link tests/support's counter).
// Under sanitizers their allocator owns malloc; we use its hook instead.
#include "handsim_allocation_counter.hpp"

#include <cstddef>
#include <cstdint>

namespace {

// initial-exec TLS: reading it never allocates.
__thread std::uint64_t t_allocations __attribute__((tls_model("initial-exec"))) = 0;

}  // namespace

std::uint64_t handsim_thread_allocations() noexcept {
  return t_allocations;
}

#if defined(HAND_SANITIZER_ALLOCATOR)

#include <sanitizer/allocator_interface.h>

namespace {

void on_malloc(const volatile void* /*memory*/, std::size_t /*size*/) {
  ++t_allocations;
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

void* malloc(std::size_t size) {
  ++t_allocations;
  return __libc_malloc(size);
}

void* calloc(std::size_t count, std::size_t size) {
  ++t_allocations;
  return __libc_calloc(count, size);
}

void* realloc(void* memory, std::size_t size) {
  ++t_allocations;
  return __libc_realloc(memory, size);
}

void* memalign(std::size_t alignment, std::size_t size) {
  ++t_allocations;
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++t_allocations;
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** result, std::size_t alignment, std::size_t size) {
  ++t_allocations;
  void* memory = __libc_memalign(alignment, size);
  if (memory == nullptr) {
    return 12;  // ENOMEM
  }
  *result = memory;
  return 0;
}
}

#endif
