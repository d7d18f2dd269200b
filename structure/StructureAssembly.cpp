// StructureField element kernels run by the generic cell loop (core/fem/CellLoop.hpp):
// state-dependent forces and tangent (internal forces, follower pressure), dead loads, the mass
// matrix, and the post-processing loops (strain energy, cell stress). The material, cell type
// and technology are resolved once per block (std::visit, core::dispatch_cell); the kernels are
// then inlined in the loop.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/fem/CellDispatch.hpp"
#include "core/fem/CellLoop.hpp"
#include "core/fem/CellPattern.hpp"
#include "structure/StructureFieldImpl.hpp"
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

// Resolves material, cell type and technology of a block once, then calls
//   f.template operator()<Kernel>(mat, centroid_tab_or_null)
template <class BlockT, class F>
void with_block_kernel(const BlockT& b, F&& f) {
  std::visit(
      [&](const auto& mat) {
        using Mat = std::decay_t<decltype(mat)>;
        core::dispatch_cell(
            core::volume_cell_types, b.type,
            [&]<core::CellType T>() {
              with_technology<T, Mat>(b.tech, [&]<class Kernel>() {
                const core::Tabulation* ctab = b.tech == Technology::fbar ? &b.centroid : nullptr;
                f.template operator()<Kernel>(mat, ctab);
              });
            },
            "structure");
      },
      b.material);
}

// After the kernel, before the scatter: the tangent scaled by k_scale and, for the tangent
// predictor, y_f += K_fc dd_c (the free rows' coupling to the prescribed DOFs' increments).
struct TangentPost {
  double k_scale = 1.0;
  const Eigen::VectorXd* pred_dd = nullptr;
  Eigen::VectorXd* pred_y = nullptr;

  template <int ND>
  void apply(const int* gd, const int* eq, double* Ke) const {
    if (!Ke) return;
    if (k_scale != 1.0)
      for (int i = 0; i < ND * ND; ++i) Ke[i] *= k_scale;
    if (!pred_dd) return;
    for (int j = 0; j < ND; ++j) {
      if (gd[j] < 0 || eq[j] >= 0) continue;
      const double dd = (*pred_dd)[gd[j]];
      if (dd == 0.0) continue;
      for (int i = 0; i < ND; ++i)
        if (eq[i] >= 0) (*pred_y)[gd[i]] += Ke[i * ND + j] * dd;
    }
  }
};

}  // namespace

void StructureField::add_cell_couplings(core::SparsityBuilder& builder, core::ScatterBy by) const {
  for (const Block& b : blocks_)
    core::add_cell_couplings(builder, mesh_.blocks[b.mesh_block], dofs_, by);
}

void StructureField::assemble_state_forces(Eigen::VectorXd& f, const core::MatrixBlock& K,
                                           double k_scale) {
  const TangentPost post{k_scale, predictor_dd_, predictor_y_};
  // Forces over all DOFs (the reactions need the prescribed rows), the tangent by equation.
  const core::CellTarget target(K, core::ScatterBy::equation, f.data(), core::ScatterBy::dof);
  for (const Block& b : blocks_) {
    const core::CellBlock& cells = mesh_.blocks[b.mesh_block];
    core::CellSource src(cells, dofs_, mesh_.coords.data());
    src.states[0] = &d_;
    with_block_kernel(b, [&]<class Kernel>(const auto& mat, const core::Tabulation* ctab) {
      constexpr int ND = Kernel::ND;
      auto kernel = [&](const auto& cell, const core::Tabulation& tab, double* r, double* Ke) {
        const KernelStatus st =
            Kernel::internal_force(mat, tab, ctab, cell.X, cell.values[0], 1.0, r, Ke);
        if (!st.ok) {
          if (inverted_message_.empty())
            inverted_message_ = "element inverted (det F = " + std::to_string(st.min_detF) +
                                " <= 0) in block '" + cells.name + "' cell " +
                                std::to_string(cell.index);
          r[0] = std::numeric_limits<double>::quiet_NaN();
        }
        post.apply<ND>(cell.dofs, cell.eqs, Ke);
      };
      core::cell_loop<Kernel::cell_type, Kernel::D, ND>(src, core::uniform_rule(b.tab), kernel,
                                                        target);
    });
  }
  // Follower pressure enters f(d) with a minus sign (it is an external force).
  for (const SurfaceLoad& sl : follower_) {
    if (sl.faces.num_cells() == 0) continue;
    core::CellSource src(sl.faces, dofs_, mesh_.coords.data());
    src.states[0] = &d_;
    core::dispatch_cell(
        core::face_cell_types, sl.faces.type,
        [&]<core::CellType FT>() {
          using SK = SurfaceLoadKernel<FT>;
          constexpr int ND = SK::ND;
          const ScalarFunction& p = sl.cfg->pressure;
          const double t = t_new_;
          auto pressure = [&](const double* X, double* out) {
            const double X3[3] = {X[0], X[1], SK::D == 3 ? X[SK::D - 1] : 0.0};
            out[0] = p(X3, t);
          };
          auto kernel = [&](const auto& cell, const core::Tabulation& tab, double* r, double* Ke) {
            SK::follower_pressure(tab, cell.X, cell.values[0], pressure, -1.0, r, Ke);
            post.apply<ND>(cell.dofs, cell.eqs, Ke);
          };
          core::cell_loop<FT, SK::D, ND>(src, core::uniform_rule(sl.tab), kernel, target);
        },
        "structure (follower pressure)");
  }
}

