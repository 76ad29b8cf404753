// Tests: sky_sphere with a gradient pigment seen by camera rays, in a mirror and through glass (the background is never seen).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -6.2> look_at <0, 1.6, 0> right x*4/3 angle 75 }
light_source { <-5, 9, -6> rgb 1 }
background { rgb <1, 0, 0> }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.8, 0.6>] [0.4 rgb <0.3, 0.5, 0.9>] [1 rgb <0.05, 0.1, 0.4>] } } }
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <-1.1, 1.3, 0.4>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }
sphere { <1.3, 1.2, -0.6>, 0.9 pigment { rgbf <0.9, 1, 0.95, 0.9> } interior { ior 1.4 } }
