// Hard case: a point light inside a glass sphere (ior 1.5, filter 0.9). Shadow rays are not refracted,
// so the floor is lit through the glass by the filter colour; the shell must not shadow itself.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 2.5, -5.5> look_at <0, 0.9, 0> angle 50 }
background { rgb <0.5, 0.65, 0.9> }
light_source { <0, 1.2, 0> rgb 1 }
light_source { <-5, 8, -6> rgb 0.2 }
sphere { <0, 1.2, 0>, 0.8 pigment { rgbf <1, 0.85, 0.6, 0.9> } finish { ambient 0 diffuse 0 phong 0.6 } interior { ior 1.5 } }
sphere { <1.6, 0.4, -0.3>, 0.4 pigment { rgb <0.3, 0.6, 0.9> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.4 scale 0.6 } }
