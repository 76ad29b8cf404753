// Tests: three coloured point lights adding up, each casting its own coloured shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -5.4> look_at <0, 0.5, 0> }
light_source { <-4.2, 5.3, -1.1> rgb <0.7, 0.1, 0.1> }
light_source { < 3.9, 5.7, -2.2> rgb <0.1, 0.7, 0.1> }
light_source { < 0.4, 6.8,  3.3> rgb <0.1, 0.1, 0.7> }
sphere { <0, 1, 0>, 1 pigment { rgb 1 } }
plane { y, 0 pigment { rgb 1 } }
