// Tests: brick pattern: default colours and size on a wall, explicit colours/brick_size/mortar on the floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 2.6, -6.1> look_at <0, 1.4, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
plane { z, 1.5 pigment { brick scale 0.11 translate <0.013, 0.021, 0> } }
plane { y, 0 pigment { brick rgb 0.85 rgb <0.3, 0.4, 0.6> brick_size <0.9, 0.45, 0.6> mortar 0.06 rotate x*90 translate <0.05, 0.011, 0.07> } }
sphere { <0.6, 0.8, -0.6>, 0.8 pigment { brick rgb 0.9 rgb <0.7, 0.2, 0.1> brick_size 0.4 mortar 0.04 translate 0.003 } }
