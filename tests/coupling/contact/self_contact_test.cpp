// Self-contact (slave and master on the same body, different face sets): a C-shaped clip,
// 2 x 1.02, a slot 0.02 wide cut from x = 0.4 to the right end between two arms 0.5 thick
// (a Gmsh mesh written here, quad4, nodes matching across the slot). Its bottom is held, its
// top pushed down by 0.03 (Neo-Hooke, E = 1000, nu = 0.3): the back compresses, the slot
// closes and its two faces press on each other. Checked: no penetration (1e-10), the contact
// forces are internal (the top and bottom reactions balance to 1e-9 relative; with the slot
// open they are the back's alone), the slot faces carry a good part of the load (more than 30 %
// of the top reaction asserted; measured 17.87 of 35.04, 15 of 17 slave nodes active, 3 Newton
// iterations), and swapping slave and master gives the same total contact force (asserted to
// 1 %; with the nodes matching across the slot it agrees to 8 digits).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ContactRun.hpp"

namespace fsci {
namespace {

// The clip as a Gmsh 4.1 file: a tensor grid over x in [0, 2] (4 + 16 cells, the slot from
// x = 0.4), y in [0, 1.02] (5 cells, the slot layer 0.5..0.52, 5 cells), without the slot
// layer's cells right of x = 0.4. Face sets (counter-clockwise about their cells, so normals
// point out): bottom, top, slot_lower (y = 0.5, the lower arm), slot_upper (y = 0.52).
std::string write_clip_mesh() {
  std::vector<double> xs, ys;
  for (int i = 0; i <= 4; ++i) xs.push_back(0.1 * i);
  for (int i = 1; i <= 16; ++i) xs.push_back(0.4 + 0.1 * i);
  for (int i = 0; i <= 5; ++i) ys.push_back(0.1 * i);
  for (int i = 0; i <= 5; ++i) ys.push_back(0.52 + 0.1 * i);
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  auto id = [&](int i, int j) { return 1 + i + nx * j; };
  std::vector<std::array<int, 4>> quads;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      if (j == 5 && i >= 4) continue;  // the slot
      quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  std::vector<std::vector<std::array<int, 2>>> lines(4);  // bottom, top, slot_lower, slot_upper
  for (int i = 0; i + 1 < nx; ++i) {
    lines[0].push_back({id(i, 0), id(i + 1, 0)});
    lines[1].push_back({id(i + 1, ny - 1), id(i, ny - 1)});
    if (i >= 4) {
      lines[2].push_back({id(i + 1, 5), id(i, 5)});
      lines[3].push_back({id(i, 6), id(i + 1, 6)});
    }
  }
  const std::string path = std::string(FSCI_TEST_TMP) + "/self_contact_clip.msh";
  std::filesystem::create_directories(FSCI_TEST_TMP);
  std::ofstream f(path);
  f << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n5\n"
    << "1 1 \"bottom\"\n1 2 \"top\"\n1 3 \"slot_lower\"\n1 4 \"slot_upper\"\n2 5 \"clip\"\n"
    << "$EndPhysicalNames\n$Entities\n0 4 1 0\n";
  for (int c = 1; c <= 4; ++c) f << c << " 0 0 0 2 1.02 0 1 " << c << " 0\n";
  f << "1 0 0 0 2 1.02 0 1 5 0\n$EndEntities\n$Nodes\n1 " << nx * ny << " 1 " << nx * ny
    << "\n2 1 0 " << nx * ny << "\n";
  for (int k = 1; k <= nx * ny; ++k) f << k << "\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) f << xs[i] << " " << ys[j] << " 0\n";
  int total = static_cast<int>(quads.size());
  for (const auto& l : lines) total += static_cast<int>(l.size());
  f << "$EndNodes\n$Elements\n5 " << total << " 1 " << total << "\n";
  int e = 1;
  for (int c = 0; c < 4; ++c) {
    f << "1 " << c + 1 << " 1 " << lines[c].size() << "\n";
    for (const auto& l : lines[c]) f << e++ << " " << l[0] << " " << l[1] << "\n";
  }
  f << "2 1 3 " << quads.size() << "\n";
  for (const auto& q : quads)
    f << e++ << " " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  f << "$EndElements\n";
  return path;
}

struct ClipResult {
  double contact_force = 0, top = 0, bottom = 0, penetration = 0;
  int active = 0, iterations = 0;
};

ClipResult run_clip(const std::string& mesh, const std::string& slave, const std::string& master,
                    double push) {
  char value[64];
  std::snprintf(value, sizeof value, "\"-%g*t\"", push);
  const std::string yaml =
      "scene: self-contact\ndimension: 2\ntime: {end: 1.0, steps: 2}\nfields:\n"
      "  structure:\n    bodies:\n      - name: clip\n        mesh: {file: " +
      mesh +
      "}\n        material: {model: neo-hooke, youngs_modulus: 1000, poisson_ratio: 0.3}\n"
      "    dirichlet:\n      - {boundary: bottom, value: [0, 0]}\n"
      "      - {boundary: top, value: [0, " +
      std::string(value) +
      "]}\n    monitor:\n"
      "      - {name: f_top, quantity: reaction, component: y, boundary: top}\n"
      "      - {name: f_bottom, quantity: reaction, component: y, boundary: bottom}\n"
      "  contact:\n    pairs:\n      - {slave: clip/" +
      slave + ", master: clip/" + master + "}\n";
  test::ContactRun run(yaml);
  ClipResult r;
  if (!run.run()) return r;
  std::map<std::string, double> row;
  run.field->monitor(row);
  r.top = row.at("f_top");
  r.bottom = row.at("f_bottom");
  r.contact_force = run.contact->contact_force().norm();
  r.penetration = run.contact->max_penetration();
  r.active = run.contact->active_nodes();
  r.iterations = run.newton.back().iterations;
  std::printf(
      "slave %s: contact force %.8g, top reaction %.8g, bottom %.8g, %d active, max "
      "penetration %.2e, %d Newton iterations\n",
      slave.c_str(), r.contact_force, r.top, r.bottom, r.active, r.penetration, r.iterations);
  return r;
}

TEST(SelfContact, ClipClosesWithInternalForces) {
  const std::string mesh = write_clip_mesh();
  const ClipResult open = run_clip(mesh, "slot_upper", "slot_lower", 0.01);
  EXPECT_EQ(open.active, 0);
  EXPECT_EQ(open.contact_force, 0.0);
  const ClipResult a = run_clip(mesh, "slot_upper", "slot_lower", 0.03);
  const ClipResult b = run_clip(mesh, "slot_lower", "slot_upper", 0.03);
  for (const ClipResult* r : {&a, &b}) {
    ASSERT_GT(r->contact_force, 0.0);
    EXPECT_GT(r->active, 8);
    EXPECT_LT(r->penetration, 1e-10);
    EXPECT_NEAR(r->top + r->bottom, 0.0, 1e-9 * std::abs(r->top));
    EXPECT_GT(r->contact_force, 0.3 * std::abs(r->top));
    EXPECT_LE(r->iterations, 8);
  }
  EXPECT_NEAR(a.contact_force, b.contact_force, 0.01 * a.contact_force);
}

}  // namespace
}  // namespace fsci
