// Mesh generation and VBO/IBO drawing (see geometry.h).
#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>

#include "glsupport.h"

namespace {
Cvec3f toFloat(const Cvec3& v) {
  return Cvec3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

// Appends the quad (a, b, c, d), counter-clockwise seen from the side normal n points to.
void addQuad(Mesh& m, const Cvec3& a, const Cvec3& b, const Cvec3& c, const Cvec3& d, const Cvec3& n) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (const Cvec3& p : {a, b, c, d}) m.vertices.push_back({toFloat(p), toFloat(n)});
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}
}  // namespace

Mesh makeCubeMesh() {
  Mesh m;
  m.name = "cube";
  const double h = 0.5;
  // For each axis and sign: the face's normal, and two in-face axes u, v with u x v = normal.
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Cvec3 n, u, v;
      n[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (sign < 0) u = -u;
      const Cvec3 c = n * h;
      addQuad(m, c - u * h - v * h, c + u * h - v * h, c + u * h + v * h, c - u * h + v * h, n);
    }
  }
  return m;
}

Mesh makeSphereMesh(int slices, int stacks) {
  if (slices < 3 || stacks < 2) throw std::invalid_argument("makeSphereMesh: need slices >= 3 and stacks >= 2");
  Mesh m;
  m.name = "sphere";
  for (int i = 0; i <= stacks; ++i) {
    const double theta = kPi * i / stacks;  // from the +y pole down
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * kPi * j / slices;
      const Cvec3 p(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      m.vertices.push_back({toFloat(p), toFloat(p)});
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
      const std::uint32_t b = a + row;                               // one stack further down
      if (i != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});  // skip degenerate pole triangles
      if (i != stacks - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  }
  return m;
}

Mesh makeGroundMesh(double halfSize, double y) {
  Mesh m;
  m.name = "ground";
  const double s = halfSize;
  addQuad(m, Cvec3(-s, y, s), Cvec3(s, y, s), Cvec3(s, y, -s), Cvec3(-s, y, -s), Cvec3(0, 1, 0));
  return m;
}

Geometry::~Geometry() {
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (ibo_) glDeleteBuffers(1, &ibo_);
  if (edgeIbo_) glDeleteBuffers(1, &edgeIbo_);
}

void Geometry::bind() const {
  if (!vbo_) {
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.vertices.size() * sizeof(VertexPN)),
                 mesh_.vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &ibo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.indices.size() * sizeof(std::uint32_t)),
                 mesh_.indices.data(), GL_STATIC_DRAW);
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glEnableVertexAttribArray(kPositionAttrib);
  glEnableVertexAttribArray(kNormalAttrib);
  glVertexAttribPointer(kPositionAttrib, 3, GL_FLOAT, GL_FALSE, sizeof(VertexPN),
                        reinterpret_cast<const void*>(offsetof(VertexPN, p)));
  glVertexAttribPointer(kNormalAttrib, 3, GL_FLOAT, GL_FALSE, sizeof(VertexPN),
                        reinterpret_cast<const void*>(offsetof(VertexPN, n)));
}

void Geometry::draw(const ShaderState&) const {
  bind();
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh_.indices.size()), GL_UNSIGNED_INT, nullptr);
}

#if defined(__EMSCRIPTEN__)
// WebGL2 (OpenGL ES 3.0) has no glPolygonMode. What the desktop draws, the edges of the triangles
// that face the eye (back faces are culled), is drawn as GL_LINES of every edge, hidden where the
// mesh's own front faces cover them: a depth-only pass of the triangles, pushed a little away from
// the eye, then the lines, depth-tested against it. The depth it leaves is the mesh's, as after
// any other draw.
void Geometry::drawWireframe(const ShaderState& ss) const {
  bind();
  if (!edgeIbo_) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::size_t i = 0; i + 2 < mesh_.indices.size(); i += 3)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = mesh_.indices[i + k], b = mesh_.indices[i + (k + 1) % 3];
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<std::uint32_t> lines;
    for (const auto& [a, b] : edges) lines.insert(lines.end(), {a, b});
    glGenBuffers(1, &edgeIbo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIbo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(std::uint32_t)), lines.data(),
                 GL_STATIC_DRAW);
    edgeIndices_ = static_cast<GLsizei>(lines.size());
  }
  GLint depthFunc = GL_LESS;
  glGetIntegerv(GL_DEPTH_FUNC, &depthFunc);
  const GLfloat away = depthFunc == GL_GREATER || depthFunc == GL_GEQUAL ? -1.0f : 1.0f;  // larger depth is farther
  GLboolean colorMask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  glGetBooleanv(GL_COLOR_WRITEMASK, colorMask);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(away, away);
  draw(ss);
  glPolygonOffset(0.0f, 0.0f);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glColorMask(colorMask[0], colorMask[1], colorMask[2], colorMask[3]);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIbo_);
  glDrawElements(GL_LINES, edgeIndices_, GL_UNSIGNED_INT, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
}
#else
void Geometry::drawWireframe(const ShaderState& ss) const {
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  draw(ss);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}
#endif
