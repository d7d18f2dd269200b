#include "fluid/xfem/EmbeddedBody.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace fsci::fluid::xfem {

namespace {

core::InterfaceSurface surface_from(core::CellType type, const std::vector<double>& pts,
                                    const std::vector<int>& faces) {
  core::InterfaceSurface s;
  s.face_type = type;
  const int n = static_cast<int>(pts.size() / 3);
  s.nodes.resize(n);
  s.reference.resize(3, n);
  for (int k = 0; k < n; ++k) {
    s.nodes[k] = k;
    for (int i = 0; i < 3; ++i) s.reference(i, k) = pts[3 * k + i];
  }
  s.current = s.reference;
  s.faces = faces;
  return s;
}

core::InterfaceSurface circle(const std::array<double, 3>& c, double r, int n) {
  std::vector<double> pts;
  std::vector<int> faces;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    pts.insert(pts.end(), {c[0] + r * std::cos(t), c[1] + r * std::sin(t), 0.0});
    faces.insert(faces.end(), {k, (k + 1) % n});
  }
  return surface_from(core::CellType::line2, pts, faces);
}

core::InterfaceSurface polygon(std::vector<std::array<double, 2>> v) {
  double area = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    const auto& a = v[k];
    const auto& b = v[(k + 1) % v.size()];
    area += a[0] * b[1] - a[1] * b[0];
  }
  if (area < 0) std::reverse(v.begin(), v.end());  // counter-clockwise: right-hand normal out
  std::vector<double> pts;
  std::vector<int> faces;
  const int n = static_cast<int>(v.size());
  for (int k = 0; k < n; ++k) {
    pts.insert(pts.end(), {v[k][0], v[k][1], 0.0});
    faces.insert(faces.end(), {k, (k + 1) % n});
  }
  return surface_from(core::CellType::line2, pts, faces);
}

core::InterfaceSurface icosphere(const std::array<double, 3>& c, double r, int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto norm = [](std::array<double, 3> p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& x : p) x /= l;
    return p;
  };
  for (auto& p : v) p = norm(p);
  for (int l = 0; l < levels; ++l) {
    std::vector<std::array<int, 3>> g;
    std::map<std::pair<int, int>, int> mids;
    auto mid = [&](int a, int b) {
      const std::pair<int, int> key = std::minmax(a, b);
      auto it = mids.find(key);
      if (it != mids.end()) return it->second;
      std::array<double, 3> m;
      for (int i = 0; i < 3; ++i) m[i] = 0.5 * (v[a][i] + v[b][i]);
      v.push_back(norm(m));
      return mids[key] = static_cast<int>(v.size()) - 1;
    };
    for (const auto& tri : f) {
      const int ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      g.push_back({tri[0], ab, ca});
      g.push_back({tri[1], bc, ab});
      g.push_back({tri[2], ca, bc});
      g.push_back({ab, bc, ca});
    }
    f = std::move(g);
  }
  std::vector<double> pts;
  std::vector<int> faces;
  for (const auto& p : v)
    for (int i = 0; i < 3; ++i) pts.push_back(c[i] + r * p[i]);
  for (const auto& tri : f) faces.insert(faces.end(), tri.begin(), tri.end());
  return surface_from(core::CellType::tri3, pts, faces);
}

}  // namespace

EmbeddedInterface make_body(const EmbeddedBodyConfig& cfg, int /*dim*/) {
  EmbeddedInterface e;
  e.name = cfg.name;
  switch (cfg.shape) {
    case BodyShape::circle:
      e.surface = circle(cfg.center, cfg.radius, cfg.resolution);
      break;
    case BodyShape::polygon:
      e.surface = polygon(cfg.points);
      break;
    case BodyShape::sphere:
      e.surface = icosphere(cfg.center, cfg.radius, cfg.resolution);
      break;
  }
  e.velocity = Eigen::Matrix3Xd::Zero(3, e.surface.num_nodes());
  return e;
}

void move_body(const EmbeddedBodyConfig& cfg, double t0, double t, EmbeddedInterface& body) {
  // Displacement: composite Simpson rule of the velocity over [t0, t].
  const int dim = static_cast<int>(cfg.velocity.size());
  double d[3] = {0, 0, 0}, v[3] = {0, 0, 0};
  const double x0[3] = {0, 0, 0};
  if (t != t0) {
    const int n = 64;
    const double h = (t - t0) / n;
    for (int k = 0; k <= n; ++k) {
      const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
      for (int i = 0; i < dim; ++i) d[i] += w * cfg.velocity[i](x0, t0 + k * h) * h / 3;
    }
  }
  for (int i = 0; i < dim; ++i) v[i] = cfg.velocity[i](x0, t);
  for (int k = 0; k < body.surface.num_nodes(); ++k) {
    for (int i = 0; i < 3; ++i) {
      body.surface.current(i, k) = body.surface.reference(i, k) + d[i];
      body.velocity(i, k) = v[i];
    }
    if (!cfg.surface_velocity.empty()) {
      const double x[3] = {body.surface.current(0, k), body.surface.current(1, k),
                           body.surface.current(2, k)};
      for (int i = 0; i < dim; ++i) body.velocity(i, k) = cfg.surface_velocity[i](x, t);
    }
  }
}

}  // namespace fsci::fluid::xfem
