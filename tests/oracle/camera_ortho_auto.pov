// Tests: orthographic camera without up/right: both are scaled by |look_at - location| / |direction|.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0.3, 2.2, -6.1> look_at <0, 0.6, 0> }
light_source { <-4, 9, -3> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.3> } }
sphere { <1.6, 0.5, 1.1>, 0.5 pigment { rgb <0.3, 0.9, 0.3> } }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.25 } }
