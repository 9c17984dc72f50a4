// Small hand-built meshes for tests: exact by construction, adversarial on purpose.
#pragma once

#include <cmath>

#include "kernel/mesh.h"

namespace ism::test {

// Nested triangles: layer 0 is a triangle (the boundary), layer k+1 a triangle inside
// layer k, consecutive layers joined by a strip of six triangles, the innermost
// layer closed by one face. A Tutte map shrinks the layers geometrically towards
// `centre`; far from the origin their coordinates soon differ in the last bits only.
inline Mesh nested_triangles(int layers, double cx = 0.7, double cy = 0.3) {
  Mesh mesh;
  std::vector<Vertex_index> v;
  for (int k = 0; k < layers; ++k) {
    const double r = std::pow(0.5, k);
    for (int c = 0; c < 3; ++c) {
      const double a = 2 * 3.14159265358979323846 * c / 3 + 0.3 * k;
      v.push_back(mesh.add_vertex(Point_3(cx + r * std::cos(a), cy + r * std::sin(a), 0.01 * k)));
    }
  }
  for (int k = 0; k + 1 < layers; ++k) {
    for (int c = 0; c < 3; ++c) {
      const Vertex_index o0 = v[3 * k + c], o1 = v[3 * k + (c + 1) % 3];
      const Vertex_index i0 = v[3 * (k + 1) + c], i1 = v[3 * (k + 1) + (c + 1) % 3];
      mesh.add_face(o0, o1, i1);
      mesh.add_face(o0, i1, i0);
    }
  }
  const int last = 3 * (layers - 1);
  mesh.add_face(v[last], v[last + 1], v[last + 2]);
  return mesh;
}

// A regular grid of n x n quads over [0,1]^2, each split along its diagonal.
inline Mesh grid(int n) {
  Mesh mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) mesh.add_vertex(Point_3(double(i) / n, double(j) / n, 0.1 * std::sin(i + 2.0 * j)));
  }
  const auto at = [n](int i, int j) { return Vertex_index(static_cast<std::uint32_t>(j * (n + 1) + i)); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return mesh;
}

// The same grid flat (z = 0, so its points are also its embedding in the square), with
// row j's quads split along the other diagonal, (i + 1, j) - (i, j + 1), where bit
// j % 32 of `other_diagonal_rows` is set. The overlay's tests and its fuzz target
// (experiments/fuzz/fuzz_overlay.cpp) build their triangulations from it.
inline Mesh flat_grid(int n, std::uint32_t other_diagonal_rows = 0) {
  Mesh mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) mesh.add_vertex(Point_3(double(i) / n, double(j) / n, 0));
  }
  const auto at = [n](int i, int j) { return Vertex_index(static_cast<std::uint32_t>(j * (n + 1) + i)); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if ((other_diagonal_rows >> (j % 32)) & 1) {
        mesh.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        mesh.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  }
  return mesh;
}

// A torus of revolution: n_around x n_tube vertices at angles (2 pi i / n_around,
// 2 pi j / n_tube), big radius R, tube radius r, each quad split along a diagonal; faces
// counterclockwise seen from outside. `twist` rotates ring i of the tube by i * twist
// tube steps, which makes the triangles long and skewed.
inline Mesh torus(int n_around, int n_tube, double R = 2.0, double r = 0.7, int twist = 0) {
  Mesh mesh;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n_around; ++i) {
    for (int j = 0; j < n_tube; ++j) {
      const double a = 2 * pi * i / n_around, b = 2 * pi * (j + double(i * twist) / n_around) / n_tube;
      mesh.add_vertex(Point_3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)));
    }
  }
  const auto at = [&](int i, int j) {
    return Vertex_index(static_cast<std::uint32_t>(((i % n_around) * n_tube) + (j % n_tube)));
  };
  for (int i = 0; i < n_around; ++i) {
    // Ring n_around is ring 0, whose tube angles start `twist` steps further on.
    const int k = i + 1 == n_around ? twist : 0;
    for (int j = 0; j < n_tube; ++j) {
      mesh.add_face(at(i, j), at(i + 1, j + k), at(i + 1, j + k + 1));
      mesh.add_face(at(i, j), at(i + 1, j + k + 1), at(i, j + 1));
    }
  }
  return mesh;
}

}  // namespace ism::test
