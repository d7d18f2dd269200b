// A field whose DOF set changes between steps, through the lifecycle of
// core/field/DofSetChange.hpp: transient heat conduction u_t - lap u = 1 (backward Euler) on
// the cells of a 4 x 1 strip (8 x 2 quad4) whose centre lies left of a front
// x_f(t) = 0.5 + 3 sin(pi t); u = 0 at x = 0, insulated elsewhere. Over eight steps of 0.125 the
// domain has 3, 5, 7, 7, 7, 5, 3, 1 columns: nodes are added and dropped.
//  - DofTransfer keeps the values of the DOFs present before and after bitwise and fills new ones.
//  - The symbolic factorization is redone once per DOF-set change (6 in 8 steps), not per step.
//  - The XDMF series has a new grid per topology change (6), each step on the grid of its
//    domain; every DataItem names an array of the stated shape, and the cells index the grid's
//    nodes (what ParaView needs to read it).
//  - Checkpoint after step 4 and restart: the final state equals the uninterrupted run's
//    bitwise, and the resumed output files describe the same series.
//  - The solution is one-dimensional (equal at equal x): the assembly on the changing
//    numbering is right.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/fem/CellLoop.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/field/DofSetChange.hpp"
#include "core/field/Field.hpp"
#include "core/io/Checkpoint.hpp"
#include "core/io/Hdf5File.hpp"
#include "core/io/XdmfWriter.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/mesh/generators/Structured.hpp"

#include "support/TestFiles.hpp"

namespace fsci::core {
namespace {

namespace fs = std::filesystem;

class GrowingStrip final : public Field {
 public:
  GrowingStrip() : full_(make_rectangle(0, 0, 4, 1, 8, 2, CellType::quad4)) {
    tab_ = tabulate(CellType::quad4, quadrature(CellType::quad4, 2));
    LinearSolverParams lp;
    lp.kind = LinearSolverKind::umfpack;
    solver_ = make_linear_solver(lp);
    rebuild(active_cells(0.0));
    u_n_ = u_ = Eigen::VectorXd::Zero(dofs_.num_dofs());
  }

  // The cells whose centre lies left of the front.
  std::vector<int> active_cells(double t) const {
    const double front = 0.5 + 3.0 * std::sin(std::numbers::pi * t);
    std::vector<int> cells;
    const CellBlock& b = full_.blocks[0];
    for (int c = 0; c < b.num_cells(); ++c) {
      double xc = 0;
      for (int n : b.cell(c)) xc += full_.node(n)[0] / 4;
      if (xc < front) cells.push_back(c);
    }
    return cells;
  }

  std::string name() const override { return "strip"; }

  void prepare_step(double t_new, double dt) override {
    t_new_ = t_new;
    dt_ = dt;
    step_active_ = active_;
    step_u_n_ = u_n_;
    const std::vector<int> next = active_cells(t_new);
    if (next != active_) {
      const DofMap old = dofs_;  // 1. rebuild (3. re-pattern inside)
      rebuild(next);
      const DofTransfer tr(old, dofs_);  // 2. transfer the history
      u_n_ = tr.apply(u_n_, 0.0);
      transfers_.push_back({tr.num_kept(), tr.num_added(), tr.num_dropped()});
      for (size_t d = 0; d < tr.source().size(); ++d)
        if (tr.source()[d] >= 0 && u_n_[d] != step_u_n_[tr.source()[d]]) transfer_exact_ = false;
    }
    u_ = u_n_;
  }

  SolveReport solve_step(const InterfaceData&, InterfaceData&) override {
    K_.set_zero();
    Eigen::VectorXd b = Eigen::VectorXd::Zero(dofs_.num_equations());
    const CellBlock& cells = sub_.blocks[0];
    CellSource src(cells, dofs_, sub_.coords.data());
    src.states[0] = &u_n_;
    auto kernel = [&](const Cell<4, 2, 4>& cell, const Tabulation& tab, double* re, double* ke) {
      for (int q = 0; q < tab.num_points; ++q) {
        const double* N = tab.values(q);
        const double* dN = tab.gradients(q);
        double J[2][2] = {{0, 0}, {0, 0}};
        for (int a = 0; a < 4; ++a)
          for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) J[i][j] += cell.X[a * 2 + i] * dN[a * 2 + j];
        const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        const double w = tab.weights[q] * det;
        double g[4][2];
        for (int a = 0; a < 4; ++a) {
          g[a][0] = (J[1][1] * dN[a * 2] - J[1][0] * dN[a * 2 + 1]) / det;
          g[a][1] = (-J[0][1] * dN[a * 2] + J[0][0] * dN[a * 2 + 1]) / det;
        }
        double un = 0;
        for (int a = 0; a < 4; ++a) un += N[a] * cell.values[0][a];
        for (int a = 0; a < 4; ++a) {
          re[a] += w * N[a] * (un / dt_ + 1.0);
          for (int e = 0; e < 4; ++e)
            ke[a * 4 + e] += w * (N[a] * N[e] / dt_ + g[a][0] * g[e][0] + g[a][1] * g[e][1]);
        }
      }
    };
    cell_loop<CellType::quad4, 2, 4>(src, uniform_rule(tab_), kernel,
                                     CellTarget(MatrixBlock(K_), ScatterBy::equation, b.data()));
    Eigen::VectorXd x(dofs_.num_equations());
    solver_->factorize(K_);
    solver_->solve(b, x);
    for (int d = 0; d < dofs_.num_dofs(); ++d)
      u_[d] = dofs_.equation(d) < 0 ? 0.0 : x[dofs_.equation(d)];
    SolveReport rep;
    rep.converged = true;
    rep.iterations = 1;
    return rep;
  }

  void commit_step() override {
    u_n_ = u_;
    t_n_ = t_new_;
  }
  void reject_step() override {
    if (active_ != step_active_) rebuild(step_active_);
    u_n_ = u_ = step_u_n_;
  }

  std::vector<std::string> monitor_columns() const override { return {"strip_dofs"}; }
  void monitor(std::map<std::string, double>& row) const override {
    row["strip_dofs"] = dofs_.num_dofs();
  }
  void open_output(const std::string& dir, bool resume, double resume_time) override {
    writer_ = std::make_unique<XdmfWriter>(
        dir, "strip", out_, resume ? std::optional<double>(resume_time) : std::nullopt);
    out_written_ = true;
  }
  void write_output(double t) override {
    if (!writer_) return;
    if (!out_written_) writer_->set_mesh(out_);  // a new grid for the new topology
    out_written_ = true;
    OutputField f{"temperature", 1, {}};
    for (int n : out_nodes_) f.data.push_back(u_[dofs_.dof(0, n, 0)]);
    writer_->write_step(t, {f});
  }
  void save(Checkpoint& cp) const override {
    cp.vectors["strip/active_cells"] = ids_to_vector(active_);
    cp.vectors["strip/temperature"] = u_n_;
    cp.scalars["strip/time"] = t_n_;
  }
  void load(const Checkpoint& cp) override {
    rebuild(vector_to_ids(cp.vector("strip/active_cells")));
    const Eigen::VectorXd& u = cp.vector("strip/temperature");
    if (u.size() != dofs_.num_dofs()) throw std::runtime_error("checkpoint: wrong DOF count");
    u_n_ = u_ = u;
    t_n_ = cp.scalars.at("strip/time");
  }

  const DofMap& dofs() const { return dofs_; }
  const Mesh& mesh() const { return full_; }
  const Eigen::VectorXd& state() const { return u_n_; }
  const LinearSolver& solver() const { return *solver_; }
  const XdmfWriter& writer() const { return *writer_; }
  struct Transfer {
    int kept, added, dropped;
  };
  const std::vector<Transfer>& transfers() const { return transfers_; }
  bool transfer_exact() const { return transfer_exact_; }

 private:
  // The DOF map, the pattern and the output mesh of the cells `active`.
  void rebuild(std::vector<int> active) {
    active_ = std::move(active);
    const CellBlock& all = full_.blocks[0];
    sub_ = Mesh();
    sub_.dim = 2;
    sub_.coords = full_.coords;  // the node ids stay those of the full mesh
    CellBlock b;
    b.name = "strip";
    b.type = CellType::quad4;
    for (int c : active_)
      for (int n : all.cell(c)) b.connectivity.push_back(n);
    sub_.blocks.push_back(b);
    dofs_ = DofMap();
    dofs_.add_field({"temperature", 1, NodeSubset::all});
    dofs_.distribute(sub_);
    for (int n = 0; n < sub_.num_nodes(); ++n)
      if (dofs_.node_has_field(0, n) && sub_.node(n)[0] < 1e-12)
        dofs_.constrain(dofs_.dof(0, n, 0));
    dofs_.number_equations();
    K_ = SparseMatrix();
    build_pattern(sub_, dofs_, K_);
    K_.set_symmetric(true);
    // Output: only the nodes of active cells, renumbered.
    out_ = Mesh();
    out_.dim = 2;
    out_nodes_.clear();
    std::vector<int> local(full_.num_nodes(), -1);
    for (int n = 0; n < full_.num_nodes(); ++n)
      if (dofs_.node_has_field(0, n)) {
        local[n] = static_cast<int>(out_nodes_.size());
        out_nodes_.push_back(n);
        for (int i = 0; i < 3; ++i) out_.coords.push_back(full_.node(n)[i]);
      }
    for (int& n : b.connectivity) n = local[n];
    out_.blocks.push_back(std::move(b));
    out_written_ = false;
  }

  Mesh full_, sub_, out_;
  Tabulation tab_;
  std::unique_ptr<LinearSolver> solver_;
  std::unique_ptr<XdmfWriter> writer_;
  DofMap dofs_;
  SparseMatrix K_;
  std::vector<int> active_, step_active_, out_nodes_;
  Eigen::VectorXd u_, u_n_, step_u_n_;
  double t_n_ = 0, t_new_ = 0, dt_ = 0;
  bool out_written_ = false, transfer_exact_ = true;
  std::vector<Transfer> transfers_;
};

constexpr double kDt = 0.125;

void run_steps(GrowingStrip& f, int from, int to) {
  InterfaceData in, out;
  for (int k = from; k <= to; ++k) {
    f.prepare_step(k * kDt, kDt);
    ASSERT_TRUE(f.solve_step(in, out).converged);
    f.commit_step();
    f.write_output(k * kDt);
  }
}

std::string fresh_dir(const std::string& name) {
  return test::scratch_dir("field/" + name).string();
}

// The values of attribute `key` of every XML element named `tag`, in order.
std::vector<std::string> attribute_values(const std::string& xml, const std::string& tag,
                                          const std::string& key) {
  std::vector<std::string> out;
  for (size_t p = xml.find("<" + tag); p != std::string::npos; p = xml.find("<" + tag, p + 1)) {
    const size_t end = xml.find('>', p);
    const size_t k = xml.find(key + "=\"", p);
    if (k == std::string::npos || k > end) continue;
    const size_t v = k + key.size() + 2;
    out.push_back(xml.substr(v, xml.find('"', v) - v));
  }
  return out;
}

// Every DataItem's "file.h5:/path" with its dimensions.
std::vector<std::pair<std::string, std::string>> data_items(const std::string& xml) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto dims = attribute_values(xml, "DataItem", "Dimensions");
  size_t p = 0;
  for (const auto& d : dims) {
    p = xml.find("<DataItem", p);
    const size_t a = xml.find('>', p) + 1, b = xml.find("</DataItem>", a);
    out.emplace_back(xml.substr(a, b - a), d);
    p = b;
  }
  return out;
}

TEST(ChangingDofSet, TransferKeepsValuesAndFillsNewDofs) {
  const Mesh m = make_rectangle(0, 0, 2, 1, 2, 1, CellType::quad4);
  Mesh left = m;
  left.blocks[0].connectivity.resize(4);  // the first cell only
  DofMap a, b;
  for (DofMap* d : {&a, &b}) d->add_field({"u", 2, NodeSubset::all});
  a.distribute(left);
  b.distribute(m);
  const DofTransfer grow(a, b), shrink(b, a);
  EXPECT_EQ(grow.num_kept(), 8);
  EXPECT_EQ(grow.num_added(), 4);
  EXPECT_EQ(grow.num_dropped(), 0);
  EXPECT_EQ(shrink.num_dropped(), 4);
  EXPECT_FALSE(grow.identity());
  EXPECT_TRUE(DofTransfer(b, b).identity());
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(8, 0.1, 0.8);
  const Eigen::VectorXd w = grow.apply(v, -1.0);
  for (int n = 0; n < m.num_nodes(); ++n)
    for (int c = 0; c < 2; ++c)
      EXPECT_EQ(w[b.dof(0, n, c)], a.node_has_field(0, n) ? v[a.dof(0, n, c)] : -1.0);
  EXPECT_EQ(shrink.apply(w), v);
  EXPECT_THROW(grow.apply(w), std::invalid_argument);
  DofMap other;
  other.add_field({"p", 1, NodeSubset::all});
  other.distribute(m);
  EXPECT_THROW(DofTransfer(a, other), std::invalid_argument);
  EXPECT_EQ(vector_to_ids(ids_to_vector({3, 0, 7})), (std::vector<int>{3, 0, 7}));
  EXPECT_THROW(vector_to_ids(Eigen::VectorXd::Constant(1, 0.5)), std::invalid_argument);
}

