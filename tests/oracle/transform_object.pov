// Tests: translate, rotate, scale (non-uniform, negative) and matrix (shear) on spheres; textures move with the object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -6.6> look_at <0, 0.7, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { 0, 1 pigment { checker rgb <0.9, 0.2, 0.2> rgb 0.9 scale 0.5 } scale <1.4, 0.6, 0.8> rotate <0, 35, 20> translate <-2.1, 0.9, 0.4> }
sphere { 0, 1 pigment { gradient y colour_map { [0 rgb <0.1, 0.3, 0.9>] [1 rgb <0.9, 0.9, 0.2>] } translate -0.5*y scale 2 } matrix <1, 0, 0,  0.6, 1, 0,  0, 0, 1,  0, 0, 0> scale 0.8 translate <0.2, 0.8, 0> }
sphere { <0.5, 0, 0>, 0.7 pigment { checker rgb <0.2, 0.8, 0.3> rgb 0.9 scale 0.35 } scale <-1, 1, 1> rotate x*-40 translate <2.3, 0.7, -0.2> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } rotate y*27 translate <0.3, 0, 0.1> }
