// Tests: slope (a vector, a block with low/high ends and altitude, point_at) and aoi patterns in pigments: the surface normal's slope, the height along a vector, the angle between the normal and the camera ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.6, 0> }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.5 }
plane { y, 0 pigment { slope { y, 0.2, 0.9 altitude <0.3, 0, 1>, -2, 3 } } }
sphere { <-1.6, 1, 0>, 1 pigment { slope y color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } } }
sphere { <0.6, 1, 0.5>, 1 pigment { slope { point_at <3, 5, -4>, 0.3, 1 } color_map { [0 rgb <1,1,0>] [1 rgb <0,0.4,1>] } } }
box { <1.7, 0, -1.8>, <2.6, 1.4, -0.9> rotate y*23 pigment { aoi color_map { [0.5 rgb 0] [1 rgb <1, 0.6, 0.2>] } } }
sphere { <-0.4, 0.5, -1.7>, 0.5 pigment { aoi color_map { [0.5 rgb <0,0,1>] [0.8 rgb <1,1,1>] [1 rgb <1,0,0>] } } }