void StructureField::assemble_dead_loads(double t, Eigen::VectorXd& f) const {
  f.setZero(dofs_.num_dofs());
  const auto target = core::CellTarget::vector_only(f.data(), core::ScatterBy::dof);
  for (const SurfaceLoad& sl : dead_) {
    if (sl.faces.num_cells() == 0) continue;
    const core::CellSource src(sl.faces, dofs_, mesh_.coords.data());
    core::dispatch_cell(
        core::face_cell_types, sl.faces.type,
        [&]<core::CellType FT>() {
          using SK = SurfaceLoadKernel<FT>;
          constexpr int ND = SK::ND, D = SK::D;
          const VectorFunction& tr = sl.cfg->traction;
          auto traction = [&](const double* X, double* out) {
            const double X3[3] = {X[0], X[1], D == 3 ? X[D - 1] : 0.0};
            const Eigen::Vector3d v = tr(X3, t);
            for (int i = 0; i < D; ++i) out[i] = v[i];
          };
          auto kernel = [&](const auto& cell, const core::Tabulation& tab, double* fe, double*) {
            SK::dead_traction(tab, cell.X, traction, 1.0, fe);
          };
          core::cell_loop<FT, D, ND>(src, core::uniform_rule(sl.tab), kernel, target);
        },
        "structure (traction)");
  }
  if (cfg_.body_force.is_zero() && cfg_.gravity.is_zero()) return;
  for (const Block& b : blocks_) {
    const core::CellSource src(mesh_.blocks[b.mesh_block], dofs_, mesh_.coords.data());
    core::dispatch_cell(
        core::volume_cell_types, b.type,
        [&]<core::CellType T>() {
          using VK = VolumeLoadKernel<T>;
          constexpr int ND = VK::ND, D = VK::D;
          const double rho = b.density;
          auto load = [&](const double* X, double* out) {
            const double X3[3] = {X[0], X[1], D == 3 ? X[D - 1] : 0.0};
            const Eigen::Vector3d v = cfg_.body_force(X3, t) + rho * cfg_.gravity(X3, t);
            for (int i = 0; i < D; ++i) out[i] = v[i];
          };
          auto kernel = [&](const auto& cell, const core::Tabulation& tab, double* fe, double*) {
            VK::body_force(tab, cell.X, load, 1.0, fe);
          };
          core::cell_loop<T, D, ND>(src, core::uniform_rule(b.mass_tab), kernel, target);
        },
        "structure");
  }
}

void StructureField::assemble_mass() {
  // Over all DOFs: the inertial force needs the prescribed DOFs' accelerations too.
  core::SparsityBuilder builder(dofs_.num_dofs());
  add_cell_couplings(builder, core::ScatterBy::dof);
  builder.build(M_all_);
  M_all_.set_symmetric(true);
  M_all_.set_label("structure mass");
  const core::CellTarget target(core::MatrixBlock(M_all_), core::ScatterBy::dof);
  for (const Block& b : blocks_) {
    if (b.density == 0.0) continue;
    const core::CellSource src(mesh_.blocks[b.mesh_block], dofs_, mesh_.coords.data());
    core::dispatch_cell(
        core::volume_cell_types, b.type,
        [&]<core::CellType T>() {
          using VK = VolumeLoadKernel<T>;
          auto kernel = [&](const auto& cell, const core::Tabulation& tab, double*, double* Me) {
            VK::mass(tab, cell.X, b.density, 1.0, Me);
          };
          core::cell_loop<T, VK::D, VK::ND>(src, core::uniform_rule(b.mass_tab), kernel, target);
        },
        "structure");
  }
}

namespace {

// Post-processing loop over the cells of one block at the displacement d (no scatter): calls
//   f.template operator()<Kernel>(mat, centroid_tab_or_null, X_cell, u_cell, cell)
// for every cell (u gathered, DOFs without a value read as 0).
template <class BlockT, class F>
void for_each_cell_state(const BlockT& b, const core::CellBlock& cells, const core::Mesh& mesh,
                         const core::DofMap& dofs, const Eigen::VectorXd& d, F&& f) {
  core::CellSource src(cells, dofs, mesh.coords.data());
  src.states[0] = &d;
  with_block_kernel(b, [&]<class Kernel>(const auto& mat, const core::Tabulation* ctab) {
    auto kernel = [&](const auto& cell, const core::Tabulation&, double*, double*) {
      f.template operator()<Kernel>(mat, ctab, cell.X, cell.values[0], cell.index);
    };
    core::cell_loop<Kernel::cell_type, Kernel::D, Kernel::ND>(src, core::uniform_rule(b.tab),
                                                              kernel, core::CellTarget{});
  });
}

}  // namespace

double StructureField::strain_energy() const {
  double e = 0;
  for (const Block& b : blocks_)
    for_each_cell_state(b, mesh_.blocks[b.mesh_block], mesh_, dofs_, d_,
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
    for_each_cell_state(b, cells, mesh_, dofs_, d_,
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
