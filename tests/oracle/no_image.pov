// Tests: no_image: an object hidden from camera rays that still casts its shadow and shows in a mirror.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2.3, 1.6, -5.1> look_at <0, 1.0, 0.5> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
plane { z, 2.2 pigment { rgb 0.1 } finish { reflection 0.85 ambient 0 diffuse 0.1 } }
sphere { <-1.2, 0.8, 0>, 0.7 pigment { rgb <0.9, 0.4, 0.1> } no_image }
sphere { < 0.6, 0.6, -0.8>, 0.6 pigment { rgb <0.2, 0.5, 0.9> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.4 scale 0.81 translate <0.13, 0, 0.07> } }
