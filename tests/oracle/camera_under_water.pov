// Tests: camera below a water surface (a plane with ior 1.33, so the camera starts inside its interior): Snell's window, total internal reflection outside it.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0.1, 0.5, -2.3> look_at <0.3, 1.6, 1.2> angle 80 }
background { rgb <0.5, 0.7, 1> }
light_source { <-3.7, 8.3, -4.9> rgb 1 }
plane { y, 1.3 pigment { rgbf <0.8, 0.95, 1, 0.9> } finish { ambient 0 diffuse 0 } interior { ior 1.33 } }
sphere { <0.5, 2.6, 2.5>, 0.7 pigment { rgb <0.9, 0.3, 0.1> } }
sphere { <-0.8, 0.4, 0.8>, 0.4 pigment { rgb <0.9, 0.9, 0.2> } }
plane { y, 0 pigment { checker rgb <0.2, 0.6, 0.5> rgb <0.8, 0.8, 0.6> scale 0.57 translate <0.11, 0, 0.07> } }
