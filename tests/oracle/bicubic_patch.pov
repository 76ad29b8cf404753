// Tests: bicubic_patch types 0 and 1 with flatness, u_steps and v_steps (coarse facets from few steps, u and v steps unequal, flatness 0 splitting to the full depth, a large flatness stopping early), split after their transforms (a scaled and rotated patch), with a checker that shows the facets' interpolated normals, a patch seen from behind and a shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 5.1, -7.9> look_at <0.2, 0.6, 0> angle 56 }
light_source { <-5.1, 9.7, -6.3> rgb 1 }
light_source { <6.3, 4.9, -5.1> rgb 0.3 }
plane { y, -0.51 pigment { checker rgb 0.8 rgb 0.4 scale 0.93 } }
#macro Pts()
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
#end
// a saddle, type 1, split to 2 x 2 facets of facets
bicubic_patch { type 1 flatness 0 u_steps 1 v_steps 2 Pts()
  pigment { rgb <0.9, 0.35, 0.25> } finish { phong 0.6 }
  translate <-1.5, -1.5, 0> scale 0.45 rotate <90, 0, 0> translate <-2.1, 0.2, 0.7> }
// the same, type 0, finer and with unequal steps
bicubic_patch { type 0 flatness 0 u_steps 4 v_steps 2
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  pigment { checker rgb <0.3, 0.8, 0.4> rgb 1 scale 0.37 } finish { phong 0.5 }
  translate <-1.5, -1.5, 0> scale 0.45 rotate <90, 30, 0> translate <0, 0.2, 0.4> }
// a dome from a fine type 1 split stopped by flatness, scaled after
bicubic_patch { type 1 flatness 0.02 u_steps 5 v_steps 5
  uv_vectors <0, 0>, <2, 0>, <2, 1>, <0, 1>
  <-1, 0, -1>, <-0.33, 0, -1>, <0.33, 0, -1>, <1, 0, -1>,
  <-1, 0, -0.33>, <-0.33, 1.3, -0.33>, <0.33, 1.3, -0.33>, <1, 0, -0.33>,
  <-1, 0, 0.33>, <-0.33, 1.3, 0.33>, <0.33, 1.3, 0.33>, <1, 0, 0.33>,
  <-1, 0, 1>, <-0.33, 0, 1>, <0.33, 0, 1>, <1, 0, 1>
  pigment { rgb <0.35, 0.5, 0.95> } finish { phong 0.7 phong_size 30 }
  scale <1.1, 1.2, 0.9> rotate -20*y translate <2.2, -0.5, 0.9> }
// a large flatness: the whole patch stays two triangles
bicubic_patch { type 1 flatness 5 u_steps 3 v_steps 3 Pts()
  pigment { rgb <0.95, 0.85, 0.3> }
  translate <-1.5, -1.5, 0> scale 0.3 rotate <60, -20, 0> translate <0.3, 0.4, -2.2> }
