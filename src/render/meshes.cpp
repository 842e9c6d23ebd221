#include "render/meshes.h"

#include <cmath>
#include <numbers>

namespace mm::render {
namespace {

void vertex(MeshData& m, float x, float y, float z, float nx, float ny, float nz) {
  m.vertices.insert(m.vertices.end(), {x, y, z, nx, ny, nz});
}

std::uint16_t vertexCount(const MeshData& m) { return static_cast<std::uint16_t>(m.vertices.size() / 6); }

}  // namespace

MeshData unitSphere(int slices, int stacks) {
  MeshData m;
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= stacks; ++i) {
    const float theta = pi * static_cast<float>(i) / static_cast<float>(stacks);  // from +z down to -z
    for (int j = 0; j <= slices; ++j) {
      const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
      const float x = std::sin(theta) * std::cos(phi), y = std::sin(theta) * std::sin(phi), z = std::cos(theta);
      vertex(m, x, y, z, x, y, z);
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<std::uint16_t>(i * row + j), b = static_cast<std::uint16_t>(a + row);
      const auto c = static_cast<std::uint16_t>(a + 1), d = static_cast<std::uint16_t>(b + 1);
      m.indices.insert(m.indices.end(), {a, b, c, c, b, d});
    }
  return m;
}

MeshData unitCylinder(int slices) {
  MeshData m;
  const float pi = std::numbers::pi_v<float>;
  // Side.
  for (int j = 0; j <= slices; ++j) {
    const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
    const float x = std::cos(phi), y = std::sin(phi);
    vertex(m, x, y, 0.0f, x, y, 0.0f);
    vertex(m, x, y, 1.0f, x, y, 0.0f);
  }
  for (int j = 0; j < slices; ++j) {
    const auto a = static_cast<std::uint16_t>(2 * j), b = static_cast<std::uint16_t>(a + 1);
    const auto c = static_cast<std::uint16_t>(a + 2), d = static_cast<std::uint16_t>(a + 3);
    m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
  }
  // Caps: a centre and a ring each.
  for (int cap = 0; cap < 2; ++cap) {
    const float z = static_cast<float>(cap), nz = cap == 0 ? -1.0f : 1.0f;
    const std::uint16_t centre = vertexCount(m);
    vertex(m, 0.0f, 0.0f, z, 0.0f, 0.0f, nz);
    for (int j = 0; j <= slices; ++j) {
      const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
      vertex(m, std::cos(phi), std::sin(phi), z, 0.0f, 0.0f, nz);
    }
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<std::uint16_t>(centre + 1 + j), b = static_cast<std::uint16_t>(a + 1);
      if (cap == 0)
        m.indices.insert(m.indices.end(), {centre, b, a});
      else
        m.indices.insert(m.indices.end(), {centre, a, b});
    }
  }
  return m;
}

}  // namespace mm::render
