// Tests: slope and aoi where POV-Ray's Intersection normal changes: a layer's bumped normal seen by its own slope pigment, a later layer without a normal seeing the last bent one, slope in a scaled texture_map, a transparent slope pigment in a shadow, slope as a normal pattern, aoi in a reflection.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.6, 0> }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.5 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 translate 0.013 } }
// bumped normal seen by the slope pigment of the same layer
sphere { <-1.6, 1, 0>, 1 texture { pigment { slope y color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } }
  normal { bumps 0.6 scale 0.2 } } }
// slope in a texture_map, scaled, and the second layer without a normal
sphere { <0.6, 1, 0.5>, 1
  texture { slope { -z, 0.1, 0.9 } scale 2 rotate x*20 texture_map { [0.4 pigment { rgb <1,0.3,0> } normal { dents 0.8 scale 0.3 }] [0.6 pigment { rgb <0.2,0.4,1> }] } }
}
sphere { <2.2, 0.6, -1.2>, 0.6 texture { pigment { rgb 0.9 } normal { wrinkles 0.7 scale 0.3 } }
  texture { pigment { slope x color_map { [0 rgbt <1,0,0,0.2>] [1 rgbt <0,1,0,0.9>] } } } }
// transparent slope pigment casting a shadow; normal slope pattern
sphere { <-0.5, 0.5, -1.7>, 0.5 pigment { slope y color_map { [0 rgbf <1,0.5,0,0.9>] [1 rgbf <0,0,1,0.3>] } } normal { slope x 0.5 } }
box { <-3, 0, 1.8>, <3, 2, 2> pigment { aoi color_map { [0.5 rgb 0] [1 rgb <1, 0.6, 0.2>] } } finish { reflection 0.3 } }
