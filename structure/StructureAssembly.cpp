// StructureField element loops: state-dependent forces and tangent (internal forces, follower
// pressure), dead loads, the mass matrix, and the post-processing loops (strain
// energy, cell stress). The material and the cell type are resolved once per block (std::visit,
// dispatch_volume_cell); the kernels are then inlined in the element loops.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "structure/StructureFieldImpl.hpp"
#include "structure/elements/CellDispatch.hpp"
#include "structure/elements/LoadKernels.hpp"

namespace fsci::structure {

namespace {

// Calls f.template operator()<Kernel>() with the kernel of the block's technology.
template <core::CellType T, class Mat, class F>
void with_technology(Technology tech, F&& f) {
  if constexpr (technology_supported(T, Technology::fbar)) {
    if (tech == Technology::fbar)
      return f.template operator()<SolidKernel<T, Mat, Technology::fbar>>();
  }
  f.template operator()<SolidKernel<T, Mat, Technology::standard>>();
}

// What the element loop of the state forces needs besides the kernel.
struct LoopContext {
  const core::DofMap& dofs;
  const Eigen::VectorXd& d;
  Eigen::VectorXd& f;
  const core::MatrixBlock& K;
  double k_scale;
  const Eigen::VectorXd* pred_dd;  // tangent predictor: prescribed increments, or null
  Eigen::VectorXd* pred_y;         // ... and K_fc dd_c accumulated here
};

// Gather, evaluate (eval(cell, u, r, K)), scatter; fixed sizes, nothing allocated per cell.
template <int ND, class Eval>
void element_loop(const core::CellBlock& cells, const LoopContext& ctx, Eval&& eval) {
  std::array<int, ND> gd, eq;
  std::array<double, ND> u;
  Eigen::Matrix<double, ND, 1> r;
  Eigen::Matrix<double, ND, ND, Eigen::RowMajor> Ke;
  for (int c = 0; c < cells.num_cells(); ++c) {
    ctx.dofs.cell_dofs(cells.cell(c), cells.type, gd.data());
    for (int i = 0; i < ND; ++i) {
      u[i] = gd[i] >= 0 ? ctx.d[gd[i]] : 0.0;
      eq[i] = gd[i] >= 0 ? ctx.dofs.equation(gd[i]) : -1;
    }
    r.setZero();
    if (ctx.K) Ke.setZero();
    eval(c, u.data(), r.data(), ctx.K ? Ke.data() : nullptr);
    for (int i = 0; i < ND; ++i)
      if (gd[i] >= 0) ctx.f[gd[i]] += r[i];
    if (!ctx.K) continue;
    if (ctx.k_scale != 1.0) Ke *= ctx.k_scale;
    if (ctx.pred_dd) {
      // y_f += K_fc dd_c: the free rows' coupling to the prescribed DOFs' increments.
      for (int j = 0; j < ND; ++j) {
        if (gd[j] < 0 || eq[j] >= 0) continue;
        const double dd = (*ctx.pred_dd)[gd[j]];
        if (dd == 0.0) continue;
        for (int i = 0; i < ND; ++i)
          if (eq[i] >= 0) (*ctx.pred_y)[gd[i]] += Ke(i, j) * dd;
      }
    }
    ctx.K.add_square<ND>(eq.data(), Ke.data());
  }
}

}  // namespace

void StructureField::assemble_state_forces(Eigen::VectorXd& f, const core::MatrixBlock& K,
                                           double k_scale) {
  const LoopContext ctx{dofs_, d_, f, K, k_scale, predictor_dd_, predictor_y_};
  for (const Block& b : blocks_) {
    const core::CellBlock& cells = mesh_.blocks[b.mesh_block];
    std::visit(
        [&](const auto& mat) {
          using Mat = std::decay_t<decltype(mat)>;
          dispatch_volume_cell(b.type, [&]<core::CellType T>() {
            with_technology<T, Mat>(b.tech, [&]<class Kernel>() {
              constexpr int ND = Kernel::ND;
              const core::Tabulation* ctab = b.tech == Technology::fbar ? &b.centroid : nullptr;
              element_loop<ND>(cells, ctx, [&](int c, const double* u, double* r, double* Ke) {
                const KernelStatus st = Kernel::internal_force(
                    mat, b.tab, ctab, b.X.data() + static_cast<size_t>(c) * ND, u, 1.0, r, Ke);
                if (!st.ok) {
                  if (inverted_message_.empty())
                    inverted_message_ = "element inverted (det F = " + std::to_string(st.min_detF) +
                                        " <= 0) in block '" + cells.name + "' cell " +
                                        std::to_string(c);
                  r[0] = std::numeric_limits<double>::quiet_NaN();
                }
              });
            });
          });
        },
        b.material);
  }
  // Follower pressure enters f(d) with a minus sign (it is an external force).
  for (const SurfaceLoad& sl : follower_) {
    if (sl.faces.num_cells() == 0) continue;
    dispatch_face_cell(sl.faces.type, [&]<core::CellType FT>() {
      using SK = SurfaceLoadKernel<FT>;
      constexpr int ND = SK::ND;
      const ScalarFunction& p = sl.cfg->pressure;
      const double t = t_new_;
      auto pressure = [&](const double* X, double* out) {
        const double X3[3] = {X[0], X[1], SK::D == 3 ? X[SK::D - 1] : 0.0};
        out[0] = p(X3, t);
      };
      element_loop<ND>(sl.faces, ctx, [&](int c, const double* u, double* r, double* Ke) {
        SK::follower_pressure(sl.tab, sl.X.data() + static_cast<size_t>(c) * ND, u, pressure, -1.0,
                              r, Ke);
      });
    });
  }
}

void StructureField::assemble_dead_loads(double t, Eigen::VectorXd& f) const {
  f.setZero(dofs_.num_dofs());
  std::vector<int> gd;
  for (const SurfaceLoad& sl : dead_) {
    if (sl.faces.num_cells() == 0) continue;
    dispatch_face_cell(sl.faces.type, [&]<core::CellType FT>() {
      using SK = SurfaceLoadKernel<FT>;
      constexpr int ND = SK::ND, D = SK::D;
      const VectorFunction& tr = sl.cfg->traction;
      auto traction = [&](const double* X, double* out) {
        const double X3[3] = {X[0], X[1], D == 3 ? X[D - 1] : 0.0};
        const Eigen::Vector3d v = tr(X3, t);
        for (int i = 0; i < D; ++i) out[i] = v[i];
      };
      gd.resize(ND);
      for (int c = 0; c < sl.faces.num_cells(); ++c) {
        double fe[ND] = {};
        SK::dead_traction(sl.tab, sl.X.data() + static_cast<size_t>(c) * ND, traction, 1.0, fe);
        dofs_.cell_dofs(sl.faces.cell(c), FT, gd.data());
        for (int i = 0; i < ND; ++i)
          if (gd[i] >= 0) f[gd[i]] += fe[i];
      }
    });
  }
  if (cfg_.body_force.is_zero() && cfg_.gravity.is_zero()) return;
  for (const Block& b : blocks_) {
    const core::CellBlock& cells = mesh_.blocks[b.mesh_block];
    dispatch_volume_cell(b.type, [&]<core::CellType T>() {
      using VK = VolumeLoadKernel<T>;
      constexpr int ND = VK::ND, D = VK::D;
      const double rho = b.density;
      auto load = [&](const double* X, double* out) {
        const double X3[3] = {X[0], X[1], D == 3 ? X[D - 1] : 0.0};
        const Eigen::Vector3d v = cfg_.body_force(X3, t) + rho * cfg_.gravity(X3, t);
        for (int i = 0; i < D; ++i) out[i] = v[i];
      };
      gd.resize(ND);
      for (int c = 0; c < cells.num_cells(); ++c) {
        double fe[ND] = {};
        VK::body_force(b.mass_tab, b.X.data() + static_cast<size_t>(c) * ND, load, 1.0, fe);
        dofs_.cell_dofs(cells.cell(c), T, gd.data());
        for (int i = 0; i < ND; ++i)
          if (gd[i] >= 0) f[gd[i]] += fe[i];
      }
    });
  }
}

void StructureField::assemble_mass() {
  // Over all DOFs: the inertial force needs the prescribed DOFs' accelerations too.
  core::SparsityBuilder builder(dofs_.num_dofs());
  std::vector<int> gd;
  for (const Block& b : blocks_) {
    const core::CellBlock& cells = mesh_.blocks[b.mesh_block];
    const int n = dofs_.cell_num_dofs(cells.type);
    gd.resize(n);
    for (int c = 0; c < cells.num_cells(); ++c) {
      dofs_.cell_dofs(cells.cell(c), cells.type, gd.data());
      builder.add(gd);
    }
  }
  builder.build(M_all_);
  M_all_.set_symmetric(true);
  for (const Block& b : blocks_) {
    if (b.density == 0.0) continue;
    const core::CellBlock& cells = mesh_.blocks[b.mesh_block];
    dispatch_volume_cell(b.type, [&]<core::CellType T>() {
      using VK = VolumeLoadKernel<T>;
      constexpr int ND = VK::ND;
      typename CellDims<T>::ElementMatrix Me;
      gd.resize(ND);
      for (int c = 0; c < cells.num_cells(); ++c) {
        Me.setZero();
        VK::mass(b.mass_tab, b.X.data() + static_cast<size_t>(c) * ND, b.density, 1.0, Me.data());
        dofs_.cell_dofs(cells.cell(c), T, gd.data());
        M_all_.add(gd, Me.data());
      }
    });
  }
}

namespace {

// Post-processing loop over the cells of one block at the displacement d: resolves material,
// cell type and technology once, then calls
//   f.template operator()<Kernel>(mat, centroid_tab_or_null, X_cell, u_cell, cell)
// for every cell (u gathered, prescribed-free DOFs without equation read as 0).
template <class BlockT, class F>
void for_each_cell_state(const BlockT& b, const core::CellBlock& cells, const core::DofMap& dofs,
                         const Eigen::VectorXd& d, F&& f) {
  std::visit(
      [&](const auto& mat) {
        using Mat = std::decay_t<decltype(mat)>;
        dispatch_volume_cell(b.type, [&]<core::CellType T>() {
          with_technology<T, Mat>(b.tech, [&]<class Kernel>() {
            constexpr int ND = Kernel::ND;
            const core::Tabulation* ctab = b.tech == Technology::fbar ? &b.centroid : nullptr;
            int gd[ND];
            double u[ND];
            for (int c = 0; c < cells.num_cells(); ++c) {
              dofs.cell_dofs(cells.cell(c), T, gd);
              for (int i = 0; i < ND; ++i) u[i] = gd[i] >= 0 ? d[gd[i]] : 0.0;
              f.template operator()<Kernel>(mat, ctab, b.X.data() + static_cast<size_t>(c) * ND, u,
                                            c);
            }
          });
        });
      },
      b.material);
}

}  // namespace

double StructureField::strain_energy() const {
  double e = 0;
  for (const Block& b : blocks_)
    for_each_cell_state(b, mesh_.blocks[b.mesh_block], dofs_, d_,
                        [&]<class Kernel>(const auto& mat, const core::Tabulation* ctab,
                                          const double* X, const double* u, int) {
                          e += Kernel::strain_energy(mat, b.tab, ctab, X, u);
                        });
  return e;
}

double StructureField::kinetic_energy() const {
  return 0.5 * v_.dot(M_all_.eigen() * v_);
}

void StructureField::cell_stress(std::vector<double>& sigma, std::vector<double>& vm) const {
  sigma.assign(static_cast<size_t>(mesh_.num_cells()) * 9, 0.0);
  vm.assign(static_cast<size_t>(mesh_.num_cells()), 0.0);
  size_t first = 0;
  for (const Block& b : blocks_) {
    const core::CellBlock& cells = mesh_.blocks[b.mesh_block];
    for_each_cell_state(b, cells, dofs_, d_,
                        [&]<class Kernel>(const auto& mat, const core::Tabulation* ctab,
                                          const double* X, const double* u, int c) {
                          Eigen::Matrix3d st;
                          double v = 0;
                          const double vol =
                              Kernel::integrated_cauchy_stress(mat, b.tab, ctab, X, u, st, v);
                          const size_t k = first + static_cast<size_t>(c);
                          for (int i = 0; i < 3; ++i)
                            for (int j = 0; j < 3; ++j) sigma[k * 9 + i * 3 + j] = st(i, j) / vol;
                          vm[k] = v / vol;
                        });
    first += static_cast<size_t>(cells.num_cells());
  }
}

}  // namespace fsci::structure
