#pragma once
// <Eigen/Dense> (Core, LU, Cholesky, QR, SVD, Geometry, Eigenvalues) with one
// false warning silenced for Eigen's own text: Eigen 3.4 under GCC 12 at -O2
// reports -Wmaybe-uninitialized inside its triangular and self-adjoint
// matrix-vector products (Hessenberg, Schur and tridiagonal reductions of the
// eigenvalue solvers). GCC attributes the warning to the lines of Eigen's
// headers, so the pragma covers those lines only and the project's own code
// keeps the warning. Include this header FIRST in a file that uses Eigen's
// eigenvalue or SVD solvers (a later include of them would land outside the
// pragma: Eigen's include guards keep the first one).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
