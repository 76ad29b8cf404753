// Tests: a 4x4 circular area light (square grid squashed onto a disc) and a 2x2 one, no jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 4.1, -6.6> look_at <0, 0.5, 0.6> }
light_source { <-2.1, 5.3, -1.9> rgb 0.8 area_light <2.4, 0, 0>, <0, 0, 2.4>, 4, 4 circular }
light_source { <3.1, 4.1, -0.5> rgb 0.3 area_light <1, 0, 0>, <0, 1, 0>, 2, 2 }
sphere { <-0.6, 0.8, 0.4>, 0.8 pigment { rgb <0.9, 0.4, 0.1> } }
sphere { < 1.3, 0.4, -0.6>, 0.4 pigment { rgb <0.2, 0.5, 0.9> } }
plane { y, 0 pigment { rgb 0.85 } }
