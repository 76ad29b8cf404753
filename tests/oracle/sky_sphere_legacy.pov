// Tests: sky_sphere in a #version 3.6 scene: the pre-3.7 layer formula (filter multiplied through, the background added under the sky's filter).
#version 3.6;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -6.2> look_at <0, 1.6, 0> right x*4/3 angle 80 }
light_source { <-5, 9, -6> rgb 1 }
background { rgb <0.4, 0.1, 0.1> }
sky_sphere {
  pigment { gradient y color_map { [0 rgbt <0.9, 0.8, 0.6, 0.3>] [0.5 rgbf <0.3, 0.5, 0.9, 0.5>] [1 rgbt <0.05, 0.1, 0.4, 0.2>] } }
  pigment { gradient x color_map { [0 rgbf <1, 1, 1, 1>] [0.3 rgbf <0.9, 0.9, 0.2, 0.4>] [0.6 rgbt <1, 1, 1, 1>] [1 rgbf <0.2, 0.9, 0.3, 0.7>] } }
  translate <0, 0.3, 0>
}
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <-1.1, 1.3, 0.4>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }
