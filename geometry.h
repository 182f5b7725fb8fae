// Geometry: a triangle mesh kept on the CPU (for the ray-cast picker and the state dump) and, once
// first drawn, in a VBO/IBO on the GPU. Unit shapes that shape nodes place with affine matrices:
// cube of side 1 and sphere of radius 1 centred at the origin, and the ground square.
#pragma once

#include <GL/glew.h>

#include <cstdint>
#include <string>
#include <vector>

#include "cvec.h"

struct ShaderState;

struct VertexPN {
  Cvec3f p, n;  // position and normal, object space
};

struct Mesh {
  std::string name;  // "cube", "sphere", "ground": how the state dump refers to it
  std::vector<VertexPN> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
};

Mesh makeCubeMesh();                             // side 1, 24 vertices (flat normals), 12 triangles
Mesh makeSphereMesh(int slices, int stacks);     // radius 1; slices >= 3, stacks >= 2
Mesh makeGroundMesh(double halfSize, double y);  // square in the plane y, normal +y

class Geometry {
public:
  explicit Geometry(Mesh mesh) : mesh_(std::move(mesh)) {}
  ~Geometry();  // frees the GL buffers; the context that drew it must still be current
  Geometry(const Geometry&) = delete;
  Geometry& operator=(const Geometry&) = delete;

  // Draws the triangles with the current program (attributes at kPositionAttrib/kNormalAttrib).
  // Uploads the buffers on first use, so scene graphs can be built and tested without GL.
  void draw(const ShaderState& ss) const;
  // Draws the triangle edges only (the arcball).
  void drawWireframe(const ShaderState& ss) const;
  const Mesh& mesh() const { return mesh_; }

private:
  void bind() const;
  Mesh mesh_;
  mutable GLuint vbo_ = 0, ibo_ = 0;
  mutable GLuint edgeIbo_ = 0;  // OpenGL ES (the browser) only: the edges as GL_LINES
  mutable GLsizei edgeIndices_ = 0;
};
