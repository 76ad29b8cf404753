// Tests: global ambient_light colour scales every ambient term (emission is not scaled by it).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <1.5, 0.8, 0.4> }
camera { location <0.3, 2.2, -5.1> look_at <0, 0.7, 0> }
light_source { <-4, 6, -3> rgb 0.5 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.7, 0.7, 0.9> } finish { ambient 0.4 } }
sphere { <1.8, 0.6, 0.9>, 0.6 pigment { rgb <0.7, 0.7, 0.9> } finish { ambient 0 emission 0.4 } }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0.3 } }
