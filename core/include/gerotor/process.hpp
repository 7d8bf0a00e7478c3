// Process-wide settings for programs that analyse many designs (the GUI, the CLI's studies).
#pragma once

namespace gerotor {

/// Asks the C library's allocator to keep freed memory for the next analysis rather than return it to
/// the system and fault it in again: an analysis allocates and frees some hundreds of kilobytes of
/// tables, and with glibc's defaults (trim above 128 kB of free heap, mmap above 128 kB) that churn is
/// about two thirds of a full analysis at the default resolution (benchmark full_pump_analysis,
/// aerospace example: 0.76 ms, 0.23 ms with the allocator so set). The process keeps at most its peak
/// use. glibc only; elsewhere it
/// does nothing. Call once, early in main(). True when the allocator took the settings (glibc; false under a sanitizer's allocator).
bool keep_freed_memory_for_reuse();

}  // namespace gerotor
