// Run-time dispatch to the compile-time shape functions, and tabulation at rule points.
#include "core/fem/ShapeFunctions.hpp"

#include <stdexcept>

namespace fsci::core {

namespace {

// Calls f.template operator()<T>() for the run-time type t: one switch, then static code.
template <class F>
void dispatch(CellType t, F&& f) {
  switch (t) {
    case CellType::point1:
      return f.template operator()<CellType::point1>();
    case CellType::line2:
      return f.template operator()<CellType::line2>();
    case CellType::line3:
      return f.template operator()<CellType::line3>();
    case CellType::tri3:
      return f.template operator()<CellType::tri3>();
    case CellType::tri6:
      return f.template operator()<CellType::tri6>();
    case CellType::quad4:
      return f.template operator()<CellType::quad4>();
    case CellType::quad8:
      return f.template operator()<CellType::quad8>();
    case CellType::quad9:
      return f.template operator()<CellType::quad9>();
    case CellType::tet4:
      return f.template operator()<CellType::tet4>();
    case CellType::tet10:
      return f.template operator()<CellType::tet10>();
    case CellType::hex8:
      return f.template operator()<CellType::hex8>();
    case CellType::hex20:
      return f.template operator()<CellType::hex20>();
    case CellType::hex27:
      return f.template operator()<CellType::hex27>();
  }
  throw std::invalid_argument("shape functions: unknown cell type");
}

template <CellType T>
void tabulate_points(Tabulation& tab, bool with_hessians) {
  using SF = ShapeFunctions<T>;
  constexpr int n = SF::num_nodes, d = SF::dim;
  const int nq = tab.num_points;
  tab.N.resize(static_cast<size_t>(nq) * n);
  tab.dN.resize(static_cast<size_t>(nq) * n * d);
  if (with_hessians) tab.d2N.resize(static_cast<size_t>(nq) * n * d * d);
  for (int q = 0; q < nq; ++q) {
    const double* xi = tab.xi.data() + static_cast<size_t>(q) * d;
    SF::values(xi, tab.N.data() + static_cast<size_t>(q) * n);
    SF::gradients(xi, tab.dN.data() + static_cast<size_t>(q) * n * d);
    if (with_hessians) SF::hessians(xi, tab.d2N.data() + static_cast<size_t>(q) * n * d * d);
  }
}

}  // namespace

void shape_values(CellType t, const double* xi, double* N) {
  dispatch(t, [&]<CellType T>() { ShapeFunctions<T>::values(xi, N); });
}
void shape_gradients(CellType t, const double* xi, double* dN) {
  dispatch(t, [&]<CellType T>() { ShapeFunctions<T>::gradients(xi, dN); });
}
void shape_hessians(CellType t, const double* xi, double* d2N) {
  dispatch(t, [&]<CellType T>() { ShapeFunctions<T>::hessians(xi, d2N); });
}

Tabulation tabulate(CellType t, const std::vector<double>& xi, const std::vector<double>& w,
                    bool with_hessians) {
  const int d = cell_dim(t);
  Tabulation tab;
  tab.type = t;
  tab.dim = d;
  tab.num_nodes = cell_num_nodes(t);
  tab.num_points = static_cast<int>(w.size());
  if (xi.size() != static_cast<size_t>(tab.num_points) * d)
    throw std::invalid_argument("tabulate: expected " + std::to_string(d) +
                                " coordinates per weight");
  tab.xi = xi;
  tab.weights = w;
  dispatch(t, [&]<CellType T>() { tabulate_points<T>(tab, with_hessians); });
  return tab;
}

Tabulation tabulate(CellType t, const QuadratureRule& rule, bool with_hessians) {
  if (rule.shape != cell_shape(t))
    throw std::invalid_argument("tabulate: the rule's shape does not match cell type " +
                                std::string(cell_name(t)));
  return tabulate(t, rule.points, rule.weights, with_hessians);
}

}  // namespace fsci::core
