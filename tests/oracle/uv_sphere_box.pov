// Tests: uv_mapping on spheres and boxes: a pigment evaluated at the hit's <u, v, 0> (sphere: longitude and latitude in the sphere's own frame, kept through a rotation, translation and uniform scale it absorbs and through a non-uniform scale; box: each face on an unfolded cube net), transforms written after uv_mapping moving the uv point, transforms applied to the object not moving it, a gradient colour_map showing the orientation.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.17, 3.2, -7.3> look_at <0.09, 0.61, 0.13> angle 52 }
light_source { <-4.3, 9.7, -7.1> rgb 1 }
light_source { <6.7, 4.1, -3.3> rgb 0.35 }
plane { y, -0.61 pigment { rgb 0.55 } }
#declare Grad = pigment { uv_mapping gradient x colour_map { [0 rgb <1, 0.1, 0.1>] [0.5 rgb <0.1, 0.9, 0.2>] [1 rgb <0.1, 0.2, 1>] } }
#declare Check = pigment { uv_mapping checker rgb <1, 0.95, 0.7>, rgb <0.15, 0.2, 0.55> scale <1/12.3, 1/6.1, 1> translate 0.0137 }
sphere { <-2.3, 0.5, 0.2>, 0.9 pigment { Check } rotate <13, 31, -7> translate <0.031, 0, 0.017> }
sphere { 0, 1 pigment { Grad } scale 0.8 rotate <0, -63, 24> translate <-0.3, 0.31, -0.9> }
sphere { <0, 0, 0>, 0.7 texture { pigment { Check } finish { phong 0.6 } } scale <1.3, 0.8, 1> rotate <40, 10, 0> translate <2.4, 0.3, 0.3> }
box { <-0.7, -0.4, -0.6>, <0.8, 0.9, 0.7> pigment { uv_mapping checker rgb <1, 0.8, 0.3>, rgb <0.25, 0.1, 0.02> scale 0.0613 } rotate <0, 37, 0> translate <0.9, 0, 1.6> }
box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> uv_mapping pigment { gradient y colour_map { [0 rgb <0.9, 0.9, 0.1>] [1 rgb <0.6, 0.1, 0.8>] } } rotate <-28, 142, 11> scale <1.1, 0.9, 1.3> translate <-1.2, 1.9, 1.7> }
sphere { <0, 0, 0>, 0.45 uv_mapping pigment { gradient x colour_map { [0 rgb 1] [0.5 rgb <0.9, 0.3, 0.1>] [1 rgb 0.1] } scale 0.5 } rotate <70, 0, 20> translate <1.6, 1.8, -0.4> }
