// Tests: irid on glass: the reflected ray's colour and the totally internally reflected one are tinted by the top layer's iridescence; the default irid_wavelength.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.3, -6> look_at <0, 0.7, 0> }
light_source { <-5, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb <0.8, 0.7, 0.5> rgb <0.3, 0.4, 0.6> translate 0.013 } }
sphere { <-1.2, 1, 0>, 1 pigment { rgbf <0.9, 1, 0.9, 0.9> }
  finish { specular 0.6 reflection 0.2 irid { 0.4 thickness 0.3 turbulence 0.4 } } interior { ior 1.5 } }
box { <0.4, 0.01, -0.8>, <2.2, 1.8, 0.8> rotate 20*y pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 irid { 0.6 thickness 0.8 } } interior { ior 1.6 } }
