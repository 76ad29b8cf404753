// Tests: translate/rotate/scale/matrix applied to pigments only (objects untransformed), and a texture written after an object transform.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -6.6> look_at <0, 0.7, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.1, 0.9, 0>, 0.9 pigment { checker rgb <0.9, 0.3, 0.1> rgb 0.9 scale 0.3 rotate <30, 40, 0> translate 0.07 } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { gradient x colour_map { [0 rgb <0.1, 0.3, 0.9>] [1 rgb 0.95] } matrix <0.5, 0.3, 0,  0, 0.5, 0,  0, 0, 0.5,  0.1, 0, 0> } }
sphere { 0, 0.9 scale <1, 1, 1> translate <2.1, 0.9, 0> pigment { checker rgb <0.2, 0.8, 0.3> rgb 0.9 scale 0.45 } }
plane { y, 0 pigment { brick rgb 0.6 rgb <0.7, 0.3, 0.2> brick_size <1.1, 0.5, 0.6> mortar 0.08 rotate <90, 0, 0> rotate y*-20 translate <0.2, 0, 0.05> } }
