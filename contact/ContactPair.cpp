#include "contact/ContactPair.hpp"

#include <algorithm>
#include <stdexcept>

namespace fsci::contact {

void ContactPair::setup(const core::Mesh& mesh, const core::DofMap& dofs) {
  const core::CellBlock* sf = mesh.find_face_set(params.slave);
  if (!sf)
    throw std::invalid_argument("contact " + params.name + ": no face set '" + params.slave + "'");
  slave = make_surface(params.slave, mesh, *sf, dofs);
  plane = params.master_kind == MasterKind::rigid_plane;
  if (params.master_kind == MasterKind::surface) {
    const core::CellBlock* mf = mesh.find_face_set(params.master);
    if (!mf)
      throw std::invalid_argument("contact " + params.name + ": no face set '" + params.master +
                                  "'");
    master = make_surface(params.master, mesh, *mf, dofs);
    std::vector<int> a = slave.field_node, b = master.field_node;  // both sorted
    std::vector<int> common;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    if (!common.empty())
      throw std::invalid_argument("contact " + params.name + ": slave '" + params.slave +
                                  "' and master '" + params.master + "' share " +
                                  std::to_string(common.size()) + " node(s)");
  } else if (params.master_kind == MasterKind::rigid_mesh) {
    const core::CellBlock* mf = params.rigid_mesh.find_face_set(params.rigid_face_set);
    if (!mf)
      throw std::invalid_argument("contact " + params.name +
                                  ": the obstacle mesh has no face set '" + params.rigid_face_set +
                                  "'");
    master = make_rigid_surface(params.rigid_face_set, params.rigid_mesh, *mf, params.motion);
  }
  init();
}

void ContactPair::init() {
  plane = params.master_kind == MasterKind::rigid_plane;
  normals.build_patches(slave);
  integrator = make_mortar_integrator(slave.type, plane ? core::CellType::point1 : master.type);
  const int n = slave.num_nodes();
  z.assign(n, 0.0);
  z_committed.assign(n, 0.0);
  active.assign(n, 0);
  active_committed.assign(n, 0);
  eligible.assign(n, 0);
  force_normal.assign(n, Eigen::Vector3d::Zero());
  full_D.assign(n, 0.0);
}

void ContactPair::update(const Eigen::VectorXd& x, double t) {
  slave.update(x, t);
  if (plane) {
    const Eigen::Vector3d n = params.plane.normal;
    for (auto& f : force_normal) f = -n;
    return;
  }
  master.update(x, t);
  normals.compute(slave);
  force_normal = normals.n;
}

IntegrationInput ContactPair::input(const MortarOptions& opt) const {
  IntegrationInput in;
  in.slave = &slave;
  in.normals = &normals;
  in.options = opt;
  if (plane) {
    in.plane = &current_plane_;
  } else {
    in.master = &master;
    in.cand_offsets = &cand_offsets;
    in.cand_master = &cand_master;
  }
  return in;
}

void ContactPair::search(double margin, std::vector<int>& offsets, std::vector<int>& masters) {
  offsets.assign(slave.num_faces() + 1, 0);
  masters.clear();
  if (plane) return;
  auto boxes = [](const ContactSurface& s, std::vector<Box>& out) {
    const Eigen::Matrix3Xd& xc = s.x_committed.cols() == s.x.cols() ? s.x_committed : s.X;
    out.resize(s.num_faces());
    for (int f = 0; f < s.num_faces(); ++f) {
      Box& b = out[f];
      for (int i = 0; i < 3; ++i) b.lo[i] = b.hi[i] = s.x(i, s.face(f)[0]);
      for (int a : s.face(f))
        for (int i = 0; i < 3; ++i) {
          b.lo[i] = std::min({b.lo[i], s.x(i, a), xc(i, a)});
          b.hi[i] = std::max({b.hi[i], s.x(i, a), xc(i, a)});
        }
    }
  };
  boxes(slave, slave_boxes_);
  boxes(master, master_boxes_);
  const double h = std::max(slave.mean_face_size(), master.mean_face_size());
  for (auto& b : master_boxes_) b.inflate(0.5 * margin * h);
  tree_.build(master_boxes_);
  for (int f = 0; f < slave.num_faces(); ++f) {
    Box b = slave_boxes_[f];
    b.inflate(0.5 * margin * h);
    tree_.query(b, [&](int m) { masters.push_back(m); });
    std::sort(masters.begin() + offsets[f], masters.end());
    offsets[f + 1] = static_cast<int>(masters.size());
  }
}

void ContactPair::commit_positions(const Eigen::VectorXd& x, double t) {
  slave.update(x, t);
  slave.x_committed = slave.x;
  if (plane) return;
  master.update(x, t);
  master.x_committed = master.x;
}

bool ContactPair::candidates_in_pattern() const {
  if (plane) return true;
  for (int s = 0; s < slave.num_faces(); ++s)
    for (int k = cand_offsets[s]; k < cand_offsets[s + 1]; ++k)
      if (!std::binary_search(pattern_pairs.begin(), pattern_pairs.end(), key(s, cand_master[k])))
        return false;
  return true;
}

void ContactPair::integrate_values(const MortarOptions& opt, double t) {
  if (plane) {
    current_plane_ = params.plane;
    if (params.motion) current_plane_.point += params.motion(params.plane.point, t);
  }
  integrator->values(input(opt), data);
  if (plane) {
    full_D = data.D;
    return;
  }
  // int N_j over the whole faces: the same integrals against a plane that covers everything.
  if (!coverage_) coverage_ = make_mortar_integrator(slave.type, core::CellType::point1);
  IntegrationInput in;
  in.slave = &slave;
  RigidPlane p;
  in.plane = &p;
  coverage_->values(in, coverage_data_);
  full_D = coverage_data_.D;
}

bool ContactPair::update_active_set(double min_coverage, int* entered, int* left) {
  bool changed = false;
  for (int j = 0; j < slave.num_nodes(); ++j) {
    const double D = data.D[j];
    eligible[j] = full_D[j] > 0 && D > 0 && D >= min_coverage * full_D[j];
    if (!eligible[j]) z[j] = 0.0;
    const char a = eligible[j] && z[j] - params.c_n * nodal_gap(j) > 0.0;
    if (a != active[j]) {
      changed = true;
      if (a && entered) ++*entered;
      if (!a && left) ++*left;
    }
    active[j] = a;
  }
  return changed;
}

}  // namespace fsci::contact
