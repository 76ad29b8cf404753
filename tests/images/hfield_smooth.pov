// Tests: height_field smooth (vertex normals blended in world space, under a non-uniform scale and a rotation), water_level cutting the low ground away, hierarchy off, a field seen from below its floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.6, -3.1> look_at <0.1, 0.1, 0.3> angle 50 }
light_source { <-3, 6, -4> rgb 1 }
light_source { <4, 2, -3> rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
#declare T = texture { pigment { rgb <0.85, 0.75, 0.55> } finish { ambient 0.1 diffuse 0.7 specular 0.5 roughness 0.02 } }
height_field { png "tests/image-files/hf-grey16.png" smooth texture { T } translate <-0.5, 0, -0.5> scale <1.6, 0.6, 1.2> rotate 17*y translate <-0.9, 0, 0.6> }
height_field { png "tests/image-files/hf-grey16.png" water_level 0.4 hierarchy off texture { T } translate <-0.5, 0, -0.5> scale <1.3, 0.8, 1.3> translate <0.95, 0, 0.4> }
height_field { png "tests/image-files/hf-rgb8.png" smooth water_level 0.3 texture { T } pigment { rgb <0.5, 0.7, 0.9> } translate <-0.5, 0, -0.5> scale <1.5, -0.5, 0.8> translate <0.05, 0.9, -0.9> }
plane { y, -0.01 pigment { checker rgb 0.3 rgb 0.5 scale 0.37 } }
