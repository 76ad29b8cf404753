// Tests: constant interior media (absorption and emission, two media in one interior, and an interior declared with its media) in hollow transparent containers; the shadows through them lose light to extinction.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> right x*4/3 }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <-1.3, 1, 0>, 1 pigment { rgbt 1 } hollow
  interior { media { absorption <0.3, 0.6, 0.9> } media { emission <0.25, 0.05, 0.0> } } }
#declare Glow = interior { media { emission <0.1, 0.3, 0.5> absorption 0.4 } }
box { <0.4, 0.2, -0.8>, <2.2, 2, 0.8> pigment { rgbt <1, 1, 1, 0.9> } hollow interior { Glow } rotate 20*y }
