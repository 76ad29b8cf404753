// Tests: superellipsoid from rounded box to star-like (e, n < 1 and > 1), tilted; ovus with the
// bottom radius larger and smaller than the top one (the joining spindle-torus piece).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
superellipsoid { <0.25, 0.25> pigment { rgb <1, 0.35, 0.2> } scale 0.7 rotate <20, 30, 0> translate <-2.3, 0, 1.1> }
superellipsoid { <1, 0.3> pigment { rgb <0.3, 0.8, 0.35> } scale 0.75 rotate <-10, 15, 5> translate <-0.2, 0, 1.3> }
superellipsoid { <2.5, 1.6> pigment { rgb <0.35, 0.4, 1> } scale 0.9 rotate <35, 10, 0> translate <2.0, 0, 1.2> }
superellipsoid { <0.6, 3> pigment { rgb <0.9, 0.5, 0.9> } scale 0.6 rotate <0, 40, 20> translate <-1.7, -0.3, -1.2> }
ovus { 0.6, 0.35 pigment { rgb <0.9, 0.8, 0.3> } translate <0.2, -0.42, -1.1> }
ovus { 0.4, 0.7 pigment { rgb <0.4, 0.9, 0.9> } rotate <0, 0, -30> translate <2.0, -0.6, -1.3> }
