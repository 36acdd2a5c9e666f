#pragma once
/// \file riccati_lapack.hpp
/// Private to lib/src: the LAPACK routines behind riccati.hpp (ordered real Schur and QZ
/// forms, the triangular Sylvester solver), declared with gfortran's calling convention
/// (every argument by address, LOGICAL as int, the hidden lengths of CHARACTER arguments last).
#include <cstddef>

extern "C" {
using ctl_lapack_select3 = int (*)(const double* alphar, const double* alphai, const double* beta);

/// Reorders a real Schur form so that the selected eigenvalues lead (Bai and Demmel 1993).
void dtrsen_(const char* job, const char* compq, const int* select, const int* n, double* t, const int* ldt,
             double* q, const int* ldq, double* wr, double* wi, int* m, double* s, double* sep, double* work,
             const int* lwork, int* iwork, const int* liwork, int* info, std::size_t job_len,
             std::size_t compq_len);
/// Solves op(A)X + isgn·X op(B) = scale·C for quasi-triangular A, B (Bartels and Stewart 1972).
void dtrsyl_(const char* trana, const char* tranb, const int* isgn, const int* m, const int* n, const double* a,
             const int* lda, const double* b, const int* ldb, double* c, const int* ldc, double* scale, int* info,
             std::size_t trana_len, std::size_t tranb_len);
/// Standardised Schur factorization of a real 2x2 block.
void dlanv2_(double* a, double* b, double* c, double* d, double* rt1r, double* rt1i, double* rt2r, double* rt2i,
             double* cs, double* sn);
/// Generalised real Schur form (QZ) with ordering of the selected eigenvalues (Moler and Stewart 1973).
void dgges_(const char* jobvsl, const char* jobvsr, const char* sort, ctl_lapack_select3 selctg, const int* n,
            double* a, const int* lda, double* b, const int* ldb, int* sdim, double* alphar, double* alphai,
            double* beta, double* vsl, const int* ldvsl, double* vsr, const int* ldvsr, double* work,
            const int* lwork, int* bwork, int* info, std::size_t jobvsl_len, std::size_t jobvsr_len,
            std::size_t sort_len);
}
