// Stability of mesh2, bicubic_patch and julia_fractal (not an oracle scene): a glass mesh2 cube
// with inside_vector, a smooth mesh2 bump, a bicubic dome and a saddle (their flatness is a
// length, so it is scaled with the scene, as POV-Ray measures it after the transforms), a
// quaternion and a hypercomplex julia_fractal, under scale S and shift T:
//   snell +Itests/stability/patch_fractal.pov Declare=S=1e-6 ...   Declare=TX=1e7 ...
// snell's picture must not depend on them; POV-Ray's does: see README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
#ifndef (S) #declare S = 1; #end
#ifndef (TX) #declare TX = 0; #end
#ifndef (TY) #declare TY = 0; #end
#ifndef (TZ) #declare TZ = 0; #end
#declare T = <TX, TY, TZ>;
camera { location <0.31, 4.3, -7.7> look_at <0.09, 0.21, 0> angle 56 right x*4/3 scale S translate T }
light_source { <-6.1, 9.3, -7.3> rgb 1 scale S translate T }
light_source { <5.3, 4.1, -4.3> rgb 0.4 scale S translate T }
union {
  plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
  mesh2 {
    vertex_vectors { 8, <-1, -1, -1>, <1, -1, -1>, <1, 1, -1>, <-1, 1, -1>,
                        <-1, -1, 1>, <1, -1, 1>, <1, 1, 1>, <-1, 1, 1> }
    face_indices { 12,
      <0, 1, 2>, <0, 2, 3>, <4, 6, 5>, <4, 7, 6>, <0, 4, 5>, <0, 5, 1>,
      <3, 2, 6>, <3, 6, 7>, <0, 3, 7>, <0, 7, 4>, <1, 5, 6>, <1, 6, 2> }
    inside_vector <0.31, 0.77, 0.55>
    pigment { rgbf <0.95, 1, 0.95, 0.85> } finish { phong 0.8 } interior { ior 1.45 }
    scale 0.5 rotate 25*y translate <0.2, -0.52, -1.9> }
  mesh2 {
    vertex_vectors { 9, <-1, 0, -1>, <0, 0.2, -1>, <1, 0, -1>, <-1, 0.2, 0>, <0, 0.9, 0>,
                        <1, 0.2, 0>, <-1, 0, 1>, <0, 0.2, 1>, <1, 0, 1> }
    normal_vectors { 9, <-1, 1, -1>, <0, 1, -1>, <1, 1, -1>, <-1, 1, 0>, <0, 1, 0>,
                        <1, 1, 0>, <-1, 1, 1>, <0, 1, 1>, <1, 1, 1> }
    face_indices { 8, <0, 1, 4>, <0, 4, 3>, <1, 2, 5>, <1, 5, 4>,
                      <3, 4, 7>, <3, 7, 6>, <4, 5, 8>, <4, 8, 7> }
    pigment { rgb <0.85, 0.55, 0.95> } finish { phong 0.7 }
    translate <2.3, -1.02, -0.9> }
  bicubic_patch { type 1 flatness 0.02*S u_steps 5 v_steps 5
    <-1, 0, -1>, <-0.33, 0, -1>, <0.33, 0, -1>, <1, 0, -1>,
    <-1, 0, -0.33>, <-0.33, 1.3, -0.33>, <0.33, 1.3, -0.33>, <1, 0, -0.33>,
    <-1, 0, 0.33>, <-0.33, 1.3, 0.33>, <0.33, 1.3, 0.33>, <1, 0, 0.33>,
    <-1, 0, 1>, <-0.33, 0, 1>, <0.33, 0, 1>, <1, 0, 1>
    pigment { rgb <0.35, 0.5, 0.95> } finish { phong 0.7 reflection 0.2 }
    translate <-2.3, -1.02, -0.6> }
  bicubic_patch { type 0 flatness 0 u_steps 3 v_steps 3
    <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>, <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
    <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>, <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
    pigment { checker rgb <0.9, 0.3, 0.25> rgb 1 scale 0.4 }
    translate <-1.5, -1.5, 0> scale 0.4 rotate <80, 20, 0> translate <-1.2, 0, 1.9> }
  julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15
    pigment { rgb <0.9, 0.45, 0.3> } finish { phong 0.6 }
    rotate <20, 30, 0> scale 0.8 translate <0.3, -0.1, 1.4> }
  julia_fractal { <0.2, 0.1, 0.59, -0.2> hypercomplex sqr max_iteration 7 precision 20
    pigment { rgb <0.4, 0.85, 0.5> } scale 0.5 translate <2.3, 0.1, 1.7> }
  scale S translate T
}
