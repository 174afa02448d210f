// Linked into every target of a sanitized build (MAPRAY_SANITIZE, CMakeLists.txt): the global
// operator new throws std::bad_alloc when an allocation cannot be made, as the C++ library's
// does. AddressSanitizer's own operator new reports "out of memory" and ends the process
// instead, whatever its options say; a damaged asset can make a library ask for any size
// (OpenVDB allocates the compressed size it reads from a file), and the sanitized suite must
// see the clean error users get. Allocations go through malloc and free, which the sanitizer
// still checks (allocator_may_return_null=1 lets malloc return null for a size it cannot serve).
#if defined(__SANITIZE_ADDRESS__)

#include <cstdlib>
#include <new>

namespace {

void* allocate(std::size_t size) {
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

#endif
