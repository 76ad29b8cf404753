// Tests: POV-Ray 3.7 keeps one light type and the last of shadowless, spotlight and cylinder sets it: a spotlight made shadowless lights everything as a shadowless point light, a shadowless light made a spotlight casts shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at 0 }
light_source { <-2, 6, -2> rgb <1, 0.6, 0.6> spotlight point_at <-1, 0, 0> radius 5 falloff 8 shadowless }
light_source { <2, 6, -2> rgb <0.6, 0.6, 1> shadowless spotlight point_at <1, 0, 0> radius 12 falloff 20 }
sphere { <-1, 0.6, 0>, 0.5 pigment { rgb 1 } finish { specular 0.6 } }
sphere { <1, 0.6, 0>, 0.5 pigment { rgb 1 } finish { specular 0.6 } }
plane { y, 0 pigment { rgb 1 } }
