// Tests: finish emission alone (3.7 keyword, not scaled by ambient_light), ambient and diffuse 0.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.1, -6.3> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.4, 0.2> } finish { ambient 0 diffuse 0 emission 0.5 } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { rgb <0.3, 0.8, 0.3> } finish { ambient 0 diffuse 0 emission 1.2 } }
sphere { < 2.2, 0.9, 0>, 0.9 pigment { rgb <0.3, 0.4, 0.9> } finish { ambient 0 diffuse 0 emission rgb <1, 0.3, 0.6> } }
plane { y, 0 pigment { rgb 0.7 } }
