// Process-wide settings (see process.hpp).
#include "gerotor/process.hpp"

#include <cstdlib>  // any C library header defines __GLIBC__ on glibc (process.hpp includes none)

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gerotor {

bool keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  bool set = mallopt(M_TRIM_THRESHOLD, 256 << 20) == 1;  // return free heap to the system only above 256 MB
  set = mallopt(M_TOP_PAD, 16 << 20) == 1 && set;          // grow the heap in 16 MB steps
  set = mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1 && set;   // tables below 32 MB from the heap, not fresh mappings
  return set;
#else
  return false;
#endif
}

}  // namespace gerotor
