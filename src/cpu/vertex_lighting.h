// Stage 1 for the `gouraud` model: the lighting at the vertices, as shaders/gouraud.vert computes
// it. The two varyings a vertex carries through clipping and set-up, eye normal and eye position
// (transform.h), are replaced by the lit colours of the front and of the back face; set-up makes
// their plane equations as it does the normal's and the position's, and the shade stage writes
// the face's colour without lighting (shade.h, ShadeContext::lit_vertices).
#pragma once
#include <vector>

#include "core/lighting.h"
#include "cpu/transform.h"

namespace pcphong {

struct DrawList;  // draw_list.h
template <class T>
struct InstanceVertices;  // draw.h

// normal <- phong(normalize(normal), position), the front face's colour; position <- the back
// face's, phong(-normalize(normal), position), for a double-sided material (glTF 2.0 spec. 3.9.2),
// else the front's. core/lighting.h's arithmetic, which phong_lighting.glsl's equals.
void light_vertex(const PhongMaterial& material, const std::vector<EyeLight>& lights, bool orthographic,
                  Vec3<float>& normal, Vec3<float>& position);

// light_vertex on every vertex of the instance (after transform_vertices), and marks it lit, so
// that set-up lights the vertices it transforms again for clipping as well.
void light_vertices(const DrawList& list, InstanceVertices<float>& v);

}  // namespace pcphong
