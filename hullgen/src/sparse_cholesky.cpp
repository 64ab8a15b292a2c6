#include "sparse_cholesky.hpp"

#include <Eigen/CholmodSupport>

namespace seakeep::hullgen::detail {

namespace {

class CholmodCholesky final : public SparseCholesky {
 public:
  CholmodCholesky() { solver_.cholmod().print = 0; }  // failures come back as a status, not as text on stderr

  SolverStatus factorize(const Eigen::SparseMatrix<double>& a) override {
    solver_.compute(a);
    factored_ = solver_.info() == Eigen::Success;
    if (!factored_) return {false, "CHOLMOD: the matrix is not positive definite (or the factorisation ran out of memory)"};
    return {true, ""};
  }
  SolverStatus solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const override {
    if (!factored_) return {false, "CHOLMOD: solve called without a successful factorisation"};
    x = solver_.solve(b);
    if (solver_.info() != Eigen::Success) return {false, "CHOLMOD: the solve failed"};
    return {true, ""};
  }

 private:
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver_;
  bool factored_ = false;
};

}  // namespace

std::unique_ptr<SparseCholesky> SparseCholesky::create() { return std::make_unique<CholmodCholesky>(); }

}  // namespace seakeep::hullgen::detail
