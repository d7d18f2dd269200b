// Gmsh MSH 4.1 reader (see MshReader.hpp). Format reference: Gmsh 4 reference manual,
// section "MSH file format" (version 4.1).
//
// The whole file is read into memory and parsed in one pass. ASCII and binary files share the
// section structure; in binary files the section headers and $PhysicalNames are text and the
// other sections' bodies are raw little-endian int (4 bytes), size_t (8) and double (8).
//
// Decisions beyond the header's contract:
//   - Sections other than $MeshFormat, $PhysicalNames, $Entities, $Nodes and $Elements
//     ($Periodic, $NodeData, $Comments, ...) are skipped.
//   - $Nodes must precede $Elements (Gmsh always writes them so), which lets each element's
//     node tags be checked where they are read, with their line.
//   - A physical group of mixed element types becomes one block per type: the type met first
//     keeps the group's name, the others are named "<group>_<type>" ("fluid_quad9").
//   - Unnamed groups are named "block<tag>", "faces<tag>" and "nodes<tag>".
//   - Groups of dimension <= mesh dimension - 2 (points, and curves of a 3D mesh) become node
//     sets holding their elements' nodes.
//   - A volume element must belong to exactly one physical group of full dimension.
//   - Nodes used by no kept element are dropped (they would be unconstrained unknowns); the
//     remaining nodes are numbered 0..n-1 in increasing Gmsh tag order.
//   - Face sets get parents: every face is matched (by its vertices) to a face of a volume cell;
//     when all faces of a set match, the set records block, cell and local face, and each face's
//     connectivity is rewritten as that cell face (cell_face_nodes), so its normal points out of
//     the parent cell. A face between two cells takes the first cell (in block order) as parent.
#include "core/io/MshReader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "core/config/InputError.hpp"

namespace fsci::core {

namespace {

struct RawBlock {
  int dim = 0, entity = 0;
  CellType type = CellType::point1;
  std::vector<int> conn;  // node indices in reading order
  size_t where = 0;       // offset of the block header, for messages
};

// A physical group's elements, split by cell type in order of first appearance.
struct Group {
  std::string name;
  std::vector<std::pair<CellType, std::vector<int>>> parts;
  void append(CellType t, const std::vector<int>& conn) {
    for (auto& [type, c] : parts)
      if (type == t) {
        c.insert(c.end(), conn.begin(), conn.end());
        return;
      }
    parts.emplace_back(t, conn);
  }
};

std::string supported_types() {
  std::string s;
  for (CellType t : all_cell_types) {
    if (!s.empty()) s += ", ";
    s += std::to_string(gmsh_element_type(t)) + " (" + std::string(cell_name(t)) + ")";
  }
  return s;
}

class MshParser {
 public:
  MshParser(std::string path, std::string text) : path_(std::move(path)), buf_(std::move(text)) {}

  Mesh parse() {
    bool first = true;
    skip_ws();
    while (!eof()) {
      const size_t at = pos_;
      const std::string_view tok = token();
      if (tok.empty() || tok[0] != '$')
        fail(at, first ? "not a Gmsh mesh file: expected '$MeshFormat', got '" + show(tok) + "'"
                       : "expected a section header such as $Nodes, got '" + show(tok) + "'");
      const std::string name(tok.substr(1));
      if (first && name != "MeshFormat")
        fail(at, "not a Gmsh mesh file: expected '$MeshFormat' first, got '$" + name + "'");
      first = false;
      // The header line ends here; in binary files the section's raw bytes start right after.
      skip_blanks();
      if (!eof() && buf_[pos_] == '\n') ++pos_;
      section_ = name;
      section_at_ = at;
      if (name == "MeshFormat") {
        parse_format();
      } else if (name == "PhysicalNames") {
        parse_physical_names();
      } else if (name == "Entities") {
        parse_entities();
      } else if (name == "Nodes") {
        parse_nodes();
      } else if (name == "Elements") {
        parse_elements();
      } else {
        skip_section(name);
        section_.clear();
        skip_ws();
        continue;
      }
      expect_end(name);
      section_.clear();
      skip_ws();
    }
    if (first) fail(0, "empty file (expected a Gmsh MSH 4.1 mesh)");
    if (!have_nodes_) fail(pos_, "no $Nodes section");
    if (!have_elements_) fail(pos_, "no $Elements section");
    return build();
  }

 private:
  std::string path_;
  std::string buf_;
  size_t pos_ = 0;
  bool binary_ = false;
  std::string section_;
  size_t section_at_ = 0;

  std::map<std::pair<int, int>, std::string> phys_names_;        // (dim, tag) -> name
  std::map<std::pair<int, int>, std::vector<int>> entity_phys_;  // (dim, entity) -> tags
  bool have_nodes_ = false, have_elements_ = false;
  std::vector<uint64_t> node_tags_;
  std::vector<double> node_xyz_;
  std::vector<int> dense_index_;  // tag -> reading index (-1: absent), when tags are compact
  std::unordered_map<uint64_t, int> sparse_index_;
  bool dense_ = true;
  std::vector<RawBlock> blocks_;

  static std::string show(std::string_view tok) {
    if (tok.empty()) return "end of file";
    std::string s(tok.substr(0, 40));
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    return s;
  }

  [[noreturn]] void fail(size_t at, const std::string& msg) const {
    const std::string in = section_.empty() ? "" : "in $" + section_ + ": ";
    if (binary_)
      throw InputError({path_, 0, 0}, "at byte offset " + std::to_string(at) + ": " + in + msg);
    at = std::min(at, buf_.size());
    int line = 1;
    size_t line_start = 0;
    for (size_t i = 0; i < at; ++i)
      if (buf_[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    throw InputError({path_, line, static_cast<int>(at - line_start) + 1}, in + msg);
  }
  [[noreturn]] void fail_mesh(const std::string& msg) const {
    throw InputError({path_, 0, 0}, msg);
  }

  bool eof() const { return pos_ >= buf_.size(); }
  static bool is_ws(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f'; }
  void skip_ws() {
    while (pos_ < buf_.size() && is_ws(buf_[pos_])) ++pos_;
  }
  // Position of the next item, for messages. Never skips bytes of binary data (0x09, 0x0a,
  // 0x20 are ordinary byte values there).
  size_t mark(bool cross_lines) {
    if (!binary_) cross_lines ? skip_ws() : skip_blanks();
    return pos_;
  }
  void skip_blanks() {
    while (pos_ < buf_.size() && (buf_[pos_] == ' ' || buf_[pos_] == '\t' || buf_[pos_] == '\r'))
      ++pos_;
  }
  std::string_view token() {
    skip_ws();
    const size_t start = pos_;
    while (pos_ < buf_.size() && !is_ws(buf_[pos_])) ++pos_;
    return std::string_view(buf_).substr(start, pos_ - start);
  }
  // The next ASCII token; with same_line, it must be on the current line.
  std::string_view ascii_token(const std::string& what, bool same_line) {
    if (same_line) {
      skip_blanks();
      if (eof() || buf_[pos_] == '\n') fail(pos_, "the line ends before " + what);
    }
    skip_ws();
    if (eof()) fail(pos_, "unexpected end of file while reading " + what + " (truncated file?)");
    return token();
  }
  template <class T>
  T ascii_int(const std::string& what, bool same_line = false) {
    const std::string_view tok = ascii_token(what, same_line);
    const size_t at = pos_ - tok.size();
    long long v = 0;
    const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec != std::errc() || p != tok.data() + tok.size())
      fail(at, "expected " + what + " (an integer), got '" + show(tok) + "'");
    bool in_range = v >= 0;
    if constexpr (std::is_signed_v<T>)
      in_range = v >= static_cast<long long>(std::numeric_limits<T>::min()) &&
                 v <= static_cast<long long>(std::numeric_limits<T>::max());
    if (!in_range) fail(at, what + " " + std::string(tok) + " is out of range");
    return static_cast<T>(v);
  }
  double ascii_double(const std::string& what, bool same_line = false) {
    std::string_view tok = ascii_token(what, same_line);
    const size_t at = pos_ - tok.size();
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
    double v = 0;
    const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec != std::errc() || p != tok.data() + tok.size() || !std::isfinite(v))
      fail(at, "expected " + what + " (a number), got '" + show(tok) + "'");
    return v;
  }
  void expect_eol(const std::string& what) {
    skip_blanks();
    if (!eof() && buf_[pos_] != '\n')
      fail(pos_, "unexpected '" + show(token()) + "' after " + what);
  }
  template <class T>
  T bin(const std::string& what) {
    if (buf_.size() - std::min(pos_, buf_.size()) < sizeof(T))
      fail(pos_, "unexpected end of file while reading " + what + " (truncated file?)");
    T v;
    std::memcpy(&v, buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  int read_int(const std::string& what, bool same_line = false) {
    return binary_ ? bin<int32_t>(what) : ascii_int<int>(what, same_line);
  }
  uint64_t read_size(const std::string& what, bool same_line = false) {
    return binary_ ? bin<uint64_t>(what) : ascii_int<uint64_t>(what, same_line);
  }
  double read_double(const std::string& what, bool same_line = false) {
    if (!binary_) return ascii_double(what, same_line);
    const size_t at = pos_;
    const double v = bin<double>(what);
    if (!std::isfinite(v)) fail(at, what + " is not a finite number");
    return v;
  }
  // Rejects counts the rest of the file cannot hold before anything is allocated for them.
  void check_count(uint64_t n, size_t min_bytes_each, const std::string& what, size_t at) {
    const size_t rest = buf_.size() - std::min(pos_, buf_.size());
    if (n > rest / std::max<size_t>(min_bytes_each, 1))
      fail(at, what + " = " + std::to_string(n) +
                   " is more than the rest of the file can hold (truncated or damaged file)");
  }

  void expect_end(const std::string& name) {
    const std::string end = "$End" + name;
    skip_ws();
    const size_t at = pos_;
    const std::string_view tok = token();
    if (tok.empty()) fail(at, "unexpected end of file: missing " + end + " (truncated file?)");
    if (tok != end) fail(at, "expected " + end + ", got '" + show(tok) + "'");
  }

  void skip_section(const std::string& name) {
    const std::string end = "$End" + name;
    const size_t f = buf_.find(end, pos_);
    if (f == std::string::npos) fail(section_at_, "section $" + name + " is not closed by " + end);
    pos_ = f + end.size();
  }

  void parse_format() {
    const size_t at_version = mark(true);
    const std::string_view version = ascii_token("the format version", false);
    if (version != "4.1")
      fail(at_version, "unsupported MSH format version " + show(version) +
                           ": fsci reads version 4.1 (in Gmsh set Mesh.MshFileVersion = 4.1, or "
                           "run 'gmsh mesh.geo -2 -format msh41')");
    const size_t at_type = mark(false);
    const int file_type = ascii_int<int>("the file type (0 ASCII, 1 binary)", true);
    if (file_type != 0 && file_type != 1)
      fail(at_type, "file type " + std::to_string(file_type) + " (expected 0 ASCII or 1 binary)");
    const size_t at_size = mark(false);
    const int data_size = ascii_int<int>("the data size", true);
    if (data_size != 8)
      fail(at_size,
           "data size " + std::to_string(data_size) + " (fsci reads files with 8-byte size_t)");
    if (file_type == 1) {
      skip_blanks();
      if (eof() || buf_[pos_] != '\n') fail(pos_, "expected a line break before the binary marker");
      ++pos_;
      binary_ = true;
      const size_t at = pos_;
      const int32_t one = bin<int32_t>("the binary endianness marker");
      if (one != 1)
        fail(at,
             "the binary endianness marker is not 1: the file is big-endian or damaged "
             "(fsci reads little-endian binary files)");
    } else {
      expect_eol("the data size");
    }
  }

  void parse_physical_names() {
    // Always ASCII, also in binary files.
    const bool was_binary = binary_;
    binary_ = false;
    const int n = ascii_int<int>("the number of physical names");
    for (int i = 0; i < n; ++i) {
      const int dim = ascii_int<int>("a physical group dimension");
      const int tag = ascii_int<int>("a physical group tag", true);
      skip_blanks();
      std::string name;
      if (!eof() && buf_[pos_] == '"') {
        const size_t close = buf_.find('"', pos_ + 1);
        const size_t nl = buf_.find('\n', pos_ + 1);
        if (close == std::string::npos || (nl != std::string::npos && nl < close))
          fail(pos_, "unterminated quoted physical name");
        name = buf_.substr(pos_ + 1, close - pos_ - 1);
        pos_ = close + 1;
      } else {
        name = std::string(ascii_token("a physical name", true));
      }
      phys_names_[{dim, tag}] = name;
    }
    binary_ = was_binary;
  }

  void parse_entities() {
    uint64_t count[4];
    for (int d = 0; d < 4; ++d) {
      const size_t at = pos_;
      count[d] = read_size("the number of entities of dimension " + std::to_string(d), d > 0);
      check_count(count[d], binary_ ? 12 : 2, "the number of entities", at);
    }
    for (int d = 0; d < 4; ++d) {
      for (uint64_t e = 0; e < count[d]; ++e) {
        const int tag = read_int("an entity tag");
        const int ncoords = d == 0 ? 3 : 6;
        for (int k = 0; k < ncoords; ++k) read_double("an entity bounding box coordinate", true);
        size_t at = pos_;
        const uint64_t nphys = read_size("the number of physical tags", true);
        check_count(nphys, binary_ ? 4 : 2, "the number of physical tags", at);
        std::vector<int>& phys = entity_phys_[{d, tag}];
        for (uint64_t k = 0; k < nphys; ++k) {
          const int p = read_int("a physical tag", true);
          if (std::find(phys.begin(), phys.end(), p) == phys.end()) phys.push_back(p);
        }
        if (d > 0) {
          at = pos_;
          const uint64_t nb = read_size("the number of bounding entities", true);
          check_count(nb, binary_ ? 4 : 2, "the number of bounding entities", at);
          for (uint64_t k = 0; k < nb; ++k) read_int("a bounding entity tag", true);
        }
        if (!binary_) expect_eol("an entity");
      }
    }
  }

  void parse_nodes() {
    size_t at = pos_;
    const uint64_t nblocks = read_size("the number of node blocks");
    check_count(nblocks, binary_ ? 20 : 8, "the number of node blocks", at);
    at = pos_;
    const uint64_t nnodes = read_size("the number of nodes", true);
    check_count(nnodes, binary_ ? 32 : 6, "the number of nodes", at);
    read_size("the minimum node tag", true);
    read_size("the maximum node tag", true);
    node_tags_.reserve(nnodes);
    node_xyz_.reserve(3 * nnodes);
    for (uint64_t b = 0; b < nblocks; ++b) {
      const int edim = read_int("a node block's entity dimension");
      read_int("a node block's entity tag", true);
      const int parametric = read_int("a node block's parametric flag", true);
      at = pos_;
      const uint64_t n = read_size("a node block's number of nodes", true);
      check_count(n, binary_ ? 32 : 6, "the number of nodes in a block", at);
      const int extra = parametric ? std::clamp(edim, 0, 3) : 0;
      for (uint64_t i = 0; i < n; ++i) node_tags_.push_back(read_size("a node tag"));
      for (uint64_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) node_xyz_.push_back(read_double("a node coordinate", k > 0));
        for (int k = 0; k < extra; ++k) read_double("a parametric node coordinate", true);
        if (!binary_) expect_eol("a node's coordinates");
      }
    }
    if (node_tags_.size() != nnodes)
      fail(section_at_, "the header announces " + std::to_string(nnodes) +
                            " nodes but the blocks hold " + std::to_string(node_tags_.size()));
    build_index();
    have_nodes_ = true;
  }

  void build_index() {
    uint64_t max_tag = 0;
    for (uint64_t t : node_tags_) max_tag = std::max(max_tag, t);
    dense_ = max_tag < (1ull << 31) && max_tag <= 4 * node_tags_.size() + 1024;
    if (dense_) dense_index_.assign(max_tag + 1, -1);
    for (size_t i = 0; i < node_tags_.size(); ++i) {
      const uint64_t t = node_tags_[i];
      const bool fresh =
          dense_ ? dense_index_[t] < 0 : sparse_index_.emplace(t, static_cast<int>(i)).second;
      if (!fresh) fail(section_at_, "node tag " + std::to_string(t) + " appears twice");
      if (dense_) dense_index_[t] = static_cast<int>(i);
    }
  }

  int find_node(uint64_t tag) const {
    if (dense_) return tag < dense_index_.size() ? dense_index_[tag] : -1;
    auto it = sparse_index_.find(tag);
    return it == sparse_index_.end() ? -1 : it->second;
  }

  void parse_elements() {
    if (!have_nodes_) fail(section_at_, "$Elements comes before $Nodes");
    size_t at = pos_;
    const uint64_t nblocks = read_size("the number of element blocks");
    check_count(nblocks, binary_ ? 20 : 8, "the number of element blocks", at);
    at = pos_;
    const uint64_t nelems = read_size("the number of elements", true);
    check_count(nelems, binary_ ? 16 : 4, "the number of elements", at);
    read_size("the minimum element tag", true);
    read_size("the maximum element tag", true);
    uint64_t total = 0;
    for (uint64_t b = 0; b < nblocks; ++b) {
      RawBlock blk;
      blk.where = mark(true);
      blk.dim = read_int("an element block's entity dimension");
      blk.entity = read_int("an element block's entity tag", true);
      const size_t at_type = mark(false);
      const int gtype = read_int("an element block's element type", true);
      at = pos_;
      const uint64_t n = read_size("an element block's number of elements", true);
      if (!cell_type_from_gmsh(gtype, blk.type))
        fail(at_type, "element type " + std::to_string(gtype) +
                          " is not supported; supported Gmsh element types: " + supported_types());
      if (cell_dim(blk.type) != blk.dim)
        fail(blk.where, "elements of type " + std::string(cell_name(blk.type)) +
                            " in an entity of dimension " + std::to_string(blk.dim));
      const int nn = cell_num_nodes(blk.type);
      check_count(n, binary_ ? 8 * (1 + nn) : 2 * (1 + nn), "the number of elements in a block",
                  at);
      blk.conn.reserve(n * nn);
      const std::string type_name(cell_name(blk.type));
      for (uint64_t e = 0; e < n; ++e) {
        const uint64_t etag = read_size("an element tag");
        for (int k = 0; k < nn; ++k) {
          const size_t at_node = mark(false);
          const uint64_t tag =
              read_size("node " + std::to_string(k + 1) + " of " + std::to_string(nn) +
                            " of element " + std::to_string(etag) + " (" + type_name + ")",
                        true);
          const int idx = find_node(tag);
          if (idx < 0)
            fail(at_node, "element " + std::to_string(etag) + " references node " +
                              std::to_string(tag) + ", which is not in $Nodes");
          blk.conn.push_back(idx);
        }
        if (!binary_)
          expect_eol("the " + std::to_string(nn) + " nodes of element " + std::to_string(etag) +
                     " (" + type_name + ")");
      }
      total += n;
      blocks_.push_back(std::move(blk));
    }
    if (total != nelems)
      fail(section_at_, "the header announces " + std::to_string(nelems) +
                            " elements but the blocks hold " + std::to_string(total));
    have_elements_ = true;
  }

  std::string group_name(int dim, int tag, const char* prefix) const {
    auto it = phys_names_.find({dim, tag});
    if (it != phys_names_.end() && !it->second.empty()) return it->second;
    return prefix + std::to_string(tag);
  }

  Mesh build();
  void assign_parents(Mesh& mesh) const;
};

Mesh MshParser::build() {
  int dim = 0;
  for (const auto& b : blocks_) dim = std::max(dim, b.dim);
  if (dim < 2)
    fail_mesh("the mesh has no 2D or 3D elements (highest element dimension " +
              std::to_string(dim) + ")");

  static const std::vector<int> kNone;
  auto phys_of = [&](const RawBlock& b) -> const std::vector<int>& {
    auto it = entity_phys_.find({b.dim, b.entity});
    return it == entity_phys_.end() ? kNone : it->second;
  };
  std::map<int, Group> volumes, faces;
  std::map<int, std::set<int>> points;  // physical tag -> node indices
  std::map<int, int> point_dims;
  Group unassigned;
  unassigned.name = "default";
  for (const auto& b : blocks_) {
    const std::vector<int>& phys = phys_of(b);
    if (b.dim == dim) {
      if (phys.empty()) {
        unassigned.append(b.type, b.conn);
      } else if (phys.size() > 1) {
        std::string list;
        for (int p : phys) list += (list.empty() ? "'" : ", '") + group_name(dim, p, "block") + "'";
        fail(b.where, "the elements of entity " + std::to_string(b.entity) + " (dimension " +
                          std::to_string(dim) + ") belong to several physical groups (" + list +
                          "); a volume element must belong to exactly one block");
      } else {
        Group& g = volumes[phys[0]];
        g.name = group_name(dim, phys[0], "block");
        g.append(b.type, b.conn);
      }
    } else if (b.dim == dim - 1) {
      for (int p : phys) {
        Group& g = faces[p];
        g.name = group_name(dim - 1, p, "faces");
        g.append(b.type, b.conn);
      }
    } else {
      for (int p : phys) {
        points[p].insert(b.conn.begin(), b.conn.end());
        point_dims[p] = b.dim;
      }
    }
  }

  Mesh mesh;
  mesh.dim = dim;
  // One CellBlock per cell type of a group; `add` stores it and refuses duplicate names.
  auto split = [&](const Group& g, const char* what, auto&& add) {
    for (size_t i = 0; i < g.parts.size(); ++i) {
      CellBlock blk;
      blk.name = i == 0 ? g.name : g.name + "_" + std::string(cell_name(g.parts[i].first));
      blk.type = g.parts[i].first;
      blk.connectivity = g.parts[i].second;
      const std::string name = blk.name;
      if (!add(std::move(blk)))
        fail_mesh(std::string("two ") + what + " are named '" + name +
                  "' (rename a physical group)");
    }
  };
  std::set<std::string> block_names;
  auto add_block = [&](CellBlock&& blk) {
    if (!block_names.insert(blk.name).second) return false;
    mesh.blocks.push_back(std::move(blk));
    return true;
  };
  for (const auto& [tag, g] : volumes) split(g, "volume blocks", add_block);
  split(unassigned, "volume blocks", add_block);
  for (const auto& [tag, g] : faces)
    split(g, "face sets", [&](CellBlock&& blk) {
      const std::string name = blk.name;
      return mesh.face_sets.emplace(name, std::move(blk)).second;
    });
  for (const auto& [tag, nodes] : points) {
    const std::string name = group_name(point_dims[tag], tag, "nodes");
    if (mesh.node_sets.count(name))
      fail_mesh("two node sets are named '" + name + "' (rename a physical group)");
    mesh.node_sets[name] = std::vector<int>(nodes.begin(), nodes.end());
  }

  // Keep the used nodes, numbered by increasing Gmsh tag.
  const size_t n_read = node_tags_.size();
  std::vector<char> used(n_read, 0);
  for (const auto& b : mesh.blocks)
    for (int i : b.connectivity) used[i] = 1;
  for (const auto& [name, f] : mesh.face_sets)
    for (int i : f.connectivity) used[i] = 1;
  for (const auto& [name, s] : mesh.node_sets)
    for (int i : s) used[i] = 1;
  std::vector<int> order;
  for (size_t i = 0; i < n_read; ++i)
    if (used[i]) order.push_back(static_cast<int>(i));
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return node_tags_[a] < node_tags_[b]; });
  std::vector<int> new_id(n_read, -1);
  mesh.coords.reserve(3 * order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    new_id[order[k]] = static_cast<int>(k);
    const double* x = node_xyz_.data() + 3 * static_cast<size_t>(order[k]);
    mesh.add_node(x[0], x[1], x[2]);
  }
  for (auto& b : mesh.blocks)
    for (int& i : b.connectivity) i = new_id[i];
  for (auto& [name, f] : mesh.face_sets)
    for (int& i : f.connectivity) i = new_id[i];
  for (auto& [name, s] : mesh.node_sets) {
    for (int& i : s) i = new_id[i];
    std::sort(s.begin(), s.end());
  }

  if (dim == 2) {
    double lo[3], hi[3];
    mesh.bounding_box(lo, hi);
    const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    const double tol = 1e-10 * (extent > 0 ? extent : 1.0);
    for (size_t k = 0; k < order.size(); ++k) {
      double& z = mesh.coords[3 * k + 2];
      if (std::abs(z) > tol) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", z);
        fail_mesh("node " + std::to_string(node_tags_[order[k]]) + " has z = " + buf +
                  ", but the mesh is two-dimensional: fsci needs 2D meshes in the plane z = 0");
      }
      z = 0.0;
    }
  }
  assign_parents(mesh);
  return mesh;
}

void MshParser::assign_parents(Mesh& mesh) const {
  if (mesh.face_sets.empty()) return;
  using Key = std::array<int, 4>;
  struct KeyHash {
    size_t operator()(const Key& k) const {
      size_t h = 1469598103934665603ull;
      for (int v : k) h = (h ^ static_cast<size_t>(static_cast<unsigned>(v))) * 1099511628211ull;
      return h;
    }
  };
  auto make_key = [](auto&& vertex, int nv) {
    // Insertion sort by hand: std::sort on a prefix of unknown length trips GCC 12's
    // -Warray-bounds on std::array.
    Key k{-1, -1, -1, -1};
    for (int a = 0; a < nv && a < 4; ++a) {
      const int v = vertex(a);
      int j = a;
      for (; j > 0 && k[j - 1] > v; --j) k[j] = k[j - 1];
      k[j] = v;
    }
    return k;
  };
  std::unordered_map<Key, std::array<int, 3>, KeyHash> owner;
  for (int bi = 0; bi < static_cast<int>(mesh.blocks.size()); ++bi) {
    const CellBlock& b = mesh.blocks[bi];
    const int nf = cell_num_faces(b.type);
    for (int c = 0; c < b.num_cells(); ++c) {
      const auto nodes = b.cell(c);
      for (int f = 0; f < nf; ++f) {
        const auto fn = cell_face_nodes(b.type, f);
        const int nv = cell_num_vertices(cell_face_type(b.type, f));
        owner.try_emplace(make_key([&](int a) { return nodes[fn[a]]; }, nv),
                          std::array<int, 3>{bi, c, f});
      }
    }
  }
  for (auto& [name, set] : mesh.face_sets) {
    const int nv = cell_num_vertices(set.type);
    const int npf = set.nodes_per_cell();
    std::vector<int> conn, pb, pc, pf;
    conn.reserve(set.connectivity.size());
    bool ok = true;
    for (int f = 0; f < set.num_cells() && ok; ++f) {
      const auto face = set.cell(f);
      auto it = owner.find(make_key([&](int a) { return face[a]; }, nv));
      if (it == owner.end()) {
        ok = false;
        break;
      }
      const auto [bi, c, lf] = it->second;
      const CellBlock& b = mesh.blocks[bi];
      const auto fn = cell_face_nodes(b.type, lf);
      if (cell_face_type(b.type, lf) != set.type || static_cast<int>(fn.size()) != npf) {
        ok = false;
        break;
      }
      const auto nodes = b.cell(c);
      std::vector<int> mine(face.begin(), face.end()), theirs;
      for (int j : fn) theirs.push_back(nodes[j]);
      conn.insert(conn.end(), theirs.begin(), theirs.end());
      std::sort(mine.begin(), mine.end());
      std::sort(theirs.begin(), theirs.end());
      ok = mine == theirs;
      pb.push_back(bi);
      pc.push_back(c);
      pf.push_back(lf);
    }
    if (!ok) continue;
    set.connectivity = std::move(conn);
    set.parent_block = std::move(pb);
    set.parent_cell = std::move(pc);
    set.parent_face = std::move(pf);
  }
}

}  // namespace

Mesh read_msh(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError({path, 0, 0}, "cannot read mesh file: it is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open mesh file (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read mesh file");
  MshParser parser(path, std::move(ss).str());
  return parser.parse();
}

}  // namespace fsci::core
