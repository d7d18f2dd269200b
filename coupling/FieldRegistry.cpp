// The field kinds a scene can name. Each kind's parse phase raises every input error; its build
// phase assembles nothing until the run starts. New kinds (contact) register here.
#include <algorithm>
#include <optional>

#include "core/field/InterfaceSurface.hpp"
#include "core/mesh/MeshFromConfig.hpp"
#include "coupling/Scene.hpp"
#include "fluid/FluidFieldFactory.hpp"
#include "fluid/FluidTimeScale.hpp"
#include "fluid/xfem/SurfaceClosure.hpp"
#include "fluid/xfem/XfemConfig.hpp"
#include "fluid/xfem/XfemFluidField.hpp"
#include "structure/StructureFieldFactory.hpp"
#include "structure/StructureTimeScale.hpp"

namespace fsci::coupling {
namespace {

// The fluid section is one of two field codes, chosen by `discretization` (fluid::xfem::is_xfem):
// the XFEM fluid on a fixed background mesh cut by the embedded bodies and, when coupled, by the
// structure's interface (docs/config/fluid-xfem.md), or the body-fitted fluid, ALE when coupled
// (docs/config/fluid.md).
struct FluidChoice {
  std::optional<fluid::FluidConfig> body_fitted;
  std::optional<fluid::xfem::XfemConfig> xfem;
};

// The memory class of a linear solver: its factor is a Cholesky, an LU or an ILUT.
core::SolverMemory solver_memory(const core::LinearSolverParams& p, bool given) {
  if (!given) return core::SolverMemory::direct_lu;  // the field picks CHOLMOD or UMFPACK
  switch (p.kind) {
    case core::LinearSolverKind::cholmod:
      return core::SolverMemory::direct_cholesky;
    case core::LinearSolverKind::umfpack:
    case core::LinearSolverKind::klu:
    case core::LinearSolverKind::sparse_lu:
      return core::SolverMemory::direct_lu;
    default:
      return core::SolverMemory::iterative;
  }
}

// The preconditioner's fill per matrix nonzero: CG's incomplete Cholesky keeps the pattern,
// BiCGSTAB's and GMRES's ILUT up to ilut_fill_factor times it.
int preconditioner_fill(const core::LinearSolverParams& p) {
  return p.kind == core::LinearSolverKind::cg ? 1 : p.ilut_fill_factor;
}

core::MemoryEstimate field_memory(const core::MeshSize& mesh, int components,
                                  const core::LinearSolverParams& p, bool given) {
  return core::estimate_field_memory(mesh, components, solver_memory(p, given),
                                     p.gmres_restart + 10, preconditioner_fill(p));
}

// The structure's coupling surface before the field is built. The field numbers the nodes of
// all bodies together, in body order, and names a body's face sets "body/set": the same
// numbering and names here, so this is the surface StructureField::interface_surface() gives.
std::optional<core::InterfaceSurface> structure_surface(const structure::StructureConfig& c) {
  if (c.interface.empty()) return std::nullopt;
  core::Mesh all;
  std::vector<int> offset;
  for (const auto& b : c.bodies) {
    offset.push_back(all.num_nodes());
    all.coords.insert(all.coords.end(), b.mesh.coords.begin(), b.mesh.coords.end());
  }
  std::vector<std::string> sets, tags;
  for (const auto& r : c.interface) {
    const auto& body = c.bodies.at(r.body);
    sets.push_back(body.name + "/" + r.name);
    tags.push_back(r.name);
    const core::CellBlock* src = body.mesh.find_face_set(r.name);
    if (!src) continue;  // make_interface_surface names the missing set
    core::CellBlock fs = *src;
    for (int& n : fs.connectivity) n += offset[r.body];
    fs.name = sets.back();
    all.face_sets[fs.name] = std::move(fs);
  }
  return core::make_interface_surface(all, sets, std::move(tags));
}

}  // namespace

const std::vector<FieldKind>& field_kinds() {
  static const std::vector<FieldKind> kinds = [] {
    std::vector<FieldKind> k;
    k.push_back(
        {"structure",
         [](const core::ConfigNode& n, const core::FieldContext& ctx) {
           return std::static_pointer_cast<void>(std::make_shared<structure::StructureConfig>(
               structure::parse_structure_config(n, ctx)));
         },
         [](std::shared_ptr<void> p) -> std::unique_ptr<core::Field> {
           return structure::make_structure_field(
               std::move(*std::static_pointer_cast<structure::StructureConfig>(p)));
         },
         [](const std::shared_ptr<void>& p) {
           // One solve over all bodies: the sizes add, the fill is that of the sum.
           const auto& c = *std::static_pointer_cast<structure::StructureConfig>(p);
           core::MeshSize all;
           for (const auto& b : c.bodies) {
             const core::MeshSize m = core::mesh_size(b.mesh);
             all.dim = m.dim;
             all.nodes_per_cell = std::max(all.nodes_per_cell, m.nodes_per_cell);
             all.nodes += m.nodes;
             all.cells += m.cells;
           }
           return field_memory(all, c.dim, c.linear, c.linear_solver_given);
         },
         [](const std::shared_ptr<void>& p) -> std::optional<core::InterfaceSurface> {
           return structure_surface(*std::static_pointer_cast<structure::StructureConfig>(p));
         },
         [](const std::shared_ptr<void>&) { return std::string(); },
         [](const std::shared_ptr<void>& p, const core::TimeLoopParams&) {
           return structure::time_scale(*std::static_pointer_cast<structure::StructureConfig>(p));
         },
         nullptr});
    k.push_back({"fluid",
                 [](const core::ConfigNode& n, const core::FieldContext& ctx) {
                   auto c = std::make_shared<FluidChoice>();
                   if (fluid::xfem::is_xfem(n))
                     c->xfem.emplace(fluid::xfem::parse_xfem_config(n, ctx));
                   else
                     c->body_fitted.emplace(fluid::parse_fluid_config(n, ctx));
                   return std::static_pointer_cast<void>(c);
                 },
                 [](std::shared_ptr<void> p) -> std::unique_ptr<core::Field> {
                   auto& c = *std::static_pointer_cast<FluidChoice>(p);
                   if (c.xfem)
                     return std::make_unique<fluid::xfem::XfemFluidField>(std::move(*c.xfem));
                   return fluid::make_fluid_field(std::move(*c.body_fitted));
                 },
                 [](const std::shared_ptr<void>& p) {
                   // Velocity and pressure at every node (an upper bound for Taylor-Hood). The
                   // XFEM fluid has no estimate yet.
                   const auto& c = *std::static_pointer_cast<FluidChoice>(p);
                   if (!c.body_fitted) return core::MemoryEstimate{};
                   const auto& f = *c.body_fitted;
                   return field_memory(core::mesh_size(f.mesh), f.dim + 1, f.linear, true);
                 },
                 [](const std::shared_ptr<void>& p) -> std::optional<core::InterfaceSurface> {
                   // The XFEM fluid's interface is the structure's, once embedded.
                   const auto& c = *std::static_pointer_cast<FluidChoice>(p);
                   if (c.xfem) return c.xfem->coupled_surface;
                   if (c.body_fitted->interface.empty()) return std::nullopt;
                   return core::make_interface_surface(
                       c.body_fitted->mesh, c.body_fitted->interface, c.body_fitted->interface);
                 },
                 [](const std::shared_ptr<void>& p) -> std::string {
                   // The coupled Newton takes the fluid's full system on a moving mesh.
                   const auto& c = *std::static_pointer_cast<FluidChoice>(p);
                   if (!c.body_fitted)
                     return "the monolithic algorithm needs the body-fitted ALE fluid, not the "
                            "XFEM fluid";
                   const fluid::FluidConfig& fc = *c.body_fitted;
                   if (fc.mesh_motion != fluid::MeshMotionKind::ale)
                     return "the monolithic algorithm needs the ALE fluid "
                            "(fields.fluid.mesh_motion: ale)";
                   if (fc.static_condensation)
                     return "the monolithic algorithm needs the fluid's full system "
                            "(fields.fluid.element.static_condensation: false)";
                   if (fc.linearization != fluid::Linearization::newton || fc.picard_iterations > 0)
                     return "the monolithic algorithm needs the fluid's Newton linearization "
                            "(no Picard iterations)";
                   return "";
                 },
                 [](const std::shared_ptr<void>& p,
                    const core::TimeLoopParams& t) -> std::optional<core::TimeScale> {
                   const auto& c = *std::static_pointer_cast<FluidChoice>(p);
                   if (!c.body_fitted) return std::nullopt;  // XFEM fluid: not yet
                   return fluid::time_scale(*c.body_fitted, t.end);
                 },
                 [](const std::shared_ptr<void>& p, const core::InterfaceSurface& s) {
                   // The XFEM fluid embeds the structure's surface in its fixed mesh.
                   auto& c = *std::static_pointer_cast<FluidChoice>(p);
                   if (!c.xfem) return false;
                   // Closable (2D) or closed (3D)? Throws std::invalid_argument why not.
                   fluid::xfem::SurfaceClosure check(s, c.xfem->fluid.dim);
                   c.xfem->coupled_surface = s;
                   return true;
                 }});
    return k;
  }();
  return kinds;
}

}  // namespace fsci::coupling
