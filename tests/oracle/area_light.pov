// Tests: a 3x3 area light without jitter (soft shadows; corner/edge/centre samples weighted 1/16, 2/16, 4/16 by subdivision).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 4.1, -6.6> look_at <0, 0.5, 0.6> }
light_source { <-2.1, 5.3, -1.9> rgb 1 area_light <2.2, 0, 0>, <0, 0, 2.2>, 3, 3 }
sphere { <-1.2, 0.8, 0.4>, 0.8 pigment { rgb <0.9, 0.4, 0.1> } }
sphere { < 1.3, 0.5, -0.2>, 0.5 pigment { rgb <0.2, 0.5, 0.9> } }
plane { y, 0 pigment { rgb 0.85 } }
