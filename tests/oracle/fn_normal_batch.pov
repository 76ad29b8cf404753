// Tests: [inc] a normal whose pattern is a function, its four samples taken as one batch: internal noise and a marble pattern function (turbulence over all four points), a select whose samples fall on both sides, a sum() with a bound of the point (lanes that loop apart), a pigment function's .gray and a bozo pattern function, a function calling a function pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 1.3, -5.4> look_at <0, 0.1, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 2.3, -3.3> rgb 0.4 }
#include "functions.inc"
#declare Marb = function { pattern { marble turbulence 0.7 scale 0.6 } }
#declare Bz = function { pattern { bozo scale 0.3 } }
#declare Pig = function { pigment { spotted color_map { [0 rgb <1, 0.2, 0.1>] [1 rgb <0.1, 0.3, 1>] } scale 0.25 } }
#declare Inner = function { pattern { function { abs(sin(x * 7) * cos(z * 5)) } } }
#declare Steps = function(a, b) { sum(i, 1, floor(abs(a) * 3) + 1, abs(sin(b * i * 2.3)) / i) }
sphere { <-1.6, 0.8, 0>, 0.75
  pigment { rgb <0.8, 0.7, 0.6> }
  normal { function { f_noise3d(x * 3, y * 3, z * 3) * 0.6 + Marb(x, y, z) * 0.4 } 0.8 }
}
sphere { <0, 0.8, 0>, 0.75
  pigment { rgb <0.6, 0.8, 0.7> }
  // x changes sign across the sphere: near x = 0 the samples part
  normal { function { select(x, Bz(x, y, z), 0.5 + 0.5 * sin(y * 9)) } 0.9 accuracy 0.05 }
}
sphere { <1.6, 0.8, 0>, 0.75
  pigment { rgb <0.7, 0.6, 0.8> }
  normal { function { Steps(x * 2, y) * 0.4 } 0.7 accuracy 0.04 }
}
sphere { <-0.8, -0.7, 0>, 0.75
  pigment { rgb 0.75 }
  normal { function { Pig(x, y, z).gray * 0.7 + Pig(x * 2, y, z).red * 0.3 } 0.6 }
}
sphere { <0.8, -0.7, 0>, 0.75
  pigment { rgb <0.9, 0.8, 0.6> }
  normal { function { Inner(x, y, z) * 0.5 + f_noise3d(x * 5, y * 5, z * 5) * 0.5 } 0.7 scale 1.2 }
}
plane { y, -1.5 pigment { rgb 0.6 } normal { function { Marb(x, 0, z) } 0.5 } }
