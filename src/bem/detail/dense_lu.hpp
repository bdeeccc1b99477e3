// The panel method's dense complex solve A X = B: LAPACK's zgetrf/zgetrs (LU with partial pivoting, as
// Eigen's PartialPivLU) when the library was built with a LAPACK (NAMI_HAVE_LAPACK: OpenBLAS's blocked
// kernels, chosen at run time for the processor, are 3-7 x Eigen's SSE2 ones on the 300-1500 unknowns of
// the symmetric parts; docs/benchmarks.md "Issue 10: panel method speed (bemfast)"), Eigen's otherwise.
#pragma once

#include <Eigen/Core>

namespace nami::bem::detail {

/// Overwrites A (n x n) with its LU factors and B (n x columns) with the solution X of A X = B, one
/// factorisation for all columns. A singular A (an exactly zero pivot) gives NaN in B, as Eigen's LU does
/// (safe on worker threads; the caller checks the results are finite).
void lu_solve_in_place(Eigen::MatrixXcd& A, Eigen::MatrixXcd& B);

/// The LAPACK's own threads (OpenBLAS's, a process-wide setting) set to `threads` for this object's lifetime,
/// the previous count restored after; nothing with another LAPACK or with Eigen. Set it once around a parallel
/// region of ours (1 inside it), not from several threads at once.
class LapackThreads {
 public:
  explicit LapackThreads(int threads);
  ~LapackThreads();
  LapackThreads(const LapackThreads&) = delete;
  LapackThreads& operator=(const LapackThreads&) = delete;

 private:
  int previous_ = 0;
};

}  // namespace nami::bem::detail
