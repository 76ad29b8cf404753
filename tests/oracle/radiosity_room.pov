// Tests: radiosity with POV-Ray's default settings in a closed room lit by one light: the gathered light replaces ambient (ambient 0.3 here has no effect), colour bleeds from the walls.
#version 3.7;
global_settings { assumed_gamma 1.0 radiosity { } }
camera { location <0.03, 1.53, -4.01> look_at <0, 1, 0> }
light_source { <1.01, 2.47, -1.03> rgb 1 }
#default { finish { ambient 0.3 } }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.8> } }
plane { z, 3 pigment { rgb <0.9, 0.3, 0.3> } }
plane { x, -2.5 pigment { rgb <0.3, 0.9, 0.3> } }
plane { x, 2.5 pigment { rgb <0.3, 0.3, 0.9> } }
plane { y, 3.2 pigment { rgb 0.8 } }
plane { z, -4.5 pigment { rgb 0.7 } }
sphere { <0.01, 0.7, 0.02>, 0.7 pigment { rgb <1, 0.9, 0.6> } }
box { <-1.8, 0, 1>, <-0.8, 1.2, 2> rotate 20*y pigment { rgb 0.9 } }
