// Tests: media on reflected and refracted rays: a mirror shows a glowing media sphere and the atmosphere's scattering, a glass sphere (ior 1.3) holds absorbing and emitting media along its refracted rays, and the shadows through both lose light to extinction.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> right x*4/3 }
light_source { <4, 8, -5> rgb 1 }
media { scattering { 1, 0.01 } }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
box { <-4, 0, 2>, <4, 3, 2.2> pigment { rgb 0.05 } finish { reflection 0.9 } }
sphere { <-1.3, 1, 0>, 0.9 pigment { rgbt 1 } hollow
  interior { media { emission <0.8, 0.3, 0.1> absorption 0.5 density { spherical } } } }
sphere { <1.2, 1, -0.5>, 0.9 pigment { rgbf <1, 1, 1, 0.95> } finish { reflection 0.05 } hollow
  interior { ior 1.3 media { absorption <0.1, 0.5, 0.9> emission <0, 0.1, 0.2> } } }
