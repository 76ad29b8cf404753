// Tests: image_map map_type 1 (spherical), 2 (cylindrical, repeating and once) and 5 (torus) on a sphere, cylinders and a torus, lit, with a planar map rotated onto a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 2.6, -6.1> look_at <0.07, 0.6, 0> }
light_source { <-4, 8, -6> rgb 1 }
light_source { <5, 3, -4> rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
sphere { 0, 1 pigment { image_map { png "tests/image-files/rgb8.png" map_type 1 } } rotate 30*y translate <-1.6, 1, 0> }
cylinder { 0, y, 1 pigment { image_map { png "tests/image-files/rgb8.png" map_type 2 } } scale <0.7, 2, 0.7> rotate -20*y translate <0.4, 0, 0.3> }
cylinder { 0, y, 1 pigment { image_map { png "tests/image-files/palette.png" map_type 2 once } translate -0.25*y scale <1, 1.6, 1> } scale <0.5, 1.1, 0.5> translate <2.3, 0, 1.6> }
torus { 1, 0.35 pigment { image_map { png "tests/image-files/rgb8.png" map_type 5 } } rotate <-30, 10, 0> translate <1.9, 1.9, 0.4> }
plane { y, 0 pigment { image_map { png "tests/image-files/rgb16.png" } rotate 90*x scale 1.7 } }
