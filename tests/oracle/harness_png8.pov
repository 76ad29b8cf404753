// snell-test: --png8 +W80 +H60
// Tests: the oracle harness itself: per-scene options (8-bit sRGB comparison at another size).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <-0.2, 1.4, -4.3> look_at <0, 0.8, 0> }
light_source { <3.1, 4.9, -3.7> rgb 1 }
sphere { <0, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.5, 0.2> } }
plane { y, 0 pigment { rgb <0.4, 0.5, 0.8> } }
