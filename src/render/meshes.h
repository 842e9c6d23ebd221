// Unit meshes for instanced drawing: interleaved position + normal, 16-bit indices.
#pragma once

#include <cstdint>
#include <vector>

namespace mm::render {

struct MeshData {
  std::vector<float> vertices;         // x y z nx ny nz per vertex
  std::vector<std::uint16_t> indices;  // triangles, counter-clockwise from outside
};

// Unit sphere around the origin.
MeshData unitSphere(int slices, int stacks);
// Radius 1 along +z from z = 0 to z = 1, with both caps.
MeshData unitCylinder(int slices);

}  // namespace mm::render
