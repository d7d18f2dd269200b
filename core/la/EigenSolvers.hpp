#pragma once
// Eigen's own sparse solvers behind LinearSolver: they need no BLAS and no SuiteSparse, and the
// Krylov ones are the choice for systems too large to factorize.
//
//   SparseLuSolver  supernodal LU with COLAMD ordering (analyzePattern once per pattern)
//   BicgstabSolver  BiCGSTAB with an incomplete LU (ILUT) preconditioner
//   GmresSolver     restarted GMRES (unsupported/Eigen/IterativeSolvers) with ILUT
//   CgSolver        conjugate gradients for SPD matrices, incomplete Cholesky or diagonal
//                   (Jacobi) preconditioner; the matrix must be stored in full (both triangles).
//                   IC(0) runs in AMD order so it does not depend on the DOF numbering; with a
//                   lexicographic grid numbering the natural order needs ~40 % fewer iterations
//                   (3D Laplacian, 40^3: 61 against 99; Jacobi 176).
//
// Calling order: factorize(A) [pattern analysis -- the fill-reducing ordering of the
// preconditioner or of the LU -- when A.pattern_id() changed; numeric factorization or
// preconditioner build always], then solve(b, x). The Krylov solvers keep a reference to A and
// apply it in solve(): A must stay alive and unchanged between factorize() and solve().
//
// Krylov convergence is judged on the true relative residual ||b - A x|| / ||b|| (GMRES's own
// test is on the preconditioned residual): when Eigen stops early the iteration is resumed from
// the current x within the same iteration budget. Not reaching `tolerance` within
// `max_iterations` throws LinearSolverError; stats() then still hold the iterations done and
// the residual reached. The initial guess is zero.
#include <cstdint>
#include <memory>

#include "core/la/LinearSolver.hpp"

namespace fsci::core {

class SparseLuSolver final : public LinearSolver {
 public:
  SparseLuSolver();
  ~SparseLuSolver() override;
  void factorize(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "sparse-lu"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class BicgstabSolver final : public LinearSolver {
 public:
  explicit BicgstabSolver(const LinearSolverParams& params);
  ~BicgstabSolver() override;
  void factorize(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "bicgstab"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class GmresSolver final : public LinearSolver {
 public:
  explicit GmresSolver(const LinearSolverParams& params);
  ~GmresSolver() override;
  void factorize(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "gmres"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

enum class CgPreconditioner { incomplete_cholesky, diagonal };

class CgSolver final : public LinearSolver {
 public:
  explicit CgSolver(const LinearSolverParams& params,
                    CgPreconditioner preconditioner = CgPreconditioner::incomplete_cholesky);
  ~CgSolver() override;
  void factorize(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "cg"; }
  CgPreconditioner preconditioner() const { return preconditioner_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CgPreconditioner preconditioner_;
};

}  // namespace fsci::core
