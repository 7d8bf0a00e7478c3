// Process-wide settings (see process.hpp).
#include "gerotor/process.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gerotor {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  mallopt(M_TRIM_THRESHOLD, 256 << 20);  // return free heap to the system only above 256 MB
  mallopt(M_TOP_PAD, 16 << 20);          // grow the heap in 16 MB steps
  mallopt(M_MMAP_THRESHOLD, 32 << 20);   // tables below 32 MB come from the heap, not fresh mappings
#endif
}

}  // namespace gerotor
