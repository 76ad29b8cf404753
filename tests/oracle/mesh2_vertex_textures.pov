// Tests: a texture per vertex (mesh2 faces with three texture indices, and mesh triangles with a texture_list) blended across each face by its barycentric weights, with patterned textures that move with the rotated and scaled mesh; faces mixing one and three indices; uv_vectors and uv_indices given (no effect without uv_mapping).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.21, 4.3, -6.1> look_at <0.13, 0.23, 0.1> angle 50 }
light_source { <-4.3, 9.7, -7.1> rgb 1 }
light_source { <6.7, 4.1, -3.3> rgb 0.3 }
plane { y, -0.02 pigment { rgb 0.6 } }
#declare R = texture { pigment { rgb <1, 0.15, 0.1> } finish { phong 0.4 } }
#declare G = texture { pigment { checker rgb <0.1, 0.9, 0.2> rgb 1 scale 0.19 } }
#declare B = texture { pigment { rgb <0.1, 0.2, 1> } finish { ambient 0.3 } }
mesh2 {
  vertex_vectors { 6, <-1, 0, -1>, <1, 0, -1>, <1, 0.3, 1>, <-1, 0.5, 1>, <0, 1.2, 0>, <2, 0.4, 0.2> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  texture_list { 3, texture { R } texture { G } texture { B } }
  face_indices { 5,
    <0, 1, 4>, 0, 1, 2,
    <1, 2, 4>, 1, 2, 0,
    <2, 3, 4>, 2,
    <3, 0, 4>, 0, 0, 2,
    <1, 5, 2>, 2, 1, 0 }
  uv_indices { 5, <0, 1, 2>, <1, 2, 3>, <2, 3, 0>, <3, 0, 1>, <0, 2, 3> }
  pigment { rgb 0.9 }
  rotate <0, 31, 7> scale <1.1, 1, 0.9> translate <-1.1, 0, 0.4> }
mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 1.3, 0.2> texture_list { R G B } }
  smooth_triangle { <1, 0, -1>, <1, 1, -1>, <1, 0, 1>, <1, 1, 0>, <0, 1.3, 0.2>, <0, 1, 0>
    uv_vectors <0, 0>, <1, 0>, <0.5, 1> texture_list { B, R, G } }
  triangle { <1, 0, 1>, <-1, 0, 1>, <0, 1.3, 0.2> texture { G } }
  triangle { <-1, 0, 1>, <-1, 0, -1>, <0, 1.3, 0.2> }
  pigment { rgb <0.95, 0.9, 0.4> }
  rotate -40*y translate <1.5, 0, 0.2> }
