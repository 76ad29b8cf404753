// Tests: [inc] the function pattern: a user function of the point in a pigment (with colour_map, frequency, values above 1 and below 0), in a normal and in a texture_map, transformed with its object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 1.1, -5.1> look_at <0, 0.05, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 2.3, -3.3> rgb 0.4 }
#include "functions.inc"
#declare Wave = function(a, b) { sin(a * 4.1) * cos(b * 3.3) }
sphere { <-1.6, 0.75, 0>, 0.7
  pigment { function { Wave(x, y) * 0.5 + 0.5 }
    color_map { [0 rgb <0.1, 0.2, 0.8>] [0.5 rgb <0.9, 0.9, 0.2>] [1 rgb <0.8, 0.1, 0.1>] } }
}
sphere { <0, 0.75, 0>, 0.7
  // above 1 the value wraps (fmod), below 0 the ramp wraps it
  pigment { function { x * 1.7 + y * 0.9 + 0.013 }
    color_map { [0 rgb <1, 1, 1>] [1 rgb <0.1, 0.5, 0.1>] } }
  rotate <0, 23, 0>
}
sphere { <1.6, 0.75, 0>, 0.7
  pigment { function { abs(z) + x * 0.31 } frequency 2.3 phase 0.17 triangle_wave
    color_map { [0 rgb <0.9, 0.5, 0.1>] [1 rgb <0.2, 0.1, 0.6>] } }
  scale <1, 1.3, 1>
}
sphere { <-1.6, -0.75, 0>, 0.7
  pigment { rgb <0.8, 0.7, 0.6> }
  normal { function { f_sphere(x * 3.1, y * 3.1, z * 3.1, 0.2) * 0.5 } 0.6 }
}
sphere { <0, -0.75, 0>, 0.7
  texture { function { max(abs(x), abs(y)) * 1.4 }
    texture_map {
      [0.4 pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.6 }]
      [0.6 pigment { rgb <0.9, 0.3, 0.2> }]
    }
  }
}
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6>
  pigment { function { select(x * y, 0.2, 0.8) } color_map { [0 rgb 0.1] [1 rgb <0.9, 0.8, 0.1>] } }
  rotate <31, 41, 0> translate <1.6, -0.75, 0>
}
plane { y, -1.5 pigment { function { mod(abs(x * 0.7) + abs(z * 0.7), 1) } color_map { [0 rgb 0.2] [1 rgb 0.8] } } }
