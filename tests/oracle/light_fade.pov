// Tests: light fade_distance/fade_power (2/(1+(d/fd)^fp)): a low light whose pool of light fades across the floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5.3, -7.1> look_at <0, 0, 0.5> }
light_source { <0.3, 1.4, 0.2> rgb 1 fade_distance 1.7 fade_power 2 }
light_source { <-2.7, 1.1, 2.9> rgb <0.3, 0.5, 1> fade_distance 0.8 fade_power 1 }
sphere { <1.5, 0.5, -0.9>, 0.5 pigment { rgb <0.9, 0.5, 0.2> } }
plane { y, 0 pigment { rgb 0.9 } }
