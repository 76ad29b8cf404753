// Tests: a 5x2 area light with adaptive 1 (corner subdivision stops where corners agree); no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 4.1, -6.6> look_at <0, 0.5, 0.6> }
light_source { <1.6, 5.1, -2.3> rgb 1 area_light <3, 0, 0>, <0, 1, 1>, 5, 2 adaptive 1 }
sphere { <-0.7, 0.8, 0.4>, 0.8 pigment { rgb <0.3, 0.8, 0.3> } }
plane { y, 0 pigment { rgb 0.85 } }
