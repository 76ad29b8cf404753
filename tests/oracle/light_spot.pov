// Tests: spotlight radius/falloff/tightness/point_at (smooth cosine-space falloff) plus a plain spotlight with defaults.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6.2, -6.7> look_at <0, 0, 0.4> }
light_source { <-1.6, 5.1, -0.7> rgb <1, 0.9, 0.7> spotlight point_at <-1.1, 0, 0.3> radius 12 falloff 22 tightness 4 }
light_source { <2.3, 4.2, 1.1> rgb <0.5, 0.6, 1> spotlight point_at <2.0, 0, 0.9> }
sphere { <-1.1, 0.6, 0.3>, 0.6 pigment { rgb <0.9, 0.3, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }
