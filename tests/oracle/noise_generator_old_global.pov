// Tests: a scene below #version 3.5 whose global_settings choose noise_generator 2 keeps it (the version's default, the original generator, no longer applies).
#version 3.1;
global_settings { assumed_gamma 1.0 noise_generator 2 }
camera { location <0, 2.2, -6> look_at <0, 0.7, 0> }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { bozo color_map { [0 rgb <0.9, 0.8, 0.5>] [1 rgb <0.2, 0.3, 0.6>] } scale 0.7 translate 0.013 } }
sphere { <-1.2, 1, 0.5>, 1 pigment { granite color_map { [0 rgb 0.1] [0.6 rgb <0.7, 0.6, 0.5>] [1 rgb 1] } scale 1.3 } }
sphere { <1.1, 0.9, 0.2>, 0.9 pigment { marble turbulence 0.8 color_map { [0 rgb 1] [1 rgb <0.3, 0.1, 0.1>] } scale 0.7 } normal { bumps 0.6 scale 0.3 } }
