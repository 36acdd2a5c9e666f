#include "lapack_svd.hpp"

#include <algorithm>
#include <complex>
#include <cstddef>
#include <string>

#include "ctl/errors.hpp"

// LAPACK with gfortran's calling convention (every argument by address, the hidden lengths of
// the CHARACTER arguments last).
extern "C" {
void dgesvd_(const char* jobu, const char* jobvt, const int* m, const int* n, double* a, const int* lda, double* s,
             double* u, const int* ldu, double* vt, const int* ldvt, double* work, const int* lwork, int* info,
             std::size_t jobu_len, std::size_t jobvt_len);
void zgesvd_(const char* jobu, const char* jobvt, const int* m, const int* n, std::complex<double>* a, const int* lda,
             double* s, std::complex<double>* u, const int* ldu, std::complex<double>* vt, const int* ldvt,
             std::complex<double>* work, const int* lwork, double* rwork, int* info, std::size_t jobu_len,
             std::size_t jobvt_len);
}

namespace ctl::detail {

namespace {
void check_info(const char* function, int info) {
  if (info < 0) throw Error(std::string(function) + ": LAPACK ?gesvd refused argument " + std::to_string(-info));
  if (info > 0)
    throw ConvergenceError(std::string(function) + ": the singular value decomposition did not converge (LAPACK " +
                           "?gesvd: " + std::to_string(info) + " superdiagonals left)");
}
}  // namespace

Svd svd(const char* function, const Eigen::MatrixXd& M, SingularVectors vectors) {
  const int m = static_cast<int>(M.rows()), n = static_cast<int>(M.cols()), k = std::min(m, n);
  Svd out;
  out.s.resize(k);
  if (k == 0) {
    if (vectors == SingularVectors::full_u || vectors == SingularVectors::full_uv) out.U = Eigen::MatrixXd::Identity(m, m);
    if (vectors == SingularVectors::thin_u) out.U.resize(m, 0);
    if (vectors == SingularVectors::full_v || vectors == SingularVectors::full_uv) out.V = Eigen::MatrixXd::Identity(n, n);
    return out;
  }
  const bool both = vectors == SingularVectors::full_uv;
  const char jobu = (vectors == SingularVectors::full_u || both) ? 'A' : vectors == SingularVectors::thin_u ? 'S' : 'N';
  const char jobvt = (vectors == SingularVectors::full_v || both) ? 'A' : 'N';
  if (jobu != 'N') out.U.resize(m, jobu == 'A' ? m : k);
  Eigen::MatrixXd Vt(jobvt == 'A' ? n : 0, jobvt == 'A' ? n : 0);
  Eigen::MatrixXd a = M;
  const int ldu = std::max(1, m), ldvt = std::max(1, n);
  double dummy = 0.0;  // LAPACK does not touch U or Vᵀ that it is not asked for
  double* u = jobu != 'N' ? out.U.data() : &dummy;
  double* vt = jobvt != 'N' ? Vt.data() : &dummy;
  int info = 0, lwork = -1;
  double query = 0.0;
  dgesvd_(&jobu, &jobvt, &m, &n, a.data(), &m, out.s.data(), u, &ldu, vt, &ldvt, &query, &lwork, &info, 1, 1);
  lwork = static_cast<int>(query);
  Eigen::VectorXd work(std::max(1, lwork));
  dgesvd_(&jobu, &jobvt, &m, &n, a.data(), &m, out.s.data(), u, &ldu, vt, &ldvt, work.data(), &lwork, &info, 1, 1);
  check_info(function, info);
  if (jobvt == 'A') out.V = Vt.transpose();
  return out;
}

Eigen::VectorXd singular_values(const char* function, const Eigen::MatrixXcd& M) {
  const int m = static_cast<int>(M.rows()), n = static_cast<int>(M.cols()), k = std::min(m, n);
  Eigen::VectorXd s(k);
  if (k == 0) return s;
  Eigen::MatrixXcd a = M;
  const char job = 'N';
  const int one = 1;
  std::complex<double> dummy, query;
  Eigen::VectorXd rwork(5 * k);
  int info = 0, lwork = -1;
  zgesvd_(&job, &job, &m, &n, a.data(), &m, s.data(), &dummy, &one, &dummy, &one, &query, &lwork, rwork.data(),
          &info, 1, 1);
  lwork = static_cast<int>(query.real());
  Eigen::VectorXcd work(std::max(1, lwork));
  zgesvd_(&job, &job, &m, &n, a.data(), &m, s.data(), &dummy, &one, &dummy, &one, work.data(), &lwork, rwork.data(),
          &info, 1, 1);
  check_info(function, info);
  return s;
}

}  // namespace ctl::detail
