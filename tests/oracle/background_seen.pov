// Tests: background colour seen around objects, through a transparent object and in a mirror.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.3, -5.2> look_at <0, 0.9, 0> }
background { rgb <0.9, 0.6, 0.3> }
light_source { <-4, 6, -5> rgb 1 }
sphere { <-1.2, 1, 0>, 0.9 pigment { rgb 0.3 } finish { reflection 0.7 } }
sphere { <1.2, 1, 0>, 0.9 pigment { rgbt <0.4, 0.8, 0.4, 0.6> } }
plane { y, 0 pigment { rgb <0.3, 0.3, 0.5> } }
