// Tests: ior below 1 (0.75, like an air bubble in water seen from air): rays bend outward, total internal reflection at the rim.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.4, -5.6> look_at <0, 0.9, 0> }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgbf <0.95, 1, 0.95, 1> } finish { ambient 0 diffuse 0 } interior { ior 0.75 } }
plane { y, 0 pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.1, 0.2, 0.5> scale 0.61 translate <0.21, 0, 0.37> } }
