// Tests: [inc] pigment and pattern functions: function { pigment { } } read through .red .green .blue .filter .transmit .gray .x .y .z, function { pattern { } } with warps and waves, called in patterns, isosurfaces and scene expressions (f_agate, f_wood, eval_pigment from functions.inc).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 1.1, -5.1> look_at <0, 0.05, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 2.3, -3.3> rgb 0.4 }
#include "functions.inc"
#declare P = function { pigment { gradient x color_map { [0 rgbft <1, 0, 0.2, 0.1, 0.7>] [1 rgbft <0, 1, 0.8, 0.9, 0.3>] } scale 0.53 } }
#declare Q = function { pattern { bozo turbulence 0.3 scale 0.4 } }
#declare R = function { pattern { checker scale 0.37 } }
sphere { <-1.6, 0.75, 0>, 0.7
  pigment { function { P(x, y, z).red } color_map { [0 rgb <0.1, 0.1, 0.6>] [1 rgb <0.9, 0.8, 0.1>] } }
}
sphere { <0, 0.75, 0>, 0.7
  pigment { function { P(x, y, z).green * 0.5 + P(x, y, z).filter * 0.3 + P(x, y, z).transmit * 0.2 } }
}
sphere { <1.6, 0.75, 0>, 0.7
  pigment { function { Q(x, y, z) } color_map { [0 rgb <0.9, 0.2, 0.1>] [1 rgb <0.1, 0.4, 0.9>] } }
}
sphere { <-1.6, -0.75, 0>, 0.7
  pigment { function { P(x, y, z).gray + R(x, y, z) * 0.3 } color_map { [0 rgb 0.1] [1 rgb <0.9, 0.9, 0.5>] } }
}
isosurface {
  function { f_sphere(x, y, z, 0.55) + f_agate(x * 2, y * 2, z * 2) * 0.2 }
  contained_by { box { -0.8, 0.8 } }
  max_gradient 9
  pigment { function { f_wood(x * 3, y * 3, z * 3) } color_map { [0 rgb <0.5, 0.3, 0.1>] [1 rgb <0.9, 0.7, 0.4>] } }
  translate <0, -0.75, 0>
}
// a pigment function evaluated while parsing: a colour of five components
#declare C = eval_pigment(pigment { gradient y color_map { [0 rgb <0.1, 0.7, 0.2>] [1 rgb <0.9, 0.3, 0.6>] } }, <0, 0.37, 0>);
#declare V = P(0.2, 0, 0);
sphere { <1.6, -0.75 + V.x * 0.3, 0>, 0.6 pigment { color C } }
plane { y, -1.5 pigment { rgb <V.blue, V.filter, V.transmit> } }
