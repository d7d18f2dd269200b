#pragma once
// Time series of a mesh and its fields for ParaView: `<name>.h5` holds the arrays, `<name>.xdmf`
// (XDMF 3) describes them as a temporal collection of uniform grids. The mesh (one topology of the
// single cell type, or Mixed when the volume blocks differ) is written once; each write_step()
// appends point and cell data and rewrites the small XML file, so the files are valid after every
// step and after a crash.
//
// Calling order: XdmfWriter w(dir, "structure", mesh); w.write_step(t, point, cell); ...
// A field whose topology changes between steps (core/field/DofSetChange.hpp) calls
// w.set_mesh(new_mesh) before the next write_step(): the new mesh is stored once as a new grid
// and every later step refers to it, earlier steps keep theirs (ParaView shows each step on its
// own grid). On restart, XdmfWriter(dir, name, mesh, /*resume_until_time=*/t_checkpoint)
// reopens the HDF5 file, keeps the steps with time <= t_checkpoint and drops later ones (and
// the grids only they used); `mesh` must be the grid of the last kept step (the restored
// state's topology), else the resume is refused.
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/Mesh.hpp"

namespace fsci::core {

struct OutputField {
  std::string name;          // "displacement", "pressure", ...
  int components = 1;        // 1 scalar, 2/3 vector (2D vectors are padded to 3), 9 tensor
  std::vector<double> data;  // components values per node (point data) or per cell (cell data)
};

class Hdf5File;

class XdmfWriter {
 public:
  XdmfWriter(const std::string& directory, const std::string& name, const Mesh& mesh,
             std::optional<double> resume_until_time = std::nullopt);
  ~XdmfWriter();
  void write_step(double time, const std::vector<OutputField>& point_data,
                  const std::vector<OutputField>& cell_data = {});
  // The steps from now on belong to `mesh` (a topology change); a mesh equal to the current
  // one (coordinates and cells) is no change.
  void set_mesh(const Mesh& mesh);
  int num_steps() const { return static_cast<int>(times_.size()); }
  int num_meshes() const { return static_cast<int>(meshes_.size()); }
  std::string xdmf_path() const;
  std::string h5_path() const;

 private:
  // One stored grid: /mesh (the first) or /mesh_000001, ...; the XML fragments are also
  // attributes of its group, so a resumed writer rebuilds the description without the Mesh.
  struct MeshInfo {
    int num_nodes = 0, num_cells = 0;
    std::string topology_xml, geometry_xml;
  };
  std::string dir_, name_;
  std::unique_ptr<Hdf5File> h5_;
  std::vector<double> times_;
  std::vector<int> step_mesh_;  // per step, its index in meshes_
  std::vector<std::vector<std::pair<std::string, int>>> point_fields_, cell_fields_;
  std::vector<MeshInfo> meshes_;
  std::vector<double> geometry_;  // the current mesh's arrays, to recognise an unchanged mesh
  std::vector<int> topology_;
  void write_mesh(const Mesh& mesh);  // appends to meshes_
  void write_xml() const;
};

}  // namespace fsci::core
