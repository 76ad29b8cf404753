// Tests: cylinder lights: default radius 0.75 and falloff 1, radius/falloff/tightness given, a tilted one, nothing behind the light's plane, shadows cast along the axis, fade_distance.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6.3, -5.7> look_at <0, 0, 0.3> }
light_source { <-2.1, 4, 0.6> rgb <1, 0.9, 0.7> cylinder point_at <-2.1, 0, 0.6> }
light_source { <1.2, 3, -0.4> rgb <0.6, 0.7, 1> cylinder point_at <1.6, 0, 0.3> radius 0.6 falloff 1.4 tightness 3 }
light_source { <0.3, 2.2, 2.6> rgb 0.8 cylinder point_at <-0.4, 0, 1.2> radius 0.3 falloff 0.9 fade_distance 2 fade_power 2 }
light_source { <0, 0.5, 0> rgb <1, 0.5, 0.5> cylinder point_at <0, 0.5, 1> radius 0.2 falloff 2.2 }
light_source { <0, 9, -4> rgb 0.15 }
sphere { <1.45, 0.5, 0.05>, 0.4 pigment { rgb <0.9, 0.3, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }
plane { z, 3.1 pigment { rgb 0.8 } }
