// Tests: mesh2 with vertex_vectors and face_indices (a flat pyramid, faces textured from a texture_list by one index each, some left to the object's texture), a smooth mesh2 whose normal_vectors match its vertices (normal_indices left out), and a second mesh2 with normal_indices for only its first faces (the rest flat), all transformed.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.31, 3.7, -6.9> look_at <0.11, 0.37, 0> angle 52 }
light_source { <-5.3, 8.9, -6.7> rgb 1 }
light_source { <6.1, 3.3, -4.9> rgb 0.35 }
plane { y, -0.03 pigment { checker rgb 0.75 rgb 0.4 scale 0.83 } }
// a pyramid: four sides and a square base of two triangles
mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.4, 0> }
  texture_list { 3,
    texture { pigment { rgb <0.9, 0.3, 0.25> } finish { phong 0.5 } },
    texture { pigment { checker rgb <0.3, 0.8, 0.35> rgb 1 scale 0.27 } }
    texture { pigment { rgb <0.3, 0.45, 0.95> } } }
  face_indices { 6,
    <0, 1, 4>, 0, <1, 2, 4>, 1,
    <2, 3, 4>, 2, <3, 0, 4>
    <0, 1, 2>, <0, 2, 3> }
  pigment { rgb <0.95, 0.85, 0.3> }
  rotate 23*y translate <-1.7, 0, 0.7> }
// a smooth bump: a 3x3 grid of vertices with a normal per vertex
mesh2 {
  vertex_vectors { 9,
    <-1, 0, -1>, <0, 0.2, -1>, <1, 0, -1>,
    <-1, 0.2, 0>, <0, 0.9, 0>, <1, 0.2, 0>,
    <-1, 0, 1>, <0, 0.2, 1>, <1, 0, 1> }
  normal_vectors { 9,
    <-1, 1, -1>, <0, 1, -1>, <1, 1, -1>,
    <-1, 1, 0>, <0, 1, 0>, <1, 1, 0>,
    <-1, 1, 1>, <0, 1, 1>, <1, 1, 1> }
  face_indices { 8,
    <0, 1, 4>, <0, 4, 3>, <1, 2, 5>, <1, 5, 4>,
    <3, 4, 7>, <3, 7, 6>, <4, 5, 8>, <4, 8, 7> }
  pigment { rgb <0.85, 0.55, 0.95> } finish { phong 0.7 phong_size 20 }
  scale <0.9, 1, 0.8> translate <1.2, 0.01, 0.9> }
// normal_indices for the first four faces only: the other four stay flat
mesh2 {
  vertex_vectors { 9,
    <-1, 0, -1>, <0, 0.2, -1>, <1, 0, -1>,
    <-1, 0.2, 0>, <0, 0.9, 0>, <1, 0.2, 0>,
    <-1, 0, 1>, <0, 0.2, 1>, <1, 0, 1> }
  normal_vectors { 3, <0, 1, 0>, <-0.5, 1, -0.5>, <0.6, 1, 0.2> }
  face_indices { 8,
    <0, 1, 4>, <0, 4, 3>, <1, 2, 5>, <1, 5, 4>,
    <3, 4, 7>, <3, 7, 6>, <4, 5, 8>, <4, 8, 7> }
  normal_indices { 4, <1, 0, 2>, <1, 2, 0>, <0, 1, 2>, <2, 2, 1> }
  pigment { rgb <0.4, 0.85, 0.9> } finish { phong 0.6 }
  rotate -17*y scale 0.7 translate <0.2, 0.02, -1.6> }
