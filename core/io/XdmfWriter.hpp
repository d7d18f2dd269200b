#pragma once
// Time series of a mesh and its fields for ParaView: `<name>.h5` holds the arrays, `<name>.xdmf`
// (XDMF 3) describes them as a temporal collection of uniform grids. The mesh (one topology of the
// single cell type, or Mixed when the volume blocks differ) is written once; each write_step()
// appends point and cell data and rewrites the small XML file, so the files are valid after every
// step and after a crash.
//
// Calling order: XdmfWriter w(dir, "structure", mesh); w.write_step(t, point, cell); ...
// On restart, XdmfWriter(dir, name, mesh, /*resume_until_time=*/t_checkpoint) reopens the HDF5
// file, keeps the steps with time <= t_checkpoint and drops later ones.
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
  int num_steps() const { return static_cast<int>(times_.size()); }
  std::string xdmf_path() const;
  std::string h5_path() const;

 private:
  struct StepInfo;
  std::string dir_, name_;
  int num_nodes_ = 0, num_cells_ = 0;
  std::unique_ptr<Hdf5File> h5_;
  std::vector<double> times_;
  std::vector<std::vector<std::pair<std::string, int>>> point_fields_, cell_fields_;
  std::string topology_xml_, geometry_xml_;
  void write_mesh(const Mesh& mesh);
  void write_xml() const;
};

}  // namespace fsci::core