TEST(ChangingDofSet, GrowAndShrinkWithOutputAndRestart) {
  const std::string dir_a = fresh_dir("strip_full"), dir_b = fresh_dir("strip_restart");
  GrowingStrip a;
  a.open_output(dir_a, false, 0.0);
  a.write_output(0.0);
  run_steps(a, 1, 8);

  // Columns 1, 3, 5, 7, 7, 7, 5, 3, 1 from t = 0 on: six changes after the start.
  ASSERT_EQ(a.transfers().size(), 6u);
  const int rows = 3;                           // nodes per column of vertices
  EXPECT_EQ(a.transfers()[0].added, 2 * rows);  // 1 -> 3 columns of cells: 2 -> 4 of nodes
  EXPECT_EQ(a.transfers()[0].dropped, 0);
  EXPECT_EQ(a.transfers()[3].dropped, 2 * rows);  // 7 -> 5 columns
  EXPECT_EQ(a.transfers()[3].added, 0);
  EXPECT_EQ(a.transfers()[5].kept, 2 * rows);  // 3 -> 1 column
  EXPECT_TRUE(a.transfer_exact());
  EXPECT_EQ(a.dofs().num_dofs(), 2 * rows);
  // One symbolic analysis per DOF set: the first solve's and one per change after step 1
  // (steps 2, 3, 6, 7, 8); steps 4 and 5 keep step 3's.
  EXPECT_EQ(a.solver().stats().symbolic_count, 6);
  EXPECT_EQ(a.solver().stats().numeric_count, 8);
  // The state is one-dimensional: equal at equal x.
  const Mesh& m = a.mesh();
  for (int n = 0; n < m.num_nodes(); ++n)
    for (int o = 0; o < m.num_nodes(); ++o)
      if (a.dofs().node_has_field(0, n) && a.dofs().node_has_field(0, o) &&
          std::abs(m.node(n)[0] - m.node(o)[0]) < 1e-12) {
        EXPECT_NEAR(a.state()[a.dofs().dof(0, n, 0)], a.state()[a.dofs().dof(0, o, 0)], 1e-13);
      }

  // The output: 9 steps on 7 grids (the initial one and six changes), each step on its own.
  EXPECT_EQ(a.writer().num_steps(), 9);
  EXPECT_EQ(a.writer().num_meshes(), 7);
  const std::string xml = test::read_text(dir_a + "/strip.xdmf");
  const std::vector<std::string> cells = attribute_values(xml, "Topology", "NumberOfElements");
  EXPECT_EQ(cells, (std::vector<std::string>{"2", "6", "10", "14", "14", "14", "10", "6", "2"}));
  {
    Hdf5File h5(dir_a + "/strip.h5", Hdf5File::Mode::read);
    for (const auto& [item, dims] : data_items(xml)) {
      const std::string path = item.substr(item.find(':') + 1);
      ASSERT_EQ(item.substr(0, item.find(':')), "strip.h5");
      int64_t r = 0, c = 0;
      if (path.find("topology") != std::string::npos)
        h5.read_ints(path, &r, &c);
      else
        h5.read_doubles(path, &r, &c);
      EXPECT_EQ(std::to_string(r) + (c > 1 ? " " + std::to_string(c) : ""), dims) << path;
    }
    // Every grid's cells index its own nodes.
    for (int g = 0; g < 7; ++g) {
      char name[32];
      std::snprintf(name, sizeof name, g ? "/mesh_%06d" : "/mesh", g);
      int64_t nodes = 0;
      h5.read_doubles(std::string(name) + "/geometry", &nodes);
      for (int v : h5.read_ints(std::string(name) + "/topology")) {
        EXPECT_GE(v, 0);
        EXPECT_LT(v, nodes);
      }
    }
  }

  // Restart after step 4 (on the 7-column set) into a second directory.
  Checkpoint cp;
  {
    GrowingStrip b;
    b.open_output(dir_b, false, 0.0);
    b.write_output(0.0);
    run_steps(b, 1, 4);
    b.save(cp);
    cp.step = 4;
    cp.time = 4 * kDt;
    cp.write(dir_b + "/checkpoint.h5");
    run_steps(b, 5, 6);  // output the restart must drop
  }
  GrowingStrip c;
  c.load(Checkpoint::read(dir_b + "/checkpoint.h5"));
  c.open_output(dir_b, true, 4 * kDt);
  EXPECT_EQ(c.writer().num_steps(), 5);
  EXPECT_EQ(c.writer().num_meshes(), 4);
  run_steps(c, 5, 8);
  ASSERT_EQ(c.state().size(), a.state().size());
  EXPECT_EQ(c.state(), a.state()) << "bitwise";
  EXPECT_EQ(test::read_text(dir_b + "/strip.xdmf"), xml);
  Hdf5File ha(dir_a + "/strip.h5", Hdf5File::Mode::read),
      hb(dir_b + "/strip.h5", Hdf5File::Mode::read);
  EXPECT_EQ(hb.list("/"), ha.list("/"));
  EXPECT_EQ(hb.read_doubles("/step_000008/temperature"),
            ha.read_doubles("/step_000008/temperature"));
  EXPECT_EQ(hb.read_ints("/mesh_000006/topology"), ha.read_ints("/mesh_000006/topology"));
}

// A rejected step that changed the DOF set goes back to the old set and its history.
TEST(ChangingDofSet, RejectReturnsToTheOldSet) {
  GrowingStrip f;
  run_steps(f, 1, 1);
  const Eigen::VectorXd u1 = f.state();
  const int n1 = f.dofs().num_dofs();
  f.prepare_step(2 * kDt, kDt);
  EXPECT_GT(f.dofs().num_dofs(), n1);
  f.reject_step();
  EXPECT_EQ(f.dofs().num_dofs(), n1);
  EXPECT_EQ(f.state(), u1);
}

}  // namespace
}  // namespace fsci::core
