// Tests: sky_sphere under ground fog: rays that hit nothing are fogged over POV-Ray's miss depth (2e10).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -6.2> look_at <0, 1.9, 0> right x*4/3 angle 80 }
light_source { <-5, 9, -6> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.8, 0.6>] [0.4 rgb <0.3, 0.5, 0.9>] [1 rgb <0.05, 0.1, 0.4>] } } }
fog { fog_type 2 distance 4.1 rgb <0.8, 0.8, 0.8> fog_offset 0.3 fog_alt 1.7 }
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <-1.1, 1.3, 0.4>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }
