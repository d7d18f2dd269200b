#pragma once
// Gmsh .msh 4.1 reader, ASCII and binary (either endianness is not supported: the binary file
// must be little-endian with 8-byte size_t, as Gmsh writes on x86-64).
//
// Physical groups become tags: a group of dimension == mesh dimension becomes a cell block
// named after the group (or "block<tag>" if unnamed); a group of dimension-1 becomes a face
// set; dimension 0 a node set. Elements in no physical group are kept in a block "default"
// when they are of full dimension, and dropped otherwise. Node tags are compacted to 0..n-1.
// The mesh dimension is the highest element dimension present; a 2D mesh must have z = 0.
// Malformed files throw InputError naming the file, the line (ASCII) or byte offset (binary)
// and what was expected.
#include <string>

#include "core/mesh/Mesh.hpp"

namespace fsci::core {

Mesh read_msh(const std::string& path);

}  // namespace fsci::core
