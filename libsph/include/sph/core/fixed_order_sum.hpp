#pragma once
/// Sums over many terms whose result does not depend on the thread count: the terms are cut into
/// blocks of a fixed size, each block is summed in index order (by whichever thread), and the
/// block sums are added in block order by one thread. An OpenMP `reduction` adds per-thread
/// partial sums in an order that depends on the thread count, which would make a conjugate-
/// gradient solve (and so the whole run) differ in the last bits between 1 and 2 threads.
#include <algorithm>
#include <sph/core/types.hpp>
#include <vector>

namespace sph {

/// Terms per block. Small enough that a few thousand terms still spread over the threads.
inline constexpr Index fixed_order_block = 256;

/// Number of blocks for n terms.
inline Index fixed_order_blocks(Index n) noexcept {
  return (n + fixed_order_block - 1) / fixed_order_block;
}

/// sum_k term(k) for k in [0, n), in the fixed block order. `term(k, acc)` adds the k-th term(s)
/// to the N accumulators acc[0..N): several sums share one pass. `partial` is scratch (resized,
/// so a caller that keeps it allocates only when n grows).
template <int N, class Term>
void fixed_order_sum(Index n, std::vector<Real>& partial, Real (&out)[N], Term&& term) {
  const Index blocks = fixed_order_blocks(n);
  if (static_cast<Index>(partial.size()) < N * blocks) partial.resize(N * blocks);
  Real* const part = partial.data();
#pragma omp parallel for schedule(static)
  for (Index b = 0; b < blocks; ++b) {
    Real acc[N] = {};
    const Index end = std::min(n, (b + 1) * fixed_order_block);
    for (Index k = b * fixed_order_block; k < end; ++k) term(k, acc);
    for (int c = 0; c < N; ++c) part[N * b + c] = acc[c];
  }
  for (int c = 0; c < N; ++c) out[c] = 0;
  for (Index b = 0; b < blocks; ++b)
    for (int c = 0; c < N; ++c) out[c] += part[N * b + c];
}

}  // namespace sph
