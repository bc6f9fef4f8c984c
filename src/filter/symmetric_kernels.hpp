#pragma once
// The EKF's hot loops for an exactly symmetric P (private to the filter module): its covariance
// prediction and Joseph update computed on one triangle and mirrored, which halves the work and
// keeps P exactly symmetric. Ekf15 (ekf15.cpp) states the formulas and takes these only while P,
// Q and R_S are exactly symmetric; they differ from its full arithmetic only by rounding.
//
// Two builds of one source (symmetric_kernels.inc): kernels::sse2 on SSE2 packets and
// kernels::portable in plain C++, both compiled everywhere and tested against each other; the
// filter uses kernels::sse2 where the compiler targets SSE2 (every x86-64), portable elsewhere.
#include "navtune/core/state.hpp"
#include "navtune/filter/process_model.hpp"

namespace navtune::filter::kernels {

/// m rows of 15 doubles padded to 16 with a zero and 16-byte aligned, so that the kernels run on
/// whole packets: K^T, C^T and L = H P (= G^T while P is symmetric), one row per measured entry.
constexpr int kPaddedRow = 16;
struct alignas(16) PaddedRows {
  double v[kStateSize][kPaddedRow];
};

#define NAVTUNE_DECLARE_SYMMETRIC_KERNELS                                                                  \
  /* p <- J p J^T + Q' (pose block times pose_scale, the rest times scale) for an exactly symmetric p;     \
     returns whether the result is exactly symmetric (whether Q is). */                                    \
  bool propagate_symmetric(const ProcessJacobianBlocks& jacobian, const StateMatrix& q, double pose_scale, \
                           double scale, StateMatrix& p);                                                  \
  /* p <- p - K L + C K^T for an update symmetric in exact arithmetic (P and R_S exactly symmetric). */    \
  void joseph_symmetric(int m, const PaddedRows& gain, const PaddedRows& correction, const PaddedRows& l,  \
                        StateMatrix& p);

namespace sse2 {
NAVTUNE_DECLARE_SYMMETRIC_KERNELS
}
namespace portable {
NAVTUNE_DECLARE_SYMMETRIC_KERNELS
}
#undef NAVTUNE_DECLARE_SYMMETRIC_KERNELS

#if defined(__SSE2__)
namespace active = sse2;
#else
namespace active = portable;
#endif

}  // namespace navtune::filter::kernels
