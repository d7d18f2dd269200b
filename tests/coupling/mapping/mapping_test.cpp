// Interface mappings between independently meshed surfaces: matching nodes, nearest
// projection, RBF (Wendland C2). Linear fields are mapped exactly (projection: target nodes on
// the source surface; RBF: anywhere), forces conservatively (total force and moment to
// round-off), and the mapping error of a smooth field converges with the mesh size.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coupling/mapping/InterfaceMapping.hpp"

using namespace fsci::coupling;
using fsci::core::CellType;
using fsci::core::InterfaceSurface;

namespace {

constexpr double kPi = std::numbers::pi;

// A closed curve x(s), s in [0, 1), with n faces of type line2 or line3; `shift` moves the
// nodes along the curve (in units of a face) so two discretizations do not match.
template <class Curve>
InterfaceSurface curve_surface(Curve&& x, int n, CellType type, double shift = 0.0) {
  InterfaceSurface s;
  s.face_type = type;
  const int per = type == CellType::line3 ? 2 : 1;
  const int nn = n * per;
  s.reference.resize(3, nn);
  for (int k = 0; k < nn; ++k) {
    const Eigen::Vector2d p = x((k + shift * per) / static_cast<double>(nn));
    s.reference.col(k) << p[0], p[1], 0.0;
    s.nodes.push_back(k);
  }
  for (int e = 0; e < n; ++e) {
    s.faces.push_back(e * per);
    s.faces.push_back(((e + 1) * per) % nn);
    if (per == 2) s.faces.push_back(e * per + 1);  // line3: ends first, then the middle
  }
  s.current = s.reference;
  return s;
}

Eigen::Vector2d circle(double s) {
  return {0.2 + 0.05 * std::cos(2 * kPi * s), 0.2 + 0.05 * std::sin(2 * kPi * s)};
}

// The boundary of the rectangle [0, 2] x [0, 1], run at constant speed.
Eigen::Vector2d rectangle(double s) {
  const double L = 6.0 * s;
  if (L < 2) return {L, 0};
  if (L < 3) return {2, L - 2};
  if (L < 5) return {5 - L, 1};
  return {0, 6 - L};
}

// A flat plate z = 0.3 over [0, 1] x [0, 2] in 3D: quad4 or tri3 faces.
InterfaceSurface plate(int nx, int ny, CellType type) {
  InterfaceSurface s;
  s.face_type = type;
  s.reference.resize(3, (nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int k = j * (nx + 1) + i;
      s.reference.col(k) << i / static_cast<double>(nx), 2.0 * j / ny, 0.3;
      s.nodes.push_back(k);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      if (type == CellType::quad4) {
        s.faces.insert(s.faces.end(), {a, b, c, d});
      } else {
        s.faces.insert(s.faces.end(), {a, b, c});
        s.faces.insert(s.faces.end(), {a, c, d});
      }
    }
  s.current = s.reference;
  return s;
}

Eigen::Matrix3Xd linear_field(const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3d G;
  G << 1.0, -2.0, 0.5, 0.3, 4.0, -1.0, 2.0, 0.0, 1.5;
  return (G * x).colwise() + Eigen::Vector3d(0.7, -0.1, 2.0);
}

double max_error(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Total force and the total moment about the origin of nodal forces at positions x.
void totals(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& f, Eigen::Vector3d& F,
            Eigen::Vector3d& Mo) {
  F = f.rowwise().sum();
  Mo.setZero();
  for (Eigen::Index k = 0; k < x.cols(); ++k)
    Mo += Eigen::Vector3d(x.col(k)).cross(Eigen::Vector3d(f.col(k)));
}

Eigen::Matrix3Xd some_forces(int n, bool planar) {
  Eigen::Matrix3Xd f(3, n);
  for (int k = 0; k < n; ++k)
    f.col(k) << std::sin(1.3 * k + 0.2), std::cos(0.7 * k), planar ? 0.0 : 0.5 * std::sin(0.9 * k);
  return f;
}

MappingParams params(MappingKind k) {
  MappingParams p;
  p.kind = k;
  return p;
}

}  // namespace

TEST(Mapping, MatchingNodesIsAPermutation) {
  const InterfaceSurface s = curve_surface(circle, 16, CellType::line3);
  InterfaceSurface t = s;  // same nodes, reversed order
  t.reference = s.reference.rowwise().reverse();
  const InterfaceMapping m = build_mapping(params(MappingKind::matching), s, t);
  Eigen::Matrix3Xd out;
  m.consistent(linear_field(s.reference), out);
  EXPECT_EQ(max_error(out, linear_field(t.reference)), 0.0);
  EXPECT_EQ(m.matrix().nonZeros(), 32);
  // A target node off the source nodes has no partner.
  t.reference(0, 3) += 1e-3;
  try {
    build_mapping(params(MappingKind::matching), s, t);
    FAIL() << "expected MappingError";
  } catch (const MappingError& e) {
    EXPECT_NE(std::string(e.what()).find("interface node 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no partner"), std::string::npos) << e.what();
  }
}

// Target nodes on the source polygon, meshed differently: linear fields exactly, on line2
// and line3 faces; in 3D on a plate of quad4 faces seen from a tri3 mesh.
TEST(Mapping, ProjectionMapsLinearFieldsExactly) {
  for (CellType type : {CellType::line2, CellType::line3}) {
    const InterfaceSurface s = curve_surface(rectangle, 24, type);
    const InterfaceSurface t = curve_surface(rectangle, 37, CellType::line2, 0.31);
    const InterfaceMapping m = build_mapping(params(MappingKind::nearest_projection), s, t);
    Eigen::Matrix3Xd out;
    m.consistent(linear_field(s.reference), out);
    EXPECT_LT(max_error(out, linear_field(t.reference)), 1e-13) << cell_name(type);
  }
  const InterfaceSurface s = plate(4, 6, CellType::quad4), t = plate(7, 5, CellType::tri3);
  const InterfaceMapping m = build_mapping(params(MappingKind::nearest_projection), s, t);
  Eigen::Matrix3Xd out;
  m.consistent(linear_field(s.reference), out);
  EXPECT_LT(max_error(out, linear_field(t.reference)), 1e-13);
  // A node away from the surface has no partner.
  InterfaceSurface far = t;
  far.reference(2, 5) += 0.5;
  EXPECT_THROW(build_mapping(params(MappingKind::nearest_projection), s, far), MappingError);
}

// RBF with the linear polynomial: linear fields exactly, at target nodes anywhere (a circle
// meshed with 19 straight faces onto one with 32 quadratic faces; a flat plate in 3D, where
// the polynomial has to drop the normal direction).
TEST(Mapping, RbfMapsLinearFieldsExactly) {
  const InterfaceSurface s = curve_surface(circle, 19, CellType::line2);
  const InterfaceSurface t = curve_surface(circle, 32, CellType::line3, 0.4);
  const InterfaceMapping m = build_mapping(params(MappingKind::rbf), s, t);
  Eigen::Matrix3Xd out;
  m.consistent(linear_field(s.reference), out);
  EXPECT_LT(max_error(out, linear_field(t.reference)), 1e-11);
  const InterfaceSurface ps = plate(5, 6, CellType::quad4), pt = plate(7, 9, CellType::tri3);
  const InterfaceMapping mp = build_mapping(params(MappingKind::rbf), ps, pt);
  mp.consistent(linear_field(ps.reference), out);
  EXPECT_LT(max_error(out, linear_field(pt.reference)), 1e-11);
  // A straight line in 2D (the flag's top): the polynomial keeps only the line's direction.
  const MappingParams p = params(MappingKind::rbf);
  // The bottom edge y = 0, 0 <= x <= 2, as its own surfaces with 21 and 13 nodes.
  auto segment = [](int n, double shift) {
    InterfaceSurface s;
    s.face_type = CellType::line2;
    s.reference.resize(3, n + 1);
    for (int k = 0; k <= n; ++k) {
      s.reference.col(k) << 2.0 * std::min(1.0, (k + (k > 0 && k < n ? shift : 0.0)) / n), 0, 0;
      s.nodes.push_back(k);
    }
    for (int e = 0; e < n; ++e) s.faces.insert(s.faces.end(), {e, e + 1});
    return s;
  };
  const InterfaceSurface a = segment(20, 0.0), b = segment(12, 0.37);
  const InterfaceMapping ml = build_mapping(p, a, b);
  ml.consistent(linear_field(a.reference), out);
  EXPECT_LT(max_error(out, linear_field(b.reference)), 1e-11);
}

// Forces go back with M^T: the total force and moment on the source equal those on the target
// (positions: the target's own nodes) to round-off, for every kind.
TEST(Mapping, ConservativeForcesPreserveForceAndMoment) {
  struct Case {
    MappingKind kind;
    InterfaceSurface s, t;
    bool planar;
  };
  std::vector<Case> cases;
  cases.push_back({MappingKind::nearest_projection, curve_surface(rectangle, 24, CellType::line3),
                   curve_surface(rectangle, 41, CellType::line2, 0.23), true});
  cases.push_back({MappingKind::rbf, curve_surface(circle, 23, CellType::line2),
                   curve_surface(circle, 40, CellType::line3, 0.37), true});
  cases.push_back({MappingKind::nearest_projection, plate(4, 5, CellType::quad4),
                   plate(6, 7, CellType::tri3), false});
  cases.push_back(
      {MappingKind::rbf, plate(4, 5, CellType::quad4), plate(6, 7, CellType::tri3), false});
  const InterfaceSurface c = curve_surface(circle, 16, CellType::line3);
  cases.push_back({MappingKind::matching, c, c, true});
  for (const auto& cs : cases) {
    const InterfaceMapping m = build_mapping(params(cs.kind), cs.s, cs.t);
    const Eigen::Matrix3Xd ft = some_forces(cs.t.num_nodes(), cs.planar);
    Eigen::Matrix3Xd fs;
    m.conservative(ft, fs);
    Eigen::Vector3d Ft, Mt, Fs, Ms;
    totals(cs.t.reference, ft, Ft, Mt);
    totals(cs.s.reference, fs, Fs, Ms);
    const double scale = ft.cwiseAbs().sum();
    EXPECT_LT((Fs - Ft).norm(), 1e-12 * scale) << mapping_word(cs.kind);
    EXPECT_LT((Ms - Mt).norm(), 1e-12 * scale) << mapping_word(cs.kind);
    // And the interface work matches: f_s . d_s = f_t . (M d_s).
    const Eigen::Matrix3Xd ds = linear_field(cs.s.reference);
    Eigen::Matrix3Xd dt;
    m.consistent(ds, dt);
    EXPECT_NEAR((fs.array() * ds.array()).sum(), (ft.array() * dt.array()).sum(),
                1e-12 * scale * ds.cwiseAbs().maxCoeff());
  }
}

// A smooth field on the circle, mapped between non-matching discretizations that both refine:
// projection on line2 faces converges like h^2, on line3 faces like h^3 (the faces' own
// interpolation order); RBF with a fixed support converges too.
TEST(Mapping, ErrorConvergesWithMeshSize) {
  auto field = [](const Eigen::Matrix3Xd& x) {
    Eigen::Matrix3Xd f(3, x.cols());
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      const double a = std::atan2(x(1, k) - 0.2, x(0, k) - 0.2);
      f.col(k) << std::sin(3 * a), std::cos(2 * a) + 0.5 * std::sin(a), 0.0;
    }
    return f;
  };
  auto errors = [&](MappingKind kind, CellType type) {
    std::vector<double> e;
    for (int n : {16, 32, 64, 128}) {
      const InterfaceSurface s = curve_surface(circle, n, type);
      const InterfaceSurface t = curve_surface(circle, n * 3 / 2 + 1, CellType::line2, 0.29);
      MappingParams p = params(kind);
      p.support_radius = 0.05;  // fixed, for the RBF
      const InterfaceMapping m = build_mapping(p, s, t);
      Eigen::Matrix3Xd out;
      m.consistent(field(s.reference), out);
      e.push_back(max_error(out, field(t.reference)));
    }
    return e;
  };
  auto rate = [](const std::vector<double>& e) { return std::log2(e[e.size() - 2] / e.back()); };
  const auto p1 = errors(MappingKind::nearest_projection, CellType::line2);
  const auto p2 = errors(MappingKind::nearest_projection, CellType::line3);
  const auto r = errors(MappingKind::rbf, CellType::line2);
  EXPECT_NEAR(rate(p1), 2.0, 0.25);
  EXPECT_GT(rate(p2), 2.7);
  for (size_t i = 1; i < r.size(); ++i) EXPECT_LT(r[i], r[i - 1] / 3) << i;
}
