// Tests: rainbow: angle, width, distance (objects in front fade it), direction, up, arc_angle with falloff_angle, a colour_map with filter and transmit, two overlapping rainbows averaged, seen in a mirror.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.1, -8> look_at <0, 2.7, 0> angle 75 }
light_source { <-30, 40, -50> rgb 1 }
background { rgb <0.25, 0.35, 0.6> }
plane { y, 0 pigment { rgb <0.3, 0.5, 0.2> } }
sphere { <-2.6, 1.2, 3.1>, 1.2 pigment { rgb 0.8 } }
box { <1.7, 0, 6.2>, <3.3, 3.1, 7.1> pigment { rgb 0.7 } finish { reflection 0.6 } rotate y * 23 }
rainbow {
  angle 31.3 width 6.1 distance 12 direction <0.05, -0.21, 1>
  colour_map {
    [0.00 rgbf <1, 0.5, 1, 1>] [0.15 rgbf <0.5, 0.4, 1, 0.7>] [0.35 rgbf <0.2, 0.3, 1, 0.6>]
    [0.55 rgbf <0.2, 1, 0.3, 0.6>] [0.75 rgbf <1, 1, 0.2, 0.6>] [0.90 rgbf <1, 0.2, 0.2, 0.7>]
    [1.00 rgbf <1, 0.2, 0.2, 1>]
  }
}
rainbow {
  angle 18.7 width 9.3 direction <0.05, -0.21, 1> up <0.3, 1, 0>
  arc_angle 160 falloff_angle 70
  colour_map { [0 rgbt <1, 0.3, 0.1, 0.3>] [0.5 rgbft <0.1, 0.9, 0.3, 0.3, 0.2>] [1 rgbt <0.3, 0.2, 1, 0.5>] }
}
rainbow {
  angle 24.9 width 4.3 direction <0.05, -0.21, 1> up <-1, 0.2, 0> arc_angle 97
  colour_map { [0 rgbf <1, 1, 1, 0.9>] [1 rgbf <1, 1, 0.4, 0.5>] }
}
