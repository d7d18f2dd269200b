// The one place that maps a mapping kind to its construction, and what the kinds share.
#include "coupling/mapping/InterfaceMapping.hpp"

#include <limits>

#include "core/util/WordTable.hpp"

namespace fsci::coupling {

namespace {

constexpr std::pair<MappingKind, const char*> kWords[] = {
    {MappingKind::matching, "matching"},
    {MappingKind::nearest_projection, "nearest-projection"},
    {MappingKind::rbf, "rbf"}};

// Visits the distances between consecutive vertices of every face (a line's two ends).
template <class F>
void for_each_edge(const core::InterfaceSurface& s, F&& f) {
  const int nn = core::cell_num_nodes(s.face_type);
  const int nv = core::cell_num_vertices(s.face_type);
  for (int e = 0; e < s.num_faces(); ++e) {
    const int* face = s.faces.data() + static_cast<size_t>(e) * nn;
    if (nv == 2) {
      f((s.reference.col(face[1]) - s.reference.col(face[0])).norm());
      continue;
    }
    for (int a = 0; a < nv; ++a)
      f((s.reference.col(face[(a + 1) % nv]) - s.reference.col(face[a])).norm());
  }
}

}  // namespace

double longest_face_edge(const core::InterfaceSurface& s) {
  double h = 0;
  for_each_edge(s, [&](double l) { h = std::max(h, l); });
  return h;
}

double shortest_face_edge(const core::InterfaceSurface& s) {
  double h = std::numeric_limits<double>::infinity();
  for_each_edge(s, [&](double l) { h = std::min(h, l); });
  return h;
}

InterfaceMapping build_mapping(const MappingParams& p, const core::InterfaceSurface& source,
                               const core::InterfaceSurface& target) {
  if (source.num_nodes() == 0) throw MappingError("the source interface has no nodes");
  switch (p.kind) {
    case MappingKind::matching:
      return InterfaceMapping(
          matching_nodes_matrix(source, target, p.tolerance < 0 ? 1e-6 : p.tolerance));
    case MappingKind::nearest_projection:
      return InterfaceMapping(
          nearest_projection_matrix(source, target, p.tolerance < 0 ? 0.1 : p.tolerance));
    case MappingKind::rbf:
      return InterfaceMapping(rbf_matrix(source, target, p.support_radius));
  }
  throw MappingError("unknown mapping kind");
}

const char* mapping_word(MappingKind kind) {
  return core::word_of(kWords, kind);
}

bool mapping_from_word(const std::string& word, MappingKind& out) {
  return core::kind_of(kWords, word, out);
}

}  // namespace fsci::coupling
