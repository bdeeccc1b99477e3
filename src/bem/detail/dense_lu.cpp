#include "dense_lu.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <limits>
#include <vector>

#ifdef NAMI_HAVE_LAPACK
// LAPACK's Fortran interface (LP64 integers, as Debian's OpenBLAS and reference LAPACK).
extern "C" {
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a, const int* lda, const int* ipiv,
             std::complex<double>* b, const int* ldb, int* info, std::size_t trans_length);
// OpenBLAS's thread control; weak: absent (null) with another LAPACK.
int openblas_get_num_threads() __attribute__((weak));
void openblas_set_num_threads(int threads) __attribute__((weak));
}
#endif

namespace nami::bem::detail {

#ifdef NAMI_HAVE_LAPACK
namespace dense_lu {
bool have_openblas() { return openblas_get_num_threads != nullptr && openblas_set_num_threads != nullptr; }
}  // namespace dense_lu
LapackThreads::LapackThreads(int threads) {
  if (!dense_lu::have_openblas()) return;
  previous_ = openblas_get_num_threads();
  openblas_set_num_threads(std::max(1, threads));
}
LapackThreads::~LapackThreads() {
  if (dense_lu::have_openblas() && previous_ > 0) openblas_set_num_threads(previous_);
}
#else
LapackThreads::LapackThreads(int) {}
LapackThreads::~LapackThreads() = default;
#endif

void lu_solve_in_place(Eigen::MatrixXcd& A, Eigen::MatrixXcd& B) {
  const Eigen::Index n = A.rows();
  if (n == 0) return;
#ifdef NAMI_HAVE_LAPACK
  const int size = static_cast<int>(n), columns = static_cast<int>(B.cols());
  std::vector<int> pivots(static_cast<std::size_t>(n));
  int info = 0;
  zgetrf_(&size, &size, A.data(), &size, pivots.data(), &info);
  if (info == 0 && columns > 0) zgetrs_("N", &size, &columns, A.data(), &size, pivots.data(), B.data(), &size, &info, 1);
  // Called on our worker threads, where an exception would end the process: a singular matrix (an exactly zero
  // pivot) gives NaN, as Eigen's division by the zero pivot does, and the solver's finiteness check reports it.
  if (info != 0) B.setConstant(std::numeric_limits<double>::quiet_NaN());
#else
  const Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXcd>> lu(A);  // in place: A holds the factors
  Eigen::MatrixXcd X = lu.solve(B);
  B = std::move(X);
#endif
}

}  // namespace nami::bem::detail
