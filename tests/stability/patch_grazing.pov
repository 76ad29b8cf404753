// Grazing rays on the new shapes (compared with POV-Ray at the oracle bar): a flat mesh2 sheet and
// a bicubic patch seen almost edge-on, a smooth mesh2 whose interpolated normals face away from
// the eye near its rim, a julia_fractal touching the floor, and a light skimming them all.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.11, 0.23, -6.1> look_at <0.07, 0.19, 0> angle 48 }
light_source { <-9.1, 0.61, -2.3> rgb 1 }
light_source { <3.3, 7.9, -5.1> rgb 0.3 }
plane { y, -0.61 pigment { checker rgb 0.8 rgb 0.4 scale 0.43 } }
mesh2 {
  vertex_vectors { 4, <-1.5, 0, -1>, <1.5, 0, -1>, <1.5, 0, 1>, <-1.5, 0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  pigment { checker rgb <0.9, 0.3, 0.2> rgb 1 scale 0.3 } rotate 2.3*x translate <-1.3, 0.31, 0.5> }
bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 4
  <0, 0, 0>, <1, 0.2, 0>, <2, -0.2, 0>, <3, 0, 0>, <0, 0, 1>, <1, 0.3, 1>, <2, 0.3, 1>, <3, 0, 1>,
  <0, 0, 2>, <1, 0.3, 2>, <2, 0.3, 2>, <3, 0, 2>, <0, 0, 3>, <1, -0.2, 3>, <2, 0.2, 3>, <3, 0, 3>
  pigment { rgb <0.35, 0.55, 0.95> } finish { phong 0.6 }
  translate <-1.5, 0, -1.5> scale 0.6 rotate <-3.1, 17, 0> translate <1.4, -0.21, 0.4> }
mesh2 {
  vertex_vectors { 5, <0, 0.5, 0>, <-0.6, 0, -0.6>, <0.6, 0, -0.6>, <0.6, 0, 0.6>, <-0.6, 0, 0.6> }
  normal_vectors { 5, <0, 1, 0>, <-1, 0.05, -1>, <1, 0.05, -1>, <1, 0.05, 1>, <-1, 0.05, 1> }
  face_indices { 4, <0, 1, 2>, <0, 2, 3>, <0, 3, 4>, <0, 4, 1> }
  pigment { rgb <0.85, 0.8, 0.35> } finish { phong 0.8 } translate <0.1, -0.6, -0.9> }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 20
  pigment { rgb <0.5, 0.85, 0.5> } scale 0.6 translate <-0.2, -0.05, 1.6> }
