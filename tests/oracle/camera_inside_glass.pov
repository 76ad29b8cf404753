// Tests: camera inside a glass sphere (ior 1.3): camera rays start inside its interior, so leaving it refracts with ratio 1.3/1.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 1.1, -1.9> look_at <0, 0.8, 2> angle 70 }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <0.1, 1.0, -1.6>, 1.4 pigment { rgbf <0.9, 1, 0.95, 0.95> } finish { ambient 0 diffuse 0 } interior { ior 1.3 } }
sphere { <-0.9, 0.6, 1.8>, 0.6 pigment { rgb <0.9, 0.4, 0.1> } }
sphere { < 1.2, 0.5, 2.6>, 0.5 pigment { rgb <0.2, 0.6, 0.9> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 scale 0.63 translate <0.11, 0, 0.07> } }
