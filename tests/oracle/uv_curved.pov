// Tests: uv_mapping on the other shapes with uv in POV-Ray 3.7: torus (u around the axis, v around the tube), lathe (u around the axis, v along the pieces by their parameter), sor (v along the pieces by height, and on its base and cap discs), ovus (a sphere's uv about half the top radius up), bicubic_patch (its patch parameters, and through uv_vectors), each with a checker or gradient that shows the orientation.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.21, 3.6, -7.4> look_at <0.13, 0.63, 0.1> angle 56 }
light_source { <-4.3, 9.7, -7.1> rgb 1 }
light_source { <6.7, 4.1, -3.3> rgb 0.35 }
plane { y, -0.61 pigment { rgb 0.55 } }
#declare Check = pigment { uv_mapping checker rgb <1, 0.95, 0.7>, rgb <0.15, 0.2, 0.55> scale <1/12.3, 1/6.1, 1> translate 0.013 }
#declare Grad = pigment { uv_mapping gradient y colour_map { [0 rgb <1, 0.1, 0.1>] [0.5 rgb <0.1, 0.9, 0.2>] [1 rgb <0.1, 0.2, 1>] } }
torus { 0.7, 0.28 pigment { Check } rotate <-50, 20, 0> translate <-2.3, 0.5, 0.3> }
lathe { cubic_spline 7, <0.2, -0.1>, <0.4, 0>, <0.7, 0.3>, <0.35, 0.8>, <0.3, 1.1>, <0.5, 1.5>, <0.6, 1.7>
  pigment { Check } rotate <0, 23, 0> translate <-0.6, -0.6, 0.8> }
lathe { linear_spline 4, <0.1, 0>, <0.6, 0.1>, <0.4, 0.9>, <0.1, 1.1>
  pigment { Grad } rotate <-20, 30, 0> translate <1.0, -0.4, -0.9> }
sor { 6, <0, -0.2>, <0.5, 0>, <0.3, 0.5>, <0.55, 0.9>, <0.35, 1.3>, <0.2, 1.5>
  pigment { uv_mapping checker rgb <0.9, 0.4, 0.1>, rgb <0.95, 0.95, 0.9> scale <1/10.3, 1/8.1, 1> translate 0.0071 } rotate <-35, 0, 15> translate <1.1, 0.2, 1.3> }
ovus { 0.6, 0.45 pigment { Check } rotate <30, -40, 0> translate <2.6, -0.2, 0> }
bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 4
  <0, 0, 0>, <0.5, 0.2, 0>, <1, 0.1, 0>, <1.5, 0, 0>,
  <0, 0.3, 0.5>, <0.5, 0.6, 0.5>, <1, 0.8, 0.5>, <1.5, 0.3, 0.5>,
  <0, 0.3, 1>, <0.5, 0.7, 1>, <1, 0.6, 1>, <1.5, 0.2, 1>,
  <0, 0, 1.5>, <0.5, 0.2, 1.5>, <1, 0.3, 1.5>, <1.5, 0, 1.5>
  pigment { uv_mapping checker rgb <0.1, 0.6, 0.3>, rgb 1 scale 0.1371 } rotate <-60, 10, 0> translate <-1.1, 1.0, 2.3> }
bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 4 uv_vectors <0, 0>, <2, 0>, <2, 1.5>, <0, 1>
  <0, 0, 0>, <0.5, 0.2, 0>, <1, 0.1, 0>, <1.5, 0, 0>,
  <0, 0.3, 0.5>, <0.5, 0.6, 0.5>, <1, 0.8, 0.5>, <1.5, 0.3, 0.5>,
  <0, 0.3, 1>, <0.5, 0.7, 1>, <1, 0.6, 1>, <1.5, 0.2, 1>,
  <0, 0, 1.5>, <0.5, 0.2, 1.5>, <1, 0.3, 1.5>, <1.5, 0, 1.5>
  pigment { uv_mapping gradient x colour_map { [0 rgb <1, 0.8, 0.1>] [0.5 rgb <0.6, 0.1, 0.6>] [1 rgb <1, 0.8, 0.1>] } } rotate <-70, -20, 0> translate <0.6, 1.3, 2.6> }
