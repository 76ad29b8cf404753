// Tests: no_shadow: the middle sphere casts no shadow but is lit normally; its neighbours cast shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 4.1, -6.6> look_at <0, 0.5, 0.6> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.1, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.4, 0.1> } }
sphere { < 0.0, 0.8, 0>, 0.8 pigment { rgb <0.2, 0.8, 0.3> } no_shadow }
sphere { < 2.1, 0.8, 0>, 0.8 pigment { rgb <0.2, 0.4, 0.9> } }
plane { y, 0 pigment { rgb 0.85 } }
