#include "symmetric_kernels.hpp"

#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace navtune::filter::kernels {

namespace portable {
#define NAVTUNE_KERNEL_SSE2 0
#include "symmetric_kernels.inc"
#undef NAVTUNE_KERNEL_SSE2
}  // namespace portable

namespace sse2 {
#if defined(__SSE2__)
#define NAVTUNE_KERNEL_SSE2 1
#else  // no SSE2 here: the "sse2" build is the portable code again
#define NAVTUNE_KERNEL_SSE2 0
#endif
#include "symmetric_kernels.inc"
#undef NAVTUNE_KERNEL_SSE2
}  // namespace sse2

}  // namespace navtune::filter::kernels
