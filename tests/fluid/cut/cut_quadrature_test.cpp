// Exactness of the cut-cell quadrature (fluid/cut/CutQuadrature.hpp): the volume rules of the
// cut cells (sub-simplex Gauss rules mapped back to the parent's reference coordinates) and the
// boundary rules integrate every monomial up to the rule's degree exactly over the fluid part and
// the interface, in 2D (quad4, graded quad4, tri3) and 3D (hex8, tapered hex8, tet4). The fluid
// is the unit square / cube minus a general polygon / tetrahedron cutting the cells arbitrarily;
// the exact values come from the divergence theorem on the body's straight faces (Gauss rules of
// sufficient degree on the edges / triangles), so they hold to round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "CutTestUtil.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::fluid::cut::test {
namespace {

using core::CellType;

double ipow(double x, int k) {
  double r = 1;
  for (int i = 0; i < k; ++i) r *= x;
  return r;
}

// Monomial integrals over the polygon (counter-clockwise vertices) and over its boundary.
// Area: int x^a y^b dA = contour integral of x^(a+1) y^b / (a+1) dy (Green).
struct PolygonMoments {
  std::vector<std::array<double, 2>> v;
  template <class F>
  double edge_sum(F&& f) const {
    std::vector<double> t, w;
    core::gauss_legendre(12, t, w);
    double s = 0;
    for (size_t e = 0; e < v.size(); ++e) {
      const auto& p0 = v[e];
      const auto& p1 = v[(e + 1) % v.size()];
      for (size_t q = 0; q < t.size(); ++q) {
        const double u = 0.5 * (t[q] + 1);
        const double x = p0[0] + u * (p1[0] - p0[0]), y = p0[1] + u * (p1[1] - p0[1]);
        s += 0.5 * w[q] * f(x, y, p1[0] - p0[0], p1[1] - p0[1]);
      }
    }
    return s;
  }
  double area(int a, int b) const {
    return edge_sum([&](double x, double y, double, double dy) {
      return ipow(x, a + 1) * ipow(y, b) / (a + 1) * dy;
    });
  }
  double line(int a, int b) const {
    return edge_sum([&](double x, double y, double dx, double dy) {
      return ipow(x, a) * ipow(y, b) * std::hypot(dx, dy);
    });
  }
};

TEST(CutQuadrature, MonomialsExactOnCut2dCells) {
  const std::vector<std::array<double, 2>> v = {
      {0.23, 0.19}, {0.71, 0.26}, {0.83, 0.62}, {0.52, 0.81}, {0.18, 0.57}};
  const PolygonMoments pm{v};
  const auto body = polygon(v);
  const std::vector<core::Mesh> meshes = {
      core::make_rectangle(0, 0, 1, 1, 9, 11, CellType::quad4),
      core::make_rectangle(0, 0, 1, 1, 9, 11, CellType::quad4, 1.7, 0.6),
      core::make_rectangle(0, 0, 1, 1, 7, 10, CellType::tri3)};
  for (const auto& m : meshes) {
    CutMesh cm(m);
    cm.cut({{&body, false}});
    ASSERT_GT(cm.statistics().cut_cells, 10);
    const int deg = default_volume_degree(m.blocks[0].type);
    for (int a = 0; a <= deg; ++a)
      for (int b = 0; a + b <= deg; ++b) {
        const double exact = 1.0 / ((a + 1) * (b + 1)) - pm.area(a, b);
        const double got =
            fluid_integral(cm, [&](const double* x) { return ipow(x[0], a) * ipow(x[1], b); });
        EXPECT_NEAR(got, exact, 1e-13) << core::cell_name(m.blocks[0].type) << " x^" << a << " y^"
                                       << b << " (degree " << deg << ")";
      }
    // Boundary rule of degree 5: monomials up to 5 on the interface.
    for (int a = 0; a <= 5; ++a)
      for (int b = 0; a + b <= 5; ++b) {
        const double got = interface_integral(
            cm, [&](const double* x, const double*) { return ipow(x[0], a) * ipow(x[1], b); }, 5);
        EXPECT_NEAR(got, pm.line(a, b), 1e-13) << "interface x^" << a << " y^" << b;
      }
  }
}

// Monomial integrals over a closed tri3 surface's interior (divergence theorem with
// F = x^(a+1) y^b z^c / (a+1) e_x) and over the surface.
double body_moment(const core::InterfaceSurface& s, int a, int b, int c, bool surface) {
  const auto& rule = core::quadrature(core::Shape::triangle, a + b + c + 2);
  double wsum = 0;
  for (double w : rule.weights) wsum += w;
  double total = 0;
  for (int f = 0; f < s.num_faces(); ++f) {
    Eigen::Vector3d X[3];
    for (int k = 0; k < 3; ++k) X[k] = s.current.col(s.faces[3 * f + k]);
    const Eigen::Vector3d cr = (X[1] - X[0]).cross(X[2] - X[0]);  // 2 |T| n
    const double area = 0.5 * cr.norm();
    for (int q = 0; q < rule.size(); ++q) {
      const double* r = rule.point(q);
      const Eigen::Vector3d x = X[0] + r[0] * (X[1] - X[0]) + r[1] * (X[2] - X[0]);
      const double m = ipow(x[0], a) * ipow(x[1], b) * ipow(x[2], c);
      const double w = rule.weights[q] / wsum * area;
      total += surface ? w * m : w * m * x[0] / (a + 1) * cr[0] / cr.norm();
    }
  }
  return total;
}

TEST(CutQuadrature, MonomialsExactOnCut3dCells) {
  const std::vector<double> p = {0.21, 0.18, 0.23, 0.79, 0.31, 0.27,
                                 0.37, 0.83, 0.31, 0.43, 0.39, 0.81};
  const auto body = make_surface(CellType::tri3, p, {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2});
  core::StructuredParams tp;
  tp.n = {5, 5, 5};
  tp.type = CellType::hex8;
  std::vector<core::Mesh> meshes;
  meshes.push_back(core::make_box({0, 0, 0}, {1, 1, 1}, {5, 6, 5}, CellType::hex8));
  // Hexahedra with planar faces that are not parallelepipeds (the parent map is trilinear).
  meshes.push_back(core::make_structured_3d(tp, [](double u, double v, double w) {
    return std::array<double, 3>{u, v * (0.8 + 0.2 * u), w};
  }));
  meshes.push_back(core::make_box({0, 0, 0}, {1, 1, 1}, {4, 4, 5}, CellType::tet4));
  for (size_t k = 0; k < meshes.size(); ++k) {
    const auto& m = meshes[k];
    CutMesh cm(m);
    cm.cut({{&body, false}});
    ASSERT_GT(cm.statistics().cut_cells, 10);
    const double Vmesh = core::mesh_volume(m);
    const int deg = std::min(4, default_volume_degree(m.blocks[0].type));
    for (int a = 0; a <= deg; ++a)
      for (int b = 0; a + b <= deg; ++b)
        for (int c = 0; a + b + c <= deg; ++c) {
          // The tapered mesh's domain is 0 <= y <= 0.8 + 0.2 x (bilinear in the cells):
          // int x^a y^b z^c = 1/((b+1)(c+1)) int_0^1 x^a (0.8 + 0.2 x)^(b+1) dx.
          double outer = 1.0 / ((a + 1) * (b + 1) * (c + 1));
          if (k == 1) {
            std::vector<double> t, w;
            core::gauss_legendre(8, t, w);
            outer = 0;
            for (size_t q = 0; q < t.size(); ++q) {
              const double x = 0.5 * (t[q] + 1);
              outer += 0.5 * w[q] * ipow(x, a) * ipow(0.8 + 0.2 * x, b + 1);
            }
            outer /= (b + 1) * (c + 1);
          }
          const double exact = outer - body_moment(body, a, b, c, false);
          const double got = fluid_integral(
              cm, [&](const double* x) { return ipow(x[0], a) * ipow(x[1], b) * ipow(x[2], c); },
              deg);
          EXPECT_NEAR(got, exact, 1e-13) << "mesh " << k << " x^" << a << " y^" << b << " z^" << c;
        }
    EXPECT_NEAR(cm.fluid_volume(), Vmesh - enclosed_volume(body), 1e-13);
    for (int a = 0; a <= 3; ++a)
      for (int b = 0; a + b <= 3; ++b)
        for (int c = 0; a + b + c <= 3; ++c) {
          const double got = interface_integral(
              cm,
              [&](const double* x, const double*) {
                return ipow(x[0], a) * ipow(x[1], b) * ipow(x[2], c);
              },
              3);
          EXPECT_NEAR(got, body_moment(body, a, b, c, true), 1e-13)
              << "mesh " << k << " interface x^" << a << " y^" << b << " z^" << c;
        }
  }
}

}  // namespace
}  // namespace fsci::fluid::cut::test
