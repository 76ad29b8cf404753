// Tests: the default noise generator of a scene below #version 3.5, POV-Ray's original one (1), for bozo, granite, wrinkles, agate and turbulence; a pattern's own noise_generator 2 still wins.
#version 3.1;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.7, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.5 }
plane { y, 0 pigment { bozo color_map { [0 rgb <0.9, 0.8, 0.5>] [1 rgb <0.2, 0.3, 0.6>] } scale 0.7 translate 0.013 } }
sphere { <-2.2, 1, 0.5>, 1 pigment { granite color_map { [0 rgb 0.1] [0.6 rgb <0.7, 0.6, 0.5>] [1 rgb 1] } scale 1.3 } }
sphere { <0, 1, 0.2>, 0.9 pigment { marble turbulence 0.8 color_map { [0 rgb 1] [1 rgb <0.3, 0.1, 0.1>] } scale 0.7 } normal { wrinkles 0.6 scale 0.3 } }
sphere { <2.1, 0.8, -0.3>, 0.8 pigment { agate scale 0.5 } }
sphere { <1.0, 0.35, -1.6>, 0.35 pigment { bozo noise_generator 2 color_map { [0 rgb <0.9, 0.2, 0.2>] [1 rgb <0.2, 0.2, 0.9>] } scale 0.15 } }
