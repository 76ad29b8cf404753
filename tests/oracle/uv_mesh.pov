// Tests: uv_mapping on meshes: mesh2 uv_vectors with uv_indices and without them (the face indices then pick the uv), mesh triangles with uv_vectors, a mesh without any (uv <0, 0> everywhere), interpolated barycentrically over each face, and the object modifier uv_mapping before a texture (also on a texture_list mesh2) whose textures then stay put when the object is rotated, scaled and moved.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.21, 3.3, -7.1> look_at <0.13, 0.73, 0.1> angle 54 }
light_source { <-4.3, 9.7, -7.1> rgb 1 }
light_source { <6.7, 4.1, -3.3> rgb 0.35 }
plane { y, -0.61 pigment { rgb 0.55 } }
#declare Check = pigment { checker rgb <1, 0.95, 0.7>, rgb <0.15, 0.2, 0.55> scale 0.1371 translate 0.013 }
#declare Grad = pigment { gradient x colour_map { [0 rgb <1, 0.1, 0.1>] [0.5 rgb <0.1, 0.9, 0.2>] [1 rgb <0.1, 0.2, 1>] } }
// a quad of two faces, uv <0,0> .. <1,1> (uv_indices differ from the faces')
#declare Quad = mesh2 {
  vertex_vectors { 4, <-1, 0, 0>, <1, 0, 0>, <1, 1.5, 0>, <-1, 1.5, 0> }
  uv_vectors { 4, <1, 1>, <0, 1>, <0, 0>, <1, 0> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <2, 3, 0>, <2, 0, 1> }
}
object { Quad pigment { uv_mapping Check } rotate y * 21 translate <-2.1, -0.2, 0.6> }
// uv_vectors without uv_indices: the face indices pick them; a skewed layout
mesh2 {
  vertex_vectors { 4, <-1, 0, 0>, <1, 0, 0>, <1, 1.5, 0>, <-1, 1.5, 0> }
  uv_vectors { 4, <0, 0>, <2, 0.3>, <1.7, 2.1>, <-0.2, 1.3> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_mapping
  texture { pigment { Grad scale 2.1 } finish { phong 0.4 } }
  rotate <0, -27, 8> scale 1.1 translate <0.4, -0.3, 1.4>
}
// mesh triangles with uv_vectors, and a triangle without (uv 0)
mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 1.4, -0.2> uv_vectors <0, 0>, <1, 0>, <0.5, 1> }
  triangle { <1, 0, -1>, <1.4, 0.2, 0.6>, <0, 1.4, -0.2> uv_vectors <1, 0>, <0, 1>, <0.5, 1> }
  triangle { <-1, 0, -1>, <0, 1.4, -0.2>, <-1.3, 0.4, 0.5> }
  pigment { uv_mapping checker rgb <0.9, 0.4, 0.1>, rgb <0.1, 0.5, 0.4> scale 0.173 }
  rotate y * 17 translate <2.4, -0.3, 0.2>
}
// a texture per face, uv_mapping before them: the mesh's transform leaves them in uv space
mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.1, 0> }
  uv_vectors { 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0.5, 0.5> }
  texture_list { 2, texture { pigment { uv_mapping Check } }
                    texture { pigment { uv_mapping Grad } finish { ambient 0.3 } } }
  face_indices { 4, <0, 1, 4>, 0, <1, 2, 4>, 1, <2, 3, 4>, 0, <3, 0, 4>, 1 }
  uv_mapping
  rotate y * 38 scale <0.9, 1.2, 0.9> translate <-0.4, -0.6, -1.2>
}
