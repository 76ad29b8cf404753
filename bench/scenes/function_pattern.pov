// Function patterns: pigments, a normal and a texture_map whose patterns
// are user functions (one calling another, select, sum), functions.inc's
// internal and noise functions (f_noise3d, f_ridged_mf), a pattern function
// and a pigment function read through .red and .gray; the function machine
// called per shading point and, for the normal, four times more.
//
// Render:  povray +Ibench/scenes/function_pattern.pov +W640 +H480 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/function_pattern.pov +W640 +H480 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
#include "functions.inc"

camera {
  location <0.3, 2.4, -6.8>
  right x*image_width/image_height
  look_at <0, 0.2, 0>
  angle 48
}
background { rgb <0.5, 0.65, 0.9> }
light_source { <-6, 9, -7> rgb <1, 0.95, 0.85> }
light_source { <7, 5, -3> rgb <0.3, 0.35, 0.45> }

#declare Ring = function(a, b, r) { sqrt(a*a + b*b) - r }
#declare Rings = function { sum(i, 1, 4, abs(sin(Ring(x, z, i * 0.4) * 6 + y)) / i) * 0.45 }
#declare Marb = function { pattern { marble turbulence 0.6 scale 0.7 } }
#declare Pig = function { pigment { bozo color_map { [0 rgb <1, 0.2, 0.1>] [1 rgb <0.1, 0.3, 1>] } scale 0.4 } }

plane { y, -1
  pigment { function { Rings(x * 0.7, y, z * 0.7) }
    color_map { [0 rgb <0.25, 0.2, 0.15>] [0.5 rgb <0.8, 0.7, 0.5>] [1 rgb <0.35, 0.3, 0.2>] } }
  normal { function { f_noise3d(x * 3, y * 3, z * 3) * 0.6 + Marb(x, y, z) * 0.4 } 0.4 }
}
sphere { <-1.9, 0.1, 0.3>, 1
  pigment { function { f_ridged_mf(x * 1.5, y * 1.5, z * 1.5, 0.7, 2, 5, 1, 2, 2) * 0.5 }
    color_map { [0 rgb <0.1, 0.1, 0.3>] [0.5 rgb <0.9, 0.6, 0.2>] [1 rgb <1, 1, 0.9>] } }
  finish { specular 0.4 }
}
sphere { <0.1, 0.1, 0.6>, 1
  pigment { function { Pig(x, y, z).red * 0.6 + Pig(x * 2, y * 2, z * 2).gray * 0.4 }
    color_map { [0 rgb <0.1, 0.4, 0.2>] [1 rgb <0.9, 0.9, 0.6>] } }
  finish { reflection 0.15 }
}
sphere { <2.1, 0.1, 0.2>, 1
  texture { function { select(x * y * z, Marb(x, y, z), 1 - f_noise3d(x * 4, y * 4, z * 4)) }
    texture_map {
      [0.45 pigment { rgb <0.8, 0.2, 0.3> } finish { phong 0.6 }]
      [0.55 pigment { rgb <0.95, 0.9, 0.8> }]
    }
  }
}
