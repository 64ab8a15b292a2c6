// A sparse symmetric positive definite solver behind a small interface (STYLE.md item 3): the
// implementation is SuiteSparse CHOLMOD through Eigen's CholmodSupport, whose types stay in
// sparse_cholesky.cpp. Status and message are explicit; nothing throws.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <string>

namespace seakeep::hullgen::detail {

struct SolverStatus {
  bool ok = false;
  std::string message;  // empty when ok
};

class SparseCholesky {
 public:
  virtual ~SparseCholesky() = default;
  // Factorises the symmetric positive definite `a` (lower and upper parts both stored).
  virtual SolverStatus factorize(const Eigen::SparseMatrix<double>& a) = 0;
  // Solves a x = b with the last successful factorisation.
  virtual SolverStatus solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const = 0;

  static std::unique_ptr<SparseCholesky> create();  // CHOLMOD
};

}  // namespace seakeep::hullgen::detail
